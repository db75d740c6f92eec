// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/pair_accumulator.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/pair_accumulator.cpp"
