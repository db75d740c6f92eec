# Fault (issue 18): the attacker against broadcast DS-TWR (`ranging: {mode: broadcast-twr}`): it
# replays recorded responses and finals, and forges responses under AD3's id in AD3's slot (AD3
# dies 5 s into the service, leaving its slot free air) announcing a point 3–4 m off with a
# plausible returned range; the swarm seals responses and finals and verifies them before use;
# AD0's authentication state reboots 10 s into the service (epoch change).
# The key is a simulation test key: never use it on a drone (README "Security").
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
ranging: {mode: broadcast-twr}
faults: {ad_failure: {index: 3, after_s: 5}, attacker: {rate_hz: 200, kinds: [replay, forge-coordinates]}}
security: {enabled: true, key_hex: "000102030405060708090a0b0c0d0e0f", reboot_after_s: 10}
