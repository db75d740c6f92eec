# Fault (issue 18): the attacker of attacker_secured.yaml against the self-localizing swarm, whose
# anchor self-localization (start, reports, coordinates) runs over authenticated messages.
# The key is a simulation test key: never use it on a drone (README "Security").
system: self-localizing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {attacker: {rate_hz: 200, kinds: [replay, forge-coordinates, md-count, asl]}}
security: {enabled: true, key_hex: "f0e1d2c3b4a5968778695a4b3c2d1e0f"}
