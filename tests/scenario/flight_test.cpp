// SPDX-License-Identifier: MIT
// Whole flights of one simulated Crazyflie that flies on its own EKF estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sim/drone.hpp"
#include "sim/paper_layout.hpp"
#include "sim/uwb/tdma_poller.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {


struct Window {
  double from_s, to_s;
};

double rmse(const std::vector<DroneSample>& log, Window w, bool horizontal_only = false) {
  double s = 0;
  int n = 0;
  for (const auto& x : log) {
    if (x.t_s < w.from_s || x.t_s > w.to_s) continue;
    Eigen::Vector3d e = x.estimate - x.truth;
    if (horizontal_only) e.z() = 0;
    s += e.squaredNorm();
    ++n;
  }
  return n ? std::sqrt(s / n) : NAN;
}

TEST(Flight, HoverTwentySecondsOnFlowAndTofOnly) {
  EventQueue q;
  DroneConfig c;
  c.key = 1;
  Drone d(q, nullptr, c, 77);
  d.commander().takeoff(1.0, 0.8, 2.0);
  d.commander().go_to(3.0, 0.0, 0.0, 0.8, 0.0, 20.0);  // hold the take-off point for 20 s
  d.commander().land(23.0, 2.0);
  d.start();
  q.run_until(from_seconds(27.0));
  const DroneSample* end_of_hover = nullptr;
  for (const auto& s : d.log()) {
    if (s.t_s <= 23.0) end_of_hover = &s;
  }
  ASSERT_NE(end_of_hover, nullptr);
  const double drift_xy = (end_of_hover->estimate - end_of_hover->truth).head<2>().norm();
  const double height_error = std::abs(end_of_hover->estimate.z() - end_of_hover->truth.z());
  RecordProperty("estimate_drift_xy_m", std::to_string(drift_xy));
  RecordProperty("height_error_m", std::to_string(height_error));
  // Flow + ToF only: the horizontal position is integrated, so it drifts; the height is observed.
  // Over seeds 1–30 the drift after 20 s is 0.20 m RMS, 0.41 m at most (this seed: 0.39 m).
  EXPECT_LT(drift_xy, 0.60);
  EXPECT_LT(height_error, 0.05);
  EXPECT_NEAR(end_of_hover->truth.z(), 0.8, 0.1);
  // Landed again, motors off, on the floor; the estimate holds still there (zero-velocity
  // updates), instead of walking away on the IMU bias.
  EXPECT_LT(d.body().state().position_m.z(), 0.02);
  Eigen::Vector3d at_25_5 = Eigen::Vector3d::Zero(), at_27 = Eigen::Vector3d::Zero();
  for (const auto& s : d.log()) {
    if (s.t_s <= 25.5) at_25_5 = s.estimate;
    if (s.t_s <= 27.0) at_27 = s.estimate;
  }
  EXPECT_LT((at_27 - at_25_5).norm(), 0.01);
  EXPECT_GT(d.estimator().status(est::Source::AtRest).fused_count, 30u);
}

struct LpsFlight {
  double l_rmse_m = 0;
  uint32_t ranges = 0, rejected = 0;
};

LpsFlight fly_circle_with_lps(uint64_t seed, bool known_start) {
  UwbTestbed bed(ChannelParams{}, seed);
  std::vector<PollingAnchor> anchors;
  for (uint8_t i = 0; i < 6; ++i) {
    UwbDevice& a = bed.add(i, kLpsAnchors[i], -15.0 + 6.0 * i);
    anchors.push_back({&a, kLpsAnchors[i].cast<float>()});
  }
  DroneConfig c;
  c.key = 10;
  c.start_position = {1.5, 0.0, 0.0};
  c.known_start = known_start;
  UwbDeviceConfig u;
  u.id = 10;
  u.radio.crystal_ppm = 9.0;
  c.uwb = u;
  Drone d(bed.queue(), &bed.medium(), c, seed);
  d.commander().takeoff(0.5, 0.8, 2.0);
  CircleTrajectory circle;  // the paper's: r 1.5 m, 0.95 m/s mean, 0.8 m, 30 s
  circle.radius_m = 1.5;
  circle.height_m = 0.8;
  circle.duration_s = 30.0;
  circle.start_time_s = 4.0;
  circle.speed_mps = circle.cruise_speed_for_mean(0.95);
  d.commander().circle(4.0, circle);
  d.commander().land(34.5, 2.0);
  swarm::TdmaSchedule schedule;
  TdmaPoller poller(bed.queue(), schedule, anchors, {10});
  d.start();
  poller.start();
  bed.run_for(37.0);
  LpsFlight out;
  out.l_rmse_m = rmse(d.log(), {4.0, 34.0});
  out.ranges = d.ranges_received();
  out.rejected = d.range_status().rejected_count;
  return out;
}

TEST(Flight, CircleWithSixLpsAnchorsThroughTheSimulatedRadio) {
  const LpsFlight f = fly_circle_with_lps(5, true);
  RecordProperty("l_rmse_m", std::to_string(f.l_rmse_m));
  RecordProperty("ranges", std::to_string(f.ranges));
  RecordProperty("rejected", std::to_string(f.rejected));
  EXPECT_LT(f.l_rmse_m, 0.15);
  // 6 anchors × 3 ms slots: a range every 18 ms per anchor pair set, ≈ 55 Hz per anchor.
  EXPECT_GT(f.ranges, 30u * 6u * 45u);
}

TEST(Flight, CircleFromAnUnknownHorizontalStart) {
  const LpsFlight f = fly_circle_with_lps(6, false);
  RecordProperty("l_rmse_m", std::to_string(f.l_rmse_m));
  EXPECT_LT(f.l_rmse_m, 0.15);
}

}  // namespace
}  // namespace landloc::sim
