// SPDX-License-Identifier: MIT
// Compiles core/estimation/mds/anchor_survey.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/mds/anchor_survey.cpp"
