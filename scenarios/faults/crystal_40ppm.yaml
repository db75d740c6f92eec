# Fault (issue 7): crystal offsets drawn from ±40 ppm (DW1000 spec ±20 ppm; default here ±10).
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {crystal_ppm_max: 40}
