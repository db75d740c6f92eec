// SPDX-License-Identifier: MIT
// Compiles core/uwb/messaging.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/uwb/messaging.cpp"
