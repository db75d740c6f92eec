# A tiny study for the sweep tests (GNU parallel, Slurm): 2 × 2 values × 2 seeds, 8 short missions.
base: {system: ideal-landing, mission_drones: 1, circle: {duration_s: 5}}
vary:
  channel.packet_loss: [0.0, 0.2]
  mission_drones: [1, 2]
seeds: [1, 2]
