# The self-surveying system (issue 15) with 8 mission-drones: fast ASL on the ground, leapfrog
# deployment, landed survey (README "Self-surveying").
system: self-surveying
mission_drones: 8
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
