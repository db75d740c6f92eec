// SPDX-License-Identifier: MIT
// Compiles core/swarm/broadcast_twr/broadcast_frames.cpp into the firmware build (Kbuild cannot list objects outside the app).
#include "core/swarm/broadcast_twr/broadcast_frames.cpp"
