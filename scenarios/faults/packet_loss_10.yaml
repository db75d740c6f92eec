# Fault (issue 7): 10 % of all frames lost at each receiver (default 1 %).
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
channel: {packet_loss: 0.10}
