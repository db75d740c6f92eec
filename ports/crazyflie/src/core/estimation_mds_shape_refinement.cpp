// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/shape_refinement.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/shape_refinement.cpp"
