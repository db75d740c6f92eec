// SPDX-License-Identifier: MIT
// The metrics of one mission (eval/) and their aggregation over repetitions, in the shape of
// results.json (README "Metrics").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/mission.hpp"

namespace landloc::app {

struct RunMetrics {
  double l_rmse_m = 0;           // pooled over every MD's samples in the window
  double c_rmse_m = 0;           // mean over MDs (each with its own shift)
  double shift_m = 0;            // mean shift-vector norm over MDs
  double relative_distance_pct = 0;
  double relative_distance_m = 0;
  double round_period_s = 0;
  std::optional<double> landing_error_m;  // automatic and self-localizing only
  std::optional<double> asl_latency_s;    // self-localizing only
  std::optional<double> asl_ranging_s;
  double md_power_w = 0;
  std::optional<double> ad_power_w;       // not for the powered LPS anchors
  double max_error_m = 0;                 // worst 3D estimate error of any MD in its window (divergence check)
  std::optional<double> anchor_frame_error_m;  // RMS of announced − true over the live ADs (eval/frame_metrics.hpp)
  std::optional<double> l_rmse_aligned_m;  // l-RMSE after the best rigid alignment of the frame onto the truth
                                           // (none when the MDs' samples do not fix a heading: all at one point)
};

// nullopt and `error` set when the mission failed or a metric could not be computed.
std::optional<RunMetrics> measure(const sim::MissionResult& r, std::string* error);

// One row of results.json from the repetitions of one (system, N).
nlohmann::json aggregate(sim::System system, int mission_drones, const std::vector<RunMetrics>& runs);

// Per-drone CSV (t, truth, estimate, setpoint) and the ranges CSV.
std::string trajectory_csv(const sim::MdOutcome& md);
std::string ranges_csv(const sim::MissionResult& r);
nlohmann::json summary_json(const sim::MissionResult& r, const RunMetrics& m);

}  // namespace landloc::app
