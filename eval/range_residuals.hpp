// SPDX-License-Identifier: MIT
// How a real Crazyflie's UWB ranging error behaves in flight: the residuals of a log's TDoA (or
// TWR) records against its mocap pose, and their autocorrelation over time. This is where the
// simulator's in-flight channel error (sim/uwb/channel_model.hpp, `flight_*`) takes its size and
// its time scale from, instead of from the static recordings.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/usd_log.hpp"

namespace landloc::eval {

struct ResidualSample {
  double t_s = 0;
  int key = 0;       // TDoA: 256·idA + idB; TWR: the anchor id
  double r_m = 0;    // measurement − mocap prediction − the key's median
  double speed_mps = 0;  // mocap speed of the tag at that time
};

struct ResidualSeries {
  std::string error;  // empty on success
  std::string mode;   // "tdoa" or "twr"
  std::vector<ResidualSample> samples;  // airborne ones (pose z > min_z), time order
  double mean_speed_mps = 0;            // mean tag speed over them
  std::map<int, double> key_median_m;   // each key's median raw residual (what `samples` has removed)
};

// The per-anchor range biases the mocap gives, for comparison with an estimator's bias states:
// TWR, each anchor's median residual; TDoA (a pair A→B sees b_B − b_A), the least-squares b over
// the pair medians with Σ b = 0 (a common offset cancels in every TDoA, so only differences are
// defined: compare with estimates that have their mean removed too).
std::map<int, double> anchor_biases_from_mocap(const ResidualSeries& series);

// Residuals against the mocap pose nearest in time (within 10 ms), tag antenna at
// pose + R·tag_offset; samples below min_z (on the ground) are left out.
ResidualSeries range_residuals(const io::UsdLog& log, const std::map<int, Eigen::Vector3d>& anchors,
                               const Eigen::Vector3d& tag_offset_m, double min_z_m = 0.3);

struct CorrelationPoint {
  double lag_s = 0;
  double correlation = 0;  // Σ r_i r_j / √(Σ r_i² Σ r_j²) over the pairs
  size_t pairs = 0;
};

// Autocorrelation of the residuals of each key with themselves at the given lags: pairs of
// samples of one key whose time difference is within ±tolerance of the lag. Residuals beyond
// ±clip are left out: the heavy tail is a separate effect (outliers), this measures the core.
std::vector<CorrelationPoint> residual_autocorrelation(const ResidualSeries& series, const std::vector<double>& lags_s,
                                                       double tolerance_s, double clip_m);

// Robust σ (1.4826 · MAD) of the residuals within ±clip.
double robust_sigma(const ResidualSeries& series, double clip_m);

// The gross errors of a series (what a channel's tail must reproduce, issue 16 item 4): the
// residuals beyond k robust σ of the core (σ of the residuals within ±clip), their share of all
// samples and their median magnitude; and the share beyond a fixed distance.
struct ResidualTail {
  double robust_sigma_m = 0;
  double threshold_m = 0;        // k · robust σ
  double share = 0;              // of all samples, beyond threshold_m
  double median_size_m = 0;      // median |r| of those (0 when none)
  double share_beyond_fixed = 0; // beyond fixed_m
};
ResidualTail residual_tail(const ResidualSeries& series, double k_sigma, double clip_m, double fixed_m);

}  // namespace landloc::eval
