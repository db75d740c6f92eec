# The paper's automatic-landing experiment with 8 mission-drones, the landed ADs beaconing and
# the MDs only listening (issue 14: `ranging: {mode: tdoa}`).
system: automatic-landing
mission_drones: 8
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
ranging: {mode: tdoa}
