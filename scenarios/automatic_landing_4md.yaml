# The paper's automatic-landing experiment with 4 mission-drones (§V-A).
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
