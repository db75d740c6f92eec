// SPDX-License-Identifier: MIT
// Compiles core/uwb/node.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/uwb/node.cpp"
