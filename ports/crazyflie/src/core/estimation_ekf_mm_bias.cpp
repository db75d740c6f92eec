// SPDX-License-Identifier: MIT
// Compiles core/estimation/ekf/mm_bias.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/ekf/mm_bias.cpp"
