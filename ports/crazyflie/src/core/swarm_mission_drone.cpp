// SPDX-License-Identifier: MIT
// Compiles core/swarm/mission_drone.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/mission_drone.cpp"
