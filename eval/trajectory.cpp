// SPDX-License-Identifier: MIT
#include "eval/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace landloc::eval {
namespace {

const std::vector<Eigen::Vector3d>& samples_of(const Trajectory& trajectory, Field field) {
  switch (field) {
    case Field::Truth:
      return trajectory.truth_m;
    case Field::Estimate:
      return trajectory.estimate_m;
    case Field::Setpoint:
      break;
  }
  return trajectory.setpoint_m;
}

const char* name_of(Field field) {
  switch (field) {
    case Field::Truth:
      return "truth";
    case Field::Estimate:
      return "estimate";
    case Field::Setpoint:
      break;
  }
  return "setpoint";
}

}  // namespace

Result<SampleRange> select_window(const Trajectory& trajectory, TimeWindow window,
                                  std::initializer_list<Field> used) {
  using R = Result<SampleRange>;
  const std::size_t n = trajectory.t_s.size();
  if (trajectory.truth_m.size() != n || trajectory.estimate_m.size() != n ||
      trajectory.setpoint_m.size() != n) {
    return R::failure("mismatched lengths: t " + std::to_string(n) + ", truth " +
                      std::to_string(trajectory.truth_m.size()) + ", estimate " +
                      std::to_string(trajectory.estimate_m.size()) + ", setpoint " +
                      std::to_string(trajectory.setpoint_m.size()));
  }
  if (n == 0) return R::failure("empty trajectory");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(trajectory.t_s[k])) {
      return R::failure("non-finite time at sample " + std::to_string(k));
    }
    if (k > 0 && !(trajectory.t_s[k] > trajectory.t_s[k - 1])) {
      return R::failure("time not strictly increasing at sample " + std::to_string(k));
    }
  }
  if (std::isnan(window.begin_s) || std::isnan(window.end_s)) {
    return R::failure("window bound is NaN");
  }
  if (window.begin_s > window.end_s) return R::failure("window begins after it ends");

  const auto first = std::lower_bound(trajectory.t_s.begin(), trajectory.t_s.end(), window.begin_s);
  const auto last = std::upper_bound(first, trajectory.t_s.end(), window.end_s);
  const SampleRange range{static_cast<std::size_t>(first - trajectory.t_s.begin()),
                          static_cast<std::size_t>(last - trajectory.t_s.begin())};
  if (range.size() == 0) return R::failure("empty window: no sample inside it");

  for (const Field field : used) {
    const std::vector<Eigen::Vector3d>& samples = samples_of(trajectory, field);
    for (std::size_t k = range.begin; k < range.end; ++k) {
      if (!samples[k].allFinite()) {
        return R::failure(std::string("non-finite ") + name_of(field) + " at sample " +
                          std::to_string(k));
      }
    }
  }
  return R::success(range);
}

}  // namespace landloc::eval
