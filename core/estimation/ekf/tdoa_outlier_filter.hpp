// SPDX-License-Identifier: MIT
// The stock Crazyflie's TDoA outlier filter (crazyflie-firmware outlierFilterTdoa, its default
// since 2023; behaviour as its documentation states it): an integrator counts the milliseconds
// of samples whose innovation is within 2σ up (to 300 ms) and of the others down (to 0). While the
// filter is open every sample passes; it closes when the integrator exceeds 90 % and then passes
// only innovations under 2.5σ; it opens again below 10 %, so a diverged filter can recover. A
// range difference longer than the anchors' separation is impossible and always dropped.
#pragma once

#include <cstdint>

#include "core/estimation/ekf/measurements.hpp"

namespace landloc::est {

class TdoaOutlierFilter {
 public:
  static constexpr float kIntegratorMs = 300.0f;
  static constexpr float kMaxStepMs = kIntegratorMs / 10.0f;  // a long silence counts as 30 ms
  static constexpr float kOpenBelow = 0.1f * kIntegratorMs;
  static constexpr float kCloseAbove = 0.9f * kIntegratorMs;
  static constexpr float kCountWithinStd = 2.0f;
  static constexpr float kAcceptWithinStd = 2.5f;

  // `innovation_m` = measured − predicted range difference; `now_ms` the estimator's clock.
  bool accept(const TdoaMeasurement& m, float innovation_m, uint32_t now_ms);
  void reset() { *this = TdoaOutlierFilter{}; }
  bool open() const { return open_; }

 private:
  float integrator_ms_ = 0.0f;
  bool open_ = true;
  uint32_t last_ms_ = 0;
};

}  // namespace landloc::est
