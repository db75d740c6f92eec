// SPDX-License-Identifier: MIT
// Compiles core/uwb/send_frame.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/uwb/send_frame.cpp"
