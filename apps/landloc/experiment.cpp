// SPDX-License-Identifier: MIT
#include "apps/landloc/experiment.hpp"

#include "apps/landloc/security_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "eval/control_metrics.hpp"
#include "eval/drone_trajectory.hpp"
#include "eval/formation_metrics.hpp"
#include "eval/frame_metrics.hpp"
#include "eval/landing_metrics.hpp"
#include "eval/localization_metrics.hpp"
#include "eval/onboard_metrics.hpp"
#include "eval/statistics.hpp"
#include "eval/trajectory.hpp"

namespace landloc::app {
namespace {

nlohmann::json stat(const std::vector<double>& v) {
  const auto r = eval::mean_std(v);
  if (!r) return nullptr;
  return {{"mean", r->mean}, {"std", r->std}};
}

}  // namespace

std::optional<RunMetrics> measure(const sim::MissionResult& r, std::string* error) {
  if (!r.error.empty()) {
    *error = r.error;
    return std::nullopt;
  }
  RunMetrics m;
  const eval::TimeWindow w{r.circle_from_s, r.circle_to_s};
  std::vector<eval::Trajectory> trajectories;  // the MDs that share the common window
  std::vector<eval::Trajectory> every_md;      // every MD, each in its own window (aligned l-RMSE)
  std::vector<eval::TimeWindow> own_windows;
  double sq = 0, samples = 0, c = 0, shift = 0;
  for (const auto& md : r.mds) {
    const eval::Trajectory t = eval::trajectory_of(md.log);
    if (!md.joined_late) trajectories.push_back(t);
    const eval::TimeWindow own{md.eval_from_s, md.eval_to_s};
    every_md.push_back(t);
    own_windows.push_back(own);
    const auto l = eval::localization_rmse(t, own);
    const auto cr = eval::control_rmse(t, own);
    if (!l || !cr) {
      *error = !l ? l.error() : cr.error();
      return std::nullopt;
    }
    sq += l->rmse_3d_m * l->rmse_3d_m * static_cast<double>(l->samples);
    samples += static_cast<double>(l->samples);
    c += cr->rmse_3d_m / static_cast<double>(r.mds.size());
    shift += cr->shift.norm_m / static_cast<double>(r.mds.size());
    for (size_t k = 0; k < t.t_s.size(); ++k) {
      if (t.t_s[k] < own.begin_s || t.t_s[k] > own.end_s) continue;
      const double e = (t.estimate_m[k] - t.truth_m[k]).norm();
      m.max_error_m = std::isfinite(e) ? std::max(m.max_error_m, e) : std::numeric_limits<double>::infinity();
    }
  }
  m.l_rmse_m = std::sqrt(sq / samples);
  m.c_rmse_m = c;
  m.shift_m = shift;
  if (trajectories.size() >= 2) {
    const auto f = eval::relative_distance_error(trajectories, w);
    if (f) {
      m.relative_distance_pct = f->mean_relative_error_pct;
      m.relative_distance_m = f->mean_abs_error_m;
    }
  }
  const auto aligned = eval::best_rigid_alignment(every_md, own_windows);
  if (aligned) m.l_rmse_aligned_m = aligned->aligned_rmse_m;
  std::vector<eval::AnchorPlacement> placements;
  for (const auto& ad : r.ads) {
    if (!ad.failed) placements.push_back({ad.landed, ad.announced});
  }
  const auto frame = eval::anchor_frame_error_m(placements);
  if (frame) m.anchor_frame_error_m = *frame;
  const auto period = eval::round_period_s(r.mds[0].ranges_from_ad0_s);
  m.round_period_s = period ? *period : 0.0;
  if (r.system == sim::System::AutomaticLanding || r.system == sim::System::SelfLocalizing ||
      r.system == sim::System::SelfSurveying) {
    std::vector<eval::AnchorLanding> a;
    for (const auto& ad : r.ads) {
      if (!ad.failed) a.push_back({ad.landed, ad.announced});  // a dead AD announces nothing
    }
    const auto le = eval::mean_landing_error_m(a);
    if (le) m.landing_error_m = *le;
  }
  if (r.asl_ran) {
    m.asl_latency_s = r.asl.coordinates_sent_us * 1e-6;
    m.asl_ranging_s = r.asl.own_ranging_done_us * 1e-6;
  }
  double p = 0;
  for (const auto& md : r.mds) p += md.uwb_power_w / static_cast<double>(r.mds.size());
  m.md_power_w = p;
  if (r.system != sim::System::Lps) {
    const auto live = static_cast<double>(std::count_if(r.ads.begin(), r.ads.end(), [](const auto& ad) { return !ad.failed; }));
    double q = 0;
    for (const auto& ad : r.ads) {
      if (!ad.failed) q += ad.uwb_power_w / live;
    }
    m.ad_power_w = q;
  }
  return m;
}

nlohmann::json aggregate(sim::System system, int mission_drones, const std::vector<RunMetrics>& runs) {
  std::vector<double> l, c, shift, rel, period, land, asl, mdp, adp, frame, aligned;
  for (const auto& r : runs) {
    l.push_back(r.l_rmse_m);
    if (r.l_rmse_aligned_m) aligned.push_back(*r.l_rmse_aligned_m);
    if (r.anchor_frame_error_m) frame.push_back(*r.anchor_frame_error_m);
    c.push_back(r.c_rmse_m);
    shift.push_back(r.shift_m);
    rel.push_back(r.relative_distance_pct);
    period.push_back(r.round_period_s);
    mdp.push_back(r.md_power_w);
    if (r.landing_error_m) land.push_back(*r.landing_error_m);
    if (r.asl_latency_s) asl.push_back(*r.asl_latency_s);
    if (r.ad_power_w) adp.push_back(*r.ad_power_w);
  }
  const auto mean = [](const std::vector<double>& v) -> nlohmann::json {
    const auto r = eval::mean_std(v);
    return r ? nlohmann::json(r->mean) : nlohmann::json(nullptr);
  };
  nlohmann::json row;
  row["system"] = sim::to_string(system);
  row["mission_drones"] = mission_drones;
  row["repetitions"] = runs.size();
  row["l_rmse_m"] = stat(l);
  row["l_rmse_aligned_m"] = aligned.empty() ? nlohmann::json(nullptr) : stat(aligned);
  row["anchor_frame_error_m"] = frame.empty() ? nlohmann::json(nullptr) : stat(frame);
  row["c_rmse_m"] = stat(c);
  row["landing_error_m"] = land.empty() ? nlohmann::json(nullptr) : stat(land);
  row["shift_m"] = stat(shift);
  row["relative_distance_error"] = stat(rel);
  row["round_period_s"] = mean(period);
  row["asl_latency_s"] = asl.empty() ? nlohmann::json(nullptr) : mean(asl);
  row["md_uwb_power_w"] = stat(mdp);
  row["ad_uwb_power_w"] = adp.empty() ? nlohmann::json(nullptr) : stat(adp);
  return row;
}

std::string trajectory_csv(const sim::MdOutcome& md) {
  std::ostringstream s;
  s.precision(6);
  s << std::fixed << "t,truth_x,truth_y,truth_z,est_x,est_y,est_z,sp_x,sp_y,sp_z\n";
  for (const auto& x : md.log) {
    s << x.t_s << ',' << x.truth.x() << ',' << x.truth.y() << ',' << x.truth.z() << ',' << x.estimate.x() << ','
      << x.estimate.y() << ',' << x.estimate.z() << ',' << x.setpoint.x() << ',' << x.setpoint.y() << ','
      << x.setpoint.z() << '\n';
  }
  return s.str();
}

std::string ranges_csv(const sim::MissionResult& r) {
  std::ostringstream s;
  s.precision(6);
  s << std::fixed << "t,md,anchor,range_m,anchor_x,anchor_y,anchor_z,md_truth_x,md_truth_y,md_truth_z\n";
  for (size_t j = 0; j < r.mds.size(); ++j) {
    for (const auto& x : r.mds[j].range_log) {
      s << x.t_s << ',' << j << ',' << int(x.anchor_id) << ',' << x.range_m << ',' << x.anchor_m.x() << ','
        << x.anchor_m.y() << ',' << x.anchor_m.z() << ',' << x.truth_m.x() << ',' << x.truth_m.y() << ','
        << x.truth_m.z() << '\n';
    }
  }
  return s.str();
}

nlohmann::json summary_json(const sim::MissionResult& r, const RunMetrics& m) {
  nlohmann::json j;
  j["system"] = sim::to_string(r.system);
  j["mission_drones"] = r.mds.size();
  j["ranging_mode"] = sim::to_string(r.ranging_mode);
  j["estimator_profile"] = {{"mission_drones", est::to_string(r.md_estimator)}, {"anchor_drones", est::to_string(r.ad_estimator)}};
  j["evaluation_window_s"] = {r.circle_from_s, r.circle_to_s};
  j["l_rmse_m"] = m.l_rmse_m;
  j["c_rmse_m"] = m.c_rmse_m;
  j["shift_m"] = m.shift_m;
  j["relative_distance_error_pct"] = m.relative_distance_pct;
  j["round_period_s"] = m.round_period_s;
  j["landing_error_m"] = m.landing_error_m ? nlohmann::json(*m.landing_error_m) : nlohmann::json(nullptr);
  j["asl_latency_s"] = m.asl_latency_s ? nlohmann::json(*m.asl_latency_s) : nlohmann::json(nullptr);
  j["md_uwb_power_w"] = m.md_power_w;
  j["ad_uwb_power_w"] = m.ad_power_w ? nlohmann::json(*m.ad_power_w) : nlohmann::json(nullptr);
  j["max_error_m"] = m.max_error_m;
  j["l_rmse_aligned_m"] = m.l_rmse_aligned_m ? nlohmann::json(*m.l_rmse_aligned_m) : nlohmann::json(nullptr);
  j["anchor_frame_error_m"] = m.anchor_frame_error_m ? nlohmann::json(*m.anchor_frame_error_m) : nlohmann::json(nullptr);
  if (r.asl_ran) j["asl_leader"] = r.asl_leader;
  if (r.survey_ran) {
    j["survey_updates"] = r.survey_updates;  // self-surveying: solutions announced while serving
    j["survey_update_max_m"] = r.survey_update_max_m;
  }
  nlohmann::json ads = nlohmann::json::array();
  for (const auto& a : r.ads) {
    ads.push_back({{"target", {a.target.x(), a.target.y(), a.target.z()}},
                   {"landed", {a.landed.x(), a.landed.y(), a.landed.z()}},
                   {"announced", {a.announced.x(), a.announced.y(), a.announced.z()}},
                   {"uwb_power_w", a.uwb_power_w},
                   {"failed", a.failed}});
  }
  j["anchors"] = ads;
  nlohmann::json mds = nlohmann::json::array();
  for (const auto& md : r.mds) {
    // Per anchor id: the EKF's innovation status (PX4-style), so a bad anchor shows by its id.
    nlohmann::json per_anchor = nlohmann::json::object();
    for (const auto& [id, a] : md.anchor_status) {
      per_anchor[std::to_string(id)] = {{"fused", a.fused_count},
                                        {"rejected", a.rejected_count},
                                        {"innovation_rms_m", a.innovation_rms_m()},
                                        {"mean_normalised_innovation_sq", a.mean_normalised_sq()},
                                        {"max_test_ratio", a.max_test_ratio}};
    }
    mds.push_back({{"ranges", md.ranges},
                   {"tdoas", md.tdoas},
                   {"uwb_power_w", md.uwb_power_w},
                   {"evaluation_window_s", {md.eval_from_s, md.eval_to_s}},
                   {"joined_late", md.joined_late},
                   {"per_anchor", per_anchor}});
  }
  j["mission_drones_detail"] = mds;
  j["sim_seconds"] = r.sim_seconds;
  if (has_security_report(r.security)) j["security"] = security_json(r.security);
  return j;
}

}  // namespace landloc::app
