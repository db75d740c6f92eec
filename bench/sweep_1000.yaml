# The sharding figure's study (bench/sweep_speedup.sh): 1 000 tiny cells, 10 packet-loss rates ×
# 10 range-noise levels × 10 seeds, each one MD flying a 5 s circle with ideal landing (≈ 14 s simulated).
base: {system: ideal-landing, mission_drones: 1, circle: {duration_s: 5}}
vary:
  channel.packet_loss: [0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45]
  channel.rx_noise_sigma_m: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
seeds: {first: 1, count: 10}
