# Fault (issue 7): 30 % of all frames lost at each receiver: a 4-frame DS-TWR exchange completes with 0.7^3 ≈ 34 %.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
channel: {packet_loss: 0.30}
