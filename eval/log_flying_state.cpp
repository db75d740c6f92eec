// SPDX-License-Identifier: MIT
#include "eval/log_flying_state.hpp"

#include <algorithm>

namespace landloc::eval {

std::vector<FlyingChange> flying_from_tof(const io::EventLog& tof, const LogFlyingParams& p) {
  std::vector<FlyingChange> out;
  const std::vector<double>* z = tof.column("range.zrange");
  const auto& t = tof.timestamps_us();
  if (z == nullptr || t.empty()) return out;
  std::vector<double> start;
  for (size_t i = 0; i < t.size() && static_cast<double>(t[i] - t[0]) <= p.floor_window_s * 1e6; ++i) {
    start.push_back((*z)[i] * 1e-3);
  }
  std::nth_element(start.begin(), start.begin() + static_cast<long>(start.size() / 2), start.end());
  const double floor_m = start[start.size() / 2];
  const auto hold_us = static_cast<uint64_t>(p.hysteresis_s * 1e6);
  bool flying = false, have_above = false;
  uint64_t last_above = 0;
  out.push_back({t[0], false});
  for (size_t i = 0; i < t.size(); ++i) {
    const bool above = (*z)[i] * 1e-3 > floor_m + p.liftoff_margin_m;
    if (above) {
      last_above = t[i];
      have_above = true;
    }
    bool now = flying;
    if (above) now = true;
    else if (flying && have_above && t[i] - last_above > hold_us) now = false;
    if (now != flying) {
      // Landing: the supervisor's 2 s run from the last reading above, not from this one.
      out.push_back({now ? t[i] : last_above + hold_us, now});
      flying = now;
    }
  }
  return out;
}

double flying_agreement(const std::vector<FlyingChange>& a, const std::vector<FlyingChange>& b, uint64_t t0_us,
                        uint64_t t1_us) {
  if (a.empty() || b.empty() || t1_us <= t0_us) return 0.0;
  std::vector<uint64_t> cuts = {t0_us, t1_us};
  for (const auto& c : a) if (c.t_us > t0_us && c.t_us < t1_us) cuts.push_back(c.t_us);
  for (const auto& c : b) if (c.t_us > t0_us && c.t_us < t1_us) cuts.push_back(c.t_us);
  std::sort(cuts.begin(), cuts.end());
  const auto state = [](const std::vector<FlyingChange>& s, uint64_t t) {
    bool f = s.front().flying;
    for (const auto& c : s) {
      if (c.t_us > t) break;
      f = c.flying;
    }
    return f;
  };
  uint64_t same = 0;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (state(a, cuts[i]) == state(b, cuts[i])) same += cuts[i + 1] - cuts[i];
  }
  return static_cast<double>(same) / static_cast<double>(t1_us - t0_us);
}

}  // namespace landloc::eval
