# Fault (issue 18): the same attacker against a swarm WITHOUT frame authentication: its forged
# MD-count broadcasts (n = 1) make the ADs serve MD0 only, and its forged polls keep the MDs busy.
# The row shows what security is for; its l-RMSE is expected to be far off its twin.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {attacker: {rate_hz: 200, kinds: [replay, forge-coordinates, md-count, asl]}}
