// SPDX-License-Identifier: MIT
// Compiles core/estimation/ekf/estimator_profile.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/estimation/ekf/estimator_profile.cpp"
