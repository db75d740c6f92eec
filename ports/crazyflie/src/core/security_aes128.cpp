// SPDX-License-Identifier: MIT
// Compiles core/security/aes128.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/security/aes128.cpp"
