# Fault (issue 18): the broadcast-twr attacker of attacker_broadcast_secured.yaml against a swarm
# WITHOUT frame authentication: the MDs fuse the ranges its forged responses return to its false
# anchor point. The row shows what security is for.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
ranging: {mode: broadcast-twr}
faults: {ad_failure: {index: 3, after_s: 5}, attacker: {rate_hz: 200, kinds: [replay, forge-coordinates]}}
