// SPDX-License-Identifier: MIT
// The ranging error a flying Crazyflie adds to a link, beyond what static recordings show: slowly
// varying with the geometry (multipath, the antenna pattern as the body moves and tilts), so the
// EKF cannot average it away between updates.
//
// Measured on the UTIL flights (eval/range_residuals, tests/eval/range_residuals_test.cpp): the
// per-pair debiased TDoA residual has a robust σ of 0.169 / 0.177 m (TDoA3 / TDoA2, |r| ≤ 0.5 m)
// against 0.05 m for the static LOS pairs, and its autocorrelation is 0.79 at 20 ms, 0.44 at
// 0.5 s, 0.22 at 1 s, ≈ 0.06 at 2 s (means of the two flights), flown at 0.54 m/s mean speed.
// So ≈ 80 % of the in-flight variance is a process with τ ≈ 0.8 s. A TDoA is the difference of
// two links' errors: per link σ = √(0.8 · 0.173² / 2) ≈ 0.11 m (0.10 m kept), decorrelating over
// 0.83 s · 0.54 m/s ≈ 0.45 m of travel. The white rest is the channel's reception noise already.
//
// Model: per unordered pair, a Gauss–Markov process in the path travelled by its two ends,
// e ← ρ·e + √(1 − ρ²)·σ·w with ρ = exp(−Δd / L), active while either end is above
// min_height_m (the data's airborne threshold); on the ground the static link bias stands alone.
// Whether the measured time scale comes from position or from attitude the data cannot say; the
// model ties it to travel, so a hovering drone sees a nearly constant (bias-like) error.
#pragma once

#include <cstdint>
#include <unordered_map>

#include <Eigen/Core>

#include "sim/random.hpp"

namespace landloc::sim {

struct FlightErrorParams {
  double sigma_m = 0.10;
  double length_m = 0.45;
  double min_height_m = 0.3;
};

class FlightError {
 public:
  FlightError(const FlightErrorParams& params, uint64_t seed) : params_(params), seed_(seed) {}

  // The pair {a, b}'s in-flight error (m) with its ends at p_a, p_b now.
  double at(uint32_t a, uint32_t b, const Eigen::Vector3d& p_a, const Eigen::Vector3d& p_b);

 private:
  struct Link {
    Eigen::Vector3d p_lo, p_hi;
    double value_m = 0.0;
    bool active = false;
    Rng rng;
  };
  FlightErrorParams params_;
  uint64_t seed_;
  std::unordered_map<uint64_t, Link> links_;
};

}  // namespace landloc::sim
