// SPDX-License-Identifier: MIT
// Compiles core/estimation/ekf/tdoa_outlier_filter.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/ekf/tdoa_outlier_filter.cpp"
