// SPDX-License-Identifier: MIT
// What the estimator consumes, in the units and conventions of the Crazyflie's estimator
// (REFERENCE.md §4). Sensors (real or simulated) produce these; the EKF never sees anything else.
// Body frame: x forward, y left, z up. World frame: z up, gravity −9.81 m/s² along z.
#pragma once

#include <cstdint>

namespace landloc::est {

inline constexpr float kGravityMps2 = 9.81f;

// One IMU sample (1 kHz on the Crazyflie): body rates and specific force (reads +g on z at rest).
struct ImuSample {
  float gyro_rad_s[3] = {0, 0, 0};
  float accel_mps2[3] = {0, 0, 0};
};

// PMW3901 flow as the Crazyflie's flow deck hands it to the estimator (flowMeasurement_t):
// pixel counts accumulated over dt, already mapped to the body axes, so that for a level drone
// at height z moving with body velocity v and rates ω:
//   dpixel_x ≈ dt·Npix/θpix·(v_x/z − ω_y),  dpixel_y ≈ dt·Npix/θpix·(v_y/z + ω_x)
// with Npix = 35, θpix = 0.71674 rad (REFERENCE.md §4). (The deck's raw PMW3901 counts are ten
// times that: the Crazyflie scales them by FLOW_RESOLUTION = 0.1; a log reader applies it.)
struct FlowMeasurement {
  float dpixel_x = 0.0f;
  float dpixel_y = 0.0f;
  float dt_s = 0.01f;
  // σ in these (scaled) units: the Crazyflie's 2 raw counts (REFERENCE.md §4) × 0.1. Taking 2 in
  // scaled units makes flow ten times too weak and a flow-only hover drifts by metres.
  float std_px = 0.2f;
  // σ of dpixel_y when it differs (the Crazyflie's flowMeasurement_t carries stdDevX and
  // stdDevY); 0: std_px for both axes.
  float std_y_px = 0.0f;
};

// VL53L1x distance to the floor along the body −z axis.
struct TofMeasurement {
  float distance_m = 0.0f;
  float std_m = 0.0025f;
};

// A TWR range to a point whose position comes with the measurement (from the anchor's frame).
struct RangeMeasurement {
  float anchor_m[3] = {0, 0, 0};
  float distance_m = 0.0f;
  float std_m = 0.25f;  // REFERENCE.md §4 default
  uint8_t anchor_id = 0;
};

// A range difference ‖p − a1‖ − ‖p − a0‖ (TDoA), for the TDoA model to come.
struct TdoaMeasurement {
  float anchor0_m[3] = {0, 0, 0};
  float anchor1_m[3] = {0, 0, 0};
  float distance_diff_m = 0.0f;
  float std_m = 0.15f;
  uint8_t id0 = 0, id1 = 0;
};

}  // namespace landloc::est
