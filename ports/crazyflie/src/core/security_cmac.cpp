// SPDX-License-Identifier: MIT
// Compiles core/security/cmac.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/security/cmac.cpp"
