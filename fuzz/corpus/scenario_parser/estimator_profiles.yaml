system: automatic-landing
mission_drones: 2
estimator:
  profile: crazyflie-stock
  anchor_drones: {profile: landloc}
