// SPDX-License-Identifier: MIT
#include "eval/dead_reckoning.hpp"

#include <algorithm>

namespace landloc::eval {

std::vector<DriftWindow> dead_reckoning_drift(const io::UsdLog& log, ReplayConfig config, double window_s, double step_s) {
  std::vector<DriftWindow> out;
  const io::EventLog* pose = log.find("estPose");
  if (pose == nullptr || pose->size() == 0 || window_s <= 0 || step_s <= 0) return out;
  const std::vector<double>* z = pose->column("locSrv.z");
  if (z == nullptr) return out;
  // Airborne span of the pose (log time is from the first record of any event, as in replay_log).
  uint64_t t0 = UINT64_MAX;
  for (const auto& ev : log.events()) {
    if (ev.size() > 0) t0 = std::min(t0, ev.timestamps_us().front());
  }
  std::vector<std::pair<double, bool>> air;
  for (size_t i = 0; i < pose->size(); ++i) {
    air.push_back({static_cast<double>(pose->timestamps_us()[i] - t0) * 1e-6, (*z)[i] > config.airborne_min_z_m});
  }
  config.use_uwb = false;
  config.init_from_truth = true;
  for (double from = air.front().first; from + window_s <= air.back().first; from += step_s) {
    const bool airborne = std::all_of(air.begin(), air.end(), [&](const auto& a) {
      return a.first < from || a.first > from + window_s || a.second;
    });
    if (!airborne) continue;
    config.from_s = from;
    config.to_s = from + window_s;
    const ReplayResult r = replay_log(log, config);
    if (!r.error.empty() || r.samples.size() < 2) continue;
    DriftWindow w;
    w.from_s = from;
    for (size_t k = 1; k < r.samples.size(); ++k) w.travelled_m += (r.samples[k].truth - r.samples[k - 1].truth).norm();
    w.error_xy_m = (r.samples.back().estimate - r.samples.back().truth).head<2>().norm();
    out.push_back(w);
  }
  return out;
}

double drift_per_metre(const std::vector<DriftWindow>& windows) {
  double e = 0, d = 0;
  for (const auto& w : windows) {
    e += w.error_xy_m;
    d += w.travelled_m;
  }
  return d > 0 ? e / d : 0.0;
}

}  // namespace landloc::eval
