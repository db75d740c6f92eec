# Fault (issue 7): AD0 dies after take-off, before the anchor self-localization; AD1 takes over as its leader and three ADs localize and serve.
system: self-localizing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {asl_leader_failure: true}
