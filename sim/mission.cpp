// SPDX-License-Identifier: MIT
#include "sim/mission.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/swarm/anchor_drone.hpp"
#include "sim/paper_layout.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

constexpr uint8_t kFirstMdId = 10;
constexpr double kRampS = 1.5;        // the commander's circle ramps (excluded from evaluation)
constexpr double kCrystalPpm = 10.0;  // ± DW1000 crystal tolerance drawn per device (assumed)

double energy_j(UwbDevice* d, EventQueue& q) { return d->radio().energy().energy_j(q.now()); }

}  // namespace

const char* to_string(System s) {
  switch (s) {
    case System::IdealLanding: return "ideal-landing";
    case System::AutomaticLanding: return "automatic-landing";
    case System::SelfLocalizing: return "self-localizing";
    case System::Lps: return "lps";
  }
  return "?";
}

MissionResult run_mission(const MissionConfig& cfg) {
  MissionResult out;
  out.system = cfg.system;
  if (cfg.mission_drones < 1 || cfg.mission_drones > 16) {
    out.error = "mission_drones must be between 1 and 16";
    return out;
  }
  if (!(cfg.circle_duration_s > 2 * kRampS + 1.0)) {
    out.error = "circle_duration_s must exceed 4 s (two 1.5 s ramps and some cruise)";
    return out;
  }
  UwbTestbed bed(cfg.channel, cfg.seed);
  EventQueue& q = bed.queue();
  Rng rng = Rng::stream(cfg.seed, {0x3155105});
  const bool lps = cfg.system == System::Lps;
  const int m = lps ? 6 : 4;
  const int n = cfg.mission_drones;

  // --- Anchors ---
  std::vector<std::unique_ptr<Drone>> ad_drones;
  std::vector<UwbDevice*> anchors(m, nullptr);
  out.ads.resize(m);
  for (int i = 0; i < m; ++i) {
    const double ppm = rng.uniform(-kCrystalPpm, kCrystalPpm);
    if (lps) {
      anchors[i] = &bed.add(static_cast<uint8_t>(i), kLpsAnchors[i], ppm);
      out.ads[i].target = out.ads[i].landed = out.ads[i].announced = kLpsAnchors[i];
      continue;
    }
    DroneConfig c;
    c.key = 100u + static_cast<uint32_t>(i);
    const Eigen::Vector3d target(kAdTargets[i].x(), kAdTargets[i].y(), 0.0);
    out.ads[i].target = target;
    if (cfg.system == System::IdealLanding) {
      c.start_position = target;  // put down exactly on the target (paper §IV-A)
    } else {
      const Eigen::Vector3d nominal(kAdTakeoffs[i].x(), kAdTakeoffs[i].y(), 0.0);
      c.start_position = nominal + Eigen::Vector3d(rng.normal(0, cfg.placement_sigma_m), rng.normal(0, cfg.placement_sigma_m), 0.0);
      // Automatic landing starts the EKF at the known take-off point (§IV-B); self-localizing
      // knows nothing and starts its own frame at the origin (§IV-C).
      c.believed_start = cfg.system == System::AutomaticLanding ? nominal : Eigen::Vector3d::Zero();
    }
    UwbDeviceConfig u;
    u.id = static_cast<uint8_t>(i);
    u.radio.crystal_ppm = ppm;
    c.uwb = u;
    ad_drones.push_back(std::make_unique<Drone>(q, &bed.medium(), c, cfg.seed));
    anchors[i] = ad_drones.back()->uwb();
    ad_drones.back()->start();
  }

  // --- Getting the ADs to their landing points ---
  double t_serve = 0.5;
  std::vector<std::unique_ptr<swarm::AslRole>> asl;
  bool asl_failed = false;
  const auto fly_to_target_and_land = [&](int i, double t0) {
    Drone& d = *ad_drones[i];
    const Eigen::Vector3d from = d.estimated_position();
    const Eigen::Vector3d& target = out.ads[i].target;
    const double duration = std::max(2.0, (target - from).head<2>().norm() / cfg.ad_speed_mps);
    d.commander().go_to(t0, target.x(), target.y(), cfg.ad_cruise_height_m, 0.0, duration);
    d.commander().land(t0 + duration + 0.5, 2.0);
    return t0 + duration + 0.5 + 2.0 + 1.0;  // landed and settled
  };
  if (cfg.system == System::AutomaticLanding) {
    for (auto& d : ad_drones) d->commander().takeoff(0.5, cfg.ad_cruise_height_m, 1.5);
    q.run_until(from_seconds(2.5));
    for (int i = 0; i < m; ++i) t_serve = std::max(t_serve, fly_to_target_and_land(i, 2.5));
  } else if (cfg.system == System::SelfLocalizing) {
    for (auto& d : ad_drones) d->commander().takeoff(0.5, cfg.ad_cruise_height_m, 1.5);
    q.run_until(from_seconds(2.5));
    // Anchor self-localization while hovering.
    for (int i = 0; i < m; ++i) {
      swarm::AslConfig a;
      a.index = static_cast<uint8_t>(i);
      a.anchors = static_cast<uint8_t>(m);
      a.measurements_per_pair = cfg.asl_measurements_per_pair;
      a.hover_height_m = static_cast<float>(cfg.ad_cruise_height_m);
      UwbDevice* dev = anchors[i];
      asl.push_back(std::make_unique<swarm::AslRole>(dev->node(), dev->initiator(), dev->messenger(), a));
      swarm::AslRole* role = asl.back().get();
      dev->set_handler(role);
      dev->on_result = [role](const uwb::RangeResult& r) { role->on_range(r); };
    }
    for (int i = m - 1; i >= 0; --i) anchors[i]->arm_timeout(asl[i]->begin(anchors[i]->radio()));
    const double asl_start = to_seconds(q.now());
    while (true) {
      q.run_until(q.now() + from_seconds(0.01));
      const bool all_done = std::all_of(asl.begin(), asl.end(), [](const auto& r) { return r->done(); });
      const bool failed = std::any_of(asl.begin(), asl.end(), [](const auto& r) { return r->phase() == swarm::AslPhase::Failed; });
      if (all_done) break;
      if (failed || to_seconds(q.now()) > asl_start + 15.0) {
        asl_failed = true;
        break;
      }
    }
    out.asl_ran = true;
    out.asl = asl[0]->timings();
    if (asl_failed) {
      out.error = "anchor self-localization did not complete";
      return out;
    }
    // Each AD takes its ASL position as its estimate; the frame is AD0's nominal take-off point
    // with AD1 along +x (the paper's take-off layout puts AD1 on +x of AD0 and AD2 at y > 0).
    const double t_reset = to_seconds(q.now());
    for (int i = 0; i < m; ++i) {
      Drone& d = *ad_drones[i];
      const float* p = asl[i]->position();
      const Eigen::Vector3f pos(p[0] + static_cast<float>(kAdTakeoffs[0].x()), p[1] + static_cast<float>(kAdTakeoffs[0].y()),
                                d.estimator().state().position.z());
      const Eigen::Matrix3f R = d.estimator().state().attitude.toRotationMatrix();
      const float yaw = std::atan2(R(1, 0), R(0, 0));
      d.estimator().reset_known(pos, yaw, 0.05f);
      d.commander().hold_in_new_frame(t_reset, pos.cast<double>(), yaw);
      anchors[i]->set_handler(nullptr);
      anchors[i]->on_result = [&d](const uwb::RangeResult& r) { d.handle_range(r); };
    }
    q.run_until(q.now() + from_seconds(0.6));
    for (int i = 0; i < m; ++i) t_serve = std::max(t_serve, fly_to_target_and_land(i, to_seconds(q.now())));
  }
  q.run_until(from_seconds(t_serve));

  // --- The ADs serve the MDs (paper §IV): AD0 leads, AD_i follows i·slot later ---
  std::vector<std::unique_ptr<swarm::AnchorDroneRole>> serve;
  std::vector<double> ad_energy0(m);
  for (int i = 0; i < m; ++i) {
    if (!lps) {
      const Drone& d = *ad_drones[i];
      out.ads[i].landed = d.body().state().position_m;
      out.ads[i].announced = cfg.system == System::IdealLanding ? out.ads[i].target : d.estimated_position();
    }
    swarm::AnchorDroneConfig a;
    a.index = static_cast<uint8_t>(i);
    a.anchors = static_cast<uint8_t>(m);
    a.mission_drones = static_cast<uint8_t>(n);
    a.first_md_id = kFirstMdId;
    a.slot_us = cfg.slot_us;
    UwbDevice* dev = anchors[i];
    serve.push_back(std::make_unique<swarm::AnchorDroneRole>(dev->node(), dev->initiator(), dev->messenger(), a));
    const Eigen::Vector3f p = out.ads[i].announced.cast<float>();
    serve.back()->set_position(p.data());
    dev->set_handler(serve.back().get());
    ad_energy0[i] = energy_j(dev, q);
  }
  for (int i = m - 1; i >= 1; --i) anchors[i]->arm_timeout(serve[i]->start(anchors[i]->radio()));
  q.run_until(q.now() + from_microseconds(1000));
  anchors[0]->arm_timeout(serve[0]->start(anchors[0]->radio()));
  const double t_serving = to_seconds(q.now());

  // --- Mission-drones: on the ground at their entry points of the circle, EKF position unknown ---
  std::vector<std::unique_ptr<Drone>> mds;
  out.mds.resize(n);
  const double t_takeoff = t_serving + 2.0;  // ranges first, so the EKF has converged on the ground
  const double t_circle = t_takeoff + 3.0;
  out.circle_from_s = t_circle + kRampS;
  out.circle_to_s = t_circle + cfg.circle_duration_s - kRampS;
  for (int j = 0; j < n; ++j) {
    const double phase = 2.0 * std::numbers::pi * j / n;
    DroneConfig c;
    c.key = 200u + static_cast<uint32_t>(j);
    c.start_position = {cfg.circle_radius_m * std::cos(phase), cfg.circle_radius_m * std::sin(phase), 0.0};
    c.known_start = false;
    c.unknown_start_xy_std_m = 2.0;
    c.believed_start = Eigen::Vector3d::Zero();
    c.mission.anchors = static_cast<uint8_t>(m);
    c.record_sensors = cfg.record_md_sensors;
    UwbDeviceConfig u;
    u.id = static_cast<uint8_t>(kFirstMdId + j);
    u.radio.crystal_ppm = rng.uniform(-kCrystalPpm, kCrystalPpm);
    c.uwb = u;
    mds.push_back(std::make_unique<Drone>(q, &bed.medium(), c, cfg.seed));
    Drone* d = mds.back().get();
    std::vector<double>* times = &out.mds[j].ranges_from_ad0_s;
    d->uwb()->on_result = [d, times, &q](const uwb::RangeResult& r) {
      if (r.has_range && !r.local_is_initiator && r.peer_id == 0) times->push_back(to_seconds(q.now()));
      d->handle_range(r);
    };
    d->start();
  }
  // While the ranges converge their EKFs on the ground, the MDs' commanders still rest where the
  // estimators started (the origin); once converged, the flight is planned from where each MD
  // believes it stands.
  q.run_until(from_seconds(t_takeoff - 0.05));
  for (int j = 0; j < n; ++j) {
    Drone& d = *mds[j];
    d.commander().set_rest_pose(d.estimated_position(), 0.0);
    CircleTrajectory circle;
    circle.radius_m = cfg.circle_radius_m;
    circle.height_m = cfg.circle_height_m;
    circle.phase_rad = 2.0 * std::numbers::pi * j / n;
    circle.start_time_s = t_circle;
    circle.duration_s = cfg.circle_duration_s;
    circle.speed_mps = circle.cruise_speed_for_mean(cfg.circle_mean_speed_mps);
    d.commander().takeoff(t_takeoff, cfg.circle_height_m, 2.0);
    d.commander().circle(t_takeoff + 2.5, circle);
    d.commander().land(t_circle + cfg.circle_duration_s + 0.5, 2.0);
  }
  q.run_until(from_seconds(out.circle_from_s));
  std::vector<double> md_energy0(n);
  for (int j = 0; j < n; ++j) md_energy0[j] = energy_j(mds[j]->uwb(), q);
  q.run_until(from_seconds(out.circle_to_s));
  const double window = out.circle_to_s - out.circle_from_s;
  for (int j = 0; j < n; ++j) out.mds[j].uwb_power_w = (energy_j(mds[j]->uwb(), q) - md_energy0[j]) / window;
  for (int i = 0; i < m; ++i) {
    out.ads[i].uwb_power_w = (energy_j(anchors[i], q) - ad_energy0[i]) / (to_seconds(q.now()) - t_serving);
  }
  q.run_until(from_seconds(t_circle + cfg.circle_duration_s + 3.5));
  for (int j = 0; j < n; ++j) {
    out.mds[j].log = mds[j]->log();
    out.mds[j].range_log = mds[j]->range_log();
    out.mds[j].sensors = mds[j]->sensor_record();
    out.mds[j].ranges = mds[j]->ranges_received();
  }
  out.sim_seconds = to_seconds(q.now());
  return out;
}

}  // namespace landloc::sim
