// SPDX-License-Identifier: MIT
// Compiles core/swarm/asl/asl_frame.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/asl/asl_frame.cpp"
