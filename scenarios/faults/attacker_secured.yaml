# Fault (issue 18): an attacker who speaks the protocol, 200 frames/s (replays, forged coordinate
# polls under real AD ids, forged MD-count and ASL broadcasts) against a swarm with frame
# authentication; AD0's authentication state reboots 10 s into the service (epoch change).
# The key is a simulation test key: never use it on a drone (README "Security").
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {attacker: {rate_hz: 200, kinds: [replay, forge-coordinates, md-count, asl]}}
security: {enabled: true, key_hex: "000102030405060708090a0b0c0d0e0f", reboot_after_s: 10}
