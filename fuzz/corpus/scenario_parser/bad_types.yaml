system: lps
mission_drones: [1, 2]
seed: -1
