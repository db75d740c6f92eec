# Fault (issue 7): AD2 dies 5 s after the ADs start serving (the MDs fly on three anchors).
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {ad_failure: {index: 2, after_s: 5}}
