// SPDX-License-Identifier: MIT
// Compiles core/uwb/ranging/twr_responder.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/uwb/ranging/twr_responder.cpp"
