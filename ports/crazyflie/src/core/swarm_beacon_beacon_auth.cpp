// SPDX-License-Identifier: MIT
// Compiles core/swarm/beacon/beacon_auth.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/beacon/beacon_auth.cpp"
