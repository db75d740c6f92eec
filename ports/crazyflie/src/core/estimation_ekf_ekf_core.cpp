// SPDX-License-Identifier: MIT
// Compiles core/estimation/ekf/ekf_core.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/ekf/ekf_core.cpp"
