// SPDX-License-Identifier: MIT
// One drone's flight as the metrics see it: time, the real position (mocap in the paper, the
// simulator's truth here), the onboard estimate and the commanded setpoint, sampled together
// (100 Hz in landloc's runs). Metrics are computed over a time window of these samples.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <vector>

#include "eval/result.hpp"

namespace landloc::eval {

// Sample k is (t_s[k], truth_m[k], estimate_m[k], setpoint_m[k]); all four vectors must have the
// same length and t_s must be finite and strictly increasing. World frame, metres, seconds.
struct Trajectory {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> truth_m;
  std::vector<Eigen::Vector3d> estimate_m;
  std::vector<Eigen::Vector3d> setpoint_m;

  std::size_t size() const { return t_s.size(); }
};

// Closed interval [begin_s, end_s]: the samples with begin_s <= t <= end_s.
struct TimeWindow {
  double begin_s = -std::numeric_limits<double>::infinity();
  double end_s = std::numeric_limits<double>::infinity();

  static TimeWindow whole() { return {}; }
};

// Sample indices [begin, end) of a trajectory; never empty when returned by select_window.
struct SampleRange {
  std::size_t begin = 0;
  std::size_t end = 0;

  std::size_t size() const { return end - begin; }
};

enum class Field { Truth, Estimate, Setpoint };

// The samples of `trajectory` inside `window`, after checking the input: equal vector lengths,
// finite strictly increasing time, a well-formed window (no NaN bound, begin <= end), at least one
// sample inside, and finite values of every field in `used` inside the window (NaN/inf outside the
// window, e.g. an estimate before the filter started, is allowed). The error names the first
// offending sample.
Result<SampleRange> select_window(const Trajectory& trajectory, TimeWindow window,
                                  std::initializer_list<Field> used);

}  // namespace landloc::eval
