// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/top_eigen.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/top_eigen.cpp"
