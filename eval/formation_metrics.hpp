// SPDX-License-Identifier: MIT
// Formation keeping between mission-drones (paper §V-B: "we compare the initial distance between
// drones and the distance maintained during the trajectory fly using mocap data"; 13.7 %,
// ±15.6 cm for self-localizing).
#pragma once

#include <cstddef>
#include <span>

#include "eval/result.hpp"
#include "eval/trajectory.hpp"

namespace landloc::eval {

// For every pair (i, j), i < j, of the given MDs, with TRUE positions p and the window's samples
// k = 0..N−1 (the same instants for every MD):
//   d_ij(k) = ‖p_i(k) − p_j(k)‖,   reference d_ij(0) at the window's first sample,
//   e_ij(k) = |d_ij(k) − d_ij(0)|  (m),   r_ij(k) = e_ij(k) / d_ij(0).
// Pooled over all pairs and the samples k = 1..N−1 (sample 0 is the reference, zero by definition):
//   mean_abs_error_m  = mean of e,   mean_relative_error_pct = 100 · mean of r,
//   max_abs_error_m / max_relative_error_pct = the largest e / r (the "bound").
struct RelativeDistanceError {
  double mean_abs_error_m = 0.0;
  double mean_relative_error_pct = 0.0;
  double max_abs_error_m = 0.0;
  double max_relative_error_pct = 0.0;
  std::size_t pairs = 0;
  std::size_t samples_per_pair = 0;  // N − 1
};

// Two MDs closer than this at the window's start have no meaningful relative error.
inline constexpr double kMinReferenceDistanceM = 1e-3;
// Sample instants of different MDs count as the same when they differ by less than this.
inline constexpr double kSampleTimeToleranceS = 1e-6;

// Fails on fewer than two MDs, a window with fewer than two samples, any MD's bad input (see
// select_window; only truth is used), MDs whose window samples differ in number or time, or a
// pair closer than kMinReferenceDistanceM at the start.
Result<RelativeDistanceError> relative_distance_error(std::span<const Trajectory> mission_drones,
                                                      TimeWindow window);

}  // namespace landloc::eval
