# Fault (issue 7): NLOS outliers on 15 % of ranges, exponential excess of mean 0.5 m.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
channel: {nlos_probability: 0.15, nlos_excess_mean_m: 0.5}
