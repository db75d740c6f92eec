# Fault (issue 7): USL-looking frames at 1 kHz with a type no node knows.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {foreign_frames_hz: 1000, foreign_kind: unknown-type}
