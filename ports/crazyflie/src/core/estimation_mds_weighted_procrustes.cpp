// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/weighted_procrustes.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/weighted_procrustes.cpp"
