# Fault (issue 7): the last MD powers on 10 s after the ADs start serving; AD0 broadcasts the new MD count.
system: automatic-landing
mission_drones: 4
seed: 1
circle: {radius_m: 1.5, height_m: 0.8, mean_speed_mps: 0.95, duration_s: 30}
faults: {late_md_join_s: 10}
