// SPDX-License-Identifier: MIT
// Compiles core/uwb/frame_auth.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/uwb/frame_auth.cpp"
