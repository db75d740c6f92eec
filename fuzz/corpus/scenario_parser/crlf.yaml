system: lps
mission_drones: 4
tdma:
  slot_us: 2200
