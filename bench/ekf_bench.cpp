// SPDX-License-Identifier: MIT
// Host cost of the estimator (predict, each update, in ns) and simulated seconds per wall second
// for one drone flying the paper's circle on its EKF with 6 LPS anchors through the simulated
// radio. Writes the "ekf" and "flight" keys of bench/results.json.
//   landloc_bench_ekf [--out bench/results.json]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "bench/results_file.hpp"
#include "core/estimation/ekf/estimator.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tof.hpp"
#include "sim/drone.hpp"
#include "sim/paper_layout.hpp"
#include "sim/uwb/tdma_poller.hpp"
#include "sim/uwb/uwb_testbed.hpp"

using namespace landloc;
using Clock = std::chrono::steady_clock;

namespace {

template <typename F>
double ns_per_call(F&& f, int n) {
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) f(i);
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / n;
}

volatile float g_sink = 0.0f;  // keeps the optimiser from dropping the work

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench/results.json";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE]\n", argv[0]);
      return 2;
    }
  }
  const int n = 200000;
  est::Ekf ekf;
  // Every 1000 calls the filter restarts from a hovering state, so each update is a real one
  // (valid model, passing gate) and not an early exit.
  const auto fresh = [&](int i) {
    if (i % 1000 == 0) ekf.reset({0.5f, 0.2f, 0.8f}, 0.1f, {0.1f, 0.1f, 0.1f});
  };
  est::ImuAverage imu;
  imu.accel_mps2 = {0.1f, -0.2f, 9.81f};
  imu.gyro_rad_s = {0.01f, 0.02f, -0.01f};
  const double predict_ns = ns_per_call(
      [&](int i) {
        fresh(i);
        ekf.predict(imu, 0.01f);
      },
      n);
  est::RangeMeasurement r;
  r.anchor_m[0] = -2.0f;
  r.anchor_m[1] = 2.0f;
  r.std_m = 0.1f;
  est::SourceStatus st;
  const double range_ns = ns_per_call(
      [&](int i) {
        fresh(i);
        r.distance_m = (ekf.state().position - Eigen::Vector3f(-2, 2, 0)).norm() + 0.001f * static_cast<float>(i % 7);
        ekf.fuse(est::range_model(ekf.state(), r), 16.0f, &st, 0);
      },
      n);
  est::FlowMeasurement f;
  f.dpixel_x = 0.05f;
  const Eigen::Vector3f gyro(0.01f, 0.0f, 0.0f);
  uint32_t fused = 0;
  const double flow_ns = ns_per_call(
      [&](int i) {
        fresh(i);
        fused += ekf.fuse(est::flow_model(ekf.state(), f, gyro, 0), 100.0f, &st, 0) == est::FuseResult::Fused;
        fused += ekf.fuse(est::flow_model(ekf.state(), f, gyro, 1), 100.0f, &st, 0) == est::FuseResult::Fused;
      },
      n);
  est::TofMeasurement t;
  t.distance_m = 0.81f;
  const double tof_ns = ns_per_call(
      [&](int i) {
        fresh(i);
        fused += ekf.fuse(est::tof_model(ekf.state(), t), 100.0f, &st, 0) == est::FuseResult::Fused;
      },
      n);
  if (fused != 3u * n) std::fprintf(stderr, "warning: %u of %d updates fused\n", fused, 3 * n);
  g_sink = ekf.state().position.x();
  std::printf("EKF (host, float): predict %.0f ns, range update %.0f ns, flow update (x+y) %.0f ns, ToF update %.0f ns\n",
              predict_ns, range_ns, flow_ns, tof_ns);

  // One drone, the paper's circle, 6 LPS anchors (TDMA 3 ms slots), 37 s simulated.
  sim::UwbTestbed bed(sim::ChannelParams{}, 3);
  const auto& lps = sim::kLpsAnchors;
  std::vector<sim::PollingAnchor> anchors;
  for (uint8_t i = 0; i < 6; ++i) anchors.push_back({&bed.add(i, lps[i], 2.0 * i - 5.0), lps[i].cast<float>()});
  sim::DroneConfig c;
  c.key = 10;
  c.start_position = {1.5, 0, 0};
  sim::UwbDeviceConfig u;
  u.id = 10;
  c.uwb = u;
  sim::Drone d(bed.queue(), &bed.medium(), c, 3);
  d.commander().takeoff(0.5, 0.8, 2.0);
  sim::CircleTrajectory circle;
  circle.start_time_s = 4.0;
  circle.speed_mps = circle.cruise_speed_for_mean(0.95);
  d.commander().circle(4.0, circle);
  d.commander().land(34.5, 2.0);
  sim::TdmaPoller poller(bed.queue(), swarm::TdmaSchedule{}, anchors, {10});
  d.start();
  poller.start();
  const auto w0 = Clock::now();
  bed.run_for(37.0);
  const double wall = std::chrono::duration<double>(Clock::now() - w0).count();
  std::printf("one drone + 6 anchors, 37 s simulated in %.3f s: %.0fx real time\n", wall, 37.0 / wall);

  nlohmann::json j;
  j["ekf"] = {{"predict_ns", predict_ns}, {"update_range_ns", range_ns}, {"update_flow_xy_ns", flow_ns}, {"update_tof_ns", tof_ns}};
  j["flight"] = {{"one_drone_lps_realtime_factor", 37.0 / wall}, {"sim_seconds", 37.0}, {"wall_seconds", wall}};
  if (!bench::merge_results(out, j)) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
