%YAML 1.2
---
system: "ideal-landing"   # quoted
mission_drones: !!int 17
seed: 0x10
circle:
  radius_m: &r 1.5e0
  height_m: 3
  mean_speed_mps: 2.0
  duration_s: 600
anchors:
  placement_sigma_m: 0
  cruise_height_m: 0.2
  speed_mps: 0.1
channel:
  link_bias_mean_m: -2
  packet_loss: 0.99
...
