// SPDX-License-Identifier: MIT
// What the app task needs of the drone's estimator, whichever runs: its estimate (the one
// stabilizer.c logs as stateEstimate.*) and, for the self-localizing AD, a reset to a known
// position and yaw in flight (the ASL hand-over). On the drone: app_main.cpp's FirmwareEstimator
// (the log variables; the reset through the out-of-tree estimator, the only one that has one);
// in the host tests: the simulator's estimator.
#pragma once

#include <cstdint>

#include "core/swarm/asl/asl_frame.hpp"

namespace landloc::cf {

struct EstimateNow {
  float position_m[3] = {0.0f, 0.0f, 0.0f};
  float yaw_rad = 0.0f;
};

class EstimatorLink {
 public:
  virtual void read(EstimateNow* out) = 0;
  // False when the running estimator cannot be reset to a given position (the stock EKF).
  virtual bool can_reset() const = 0;
  // Hands the reset over (whole); resets_applied() counts the ones the estimator has applied.
  virtual void request_reset(const swarm::AslEkfReset& reset) = 0;
  virtual uint32_t resets_applied() const = 0;

 protected:
  ~EstimatorLink() = default;
};

}  // namespace landloc::cf
