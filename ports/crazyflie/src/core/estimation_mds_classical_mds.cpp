// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/classical_mds.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/classical_mds.cpp"
