// SPDX-License-Identifier: MIT
// Compiles core/swarm/swarm_messages.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/swarm_messages.cpp"
