// SPDX-License-Identifier: MIT
// Compiles core/swarm/anchor_drone.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/anchor_drone.cpp"
