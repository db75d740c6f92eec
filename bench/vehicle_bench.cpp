// SPDX-License-Identifier: MIT
// Vehicle figures: host cost of one 1 kHz step of the quadrotor and of the flight controller,
// of one reading of each sensor, and how many simulated seconds per wall second one drone flies
// the paper's circle (radius 1.5 m, 0.95 m/s mean, 0.8 m, 30 s; §V) on its own truth, with and
// without its sensors; also the tracking error of that flight. Writes the "vehicle" key of
// bench/results.json and prints a table.
//   landloc_bench_vehicle [--out bench/results.json] [--steps 2000000]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench/results_file.hpp"
#include "sim/sensors/flow_sensor.hpp"
#include "sim/sensors/imu.hpp"
#include "sim/sensors/tof_sensor.hpp"
#include "sim/vehicle/commander.hpp"

using namespace landloc;
using namespace landloc::sim;

namespace {

constexpr double kDt = 1e-3;
volatile double g_sink = 0.0;  // keeps the measured work from being optimised away

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ControlState truth_as_estimate(const Quadrotor& q) {
  return {q.state().position_m, q.state().velocity_mps, q.state().attitude, q.state().body_rates_rad_s};
}

// A drone in hover with a small, changing setpoint so that every loop does real work.
struct Hovering {
  QuadrotorParams params;
  Quadrotor quad{params, Rng::stream(1, {1})};
  FlightController controller{params};
  Setpoint sp;
  Hovering() {
    QuadrotorState s;
    s.position_m = {0, 0, 0.8};
    s.motor_rpm = {params.hover_rpm(), params.hover_rpm(), params.hover_rpm(), params.hover_rpm()};
    quad.set_state(s);
    sp.position_m = {0, 0, 0.8};
    sp.motors_on = true;
  }
  void wiggle(long i) { sp.position_m.x() = 0.05 * std::sin(static_cast<double>(i) * 1e-3); }
};

double quadrotor_step_ns(long steps) {
  Hovering h;
  const MotorRpm rpm = h.controller.update(truth_as_estimate(h.quad), h.sp, kDt);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) h.quad.step(rpm, kDt);
  const double s = seconds_since(t0);
  g_sink = g_sink + h.quad.state().position_m.z();
  return s / static_cast<double>(steps) * 1e9;
}

double controller_update_ns(long steps) {
  Hovering h;
  const ControlState state = truth_as_estimate(h.quad);
  double acc = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    h.wiggle(i);
    acc += h.controller.update(state, h.sp, kDt)[0];
  }
  const double s = seconds_since(t0);
  g_sink = g_sink + acc;
  return s / static_cast<double>(steps) * 1e9;
}

double closed_loop_step_ns(long steps) {
  Hovering h;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    h.wiggle(i);
    h.quad.step(h.controller.update(truth_as_estimate(h.quad), h.sp, kDt), kDt);
  }
  const double s = seconds_since(t0);
  g_sink = g_sink + h.quad.state().position_m.x();
  return s / static_cast<double>(steps) * 1e9;
}

template <typename Read>
double sensor_ns(long reads, Read&& read) {
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0;
  for (long i = 0; i < reads; ++i) acc += read(i);
  const double s = seconds_since(t0);
  g_sink = g_sink + acc;
  return s / static_cast<double>(reads) * 1e9;
}

struct CircleFlight {
  double sim_seconds = 0, wall_seconds = 0, rms_m = 0, max_m = 0;
};

// Take-off, transfer, the paper's 30 s circle, landing; RMS/max of truth − setpoint on the circle.
CircleFlight fly_circle(bool with_sensors) {
  const QuadrotorParams params;
  Quadrotor quad(params, Rng::stream(2, {1}));
  FlightController controller(params);
  Commander commander;
  Imu imu(ImuParams{}, Rng::stream(2, {2}));
  FlowSensor flow(FlowSensorParams{}, Rng::stream(2, {3}));
  TofSensor tof(TofSensorParams{}, Rng::stream(2, {4}));
  CircleTrajectory c;
  c.duration_s = 30.0;
  c.speed_mps = c.cruise_speed_for_mean(0.95);
  c.start_time_s = 5.0;
  const double land_at = c.start_time_s + c.duration_s, end = land_at + 3.5;
  commander.takeoff(0.0, 0.8, 2.0);
  bool circling = false, landing = false;
  double sum_sq = 0, max_e = 0, acc = 0;
  long n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const long steps = std::lround(end / kDt);
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * kDt;
    if (!circling && t >= 2.5) {
      commander.circle(t, c);
      circling = true;
    }
    if (!landing && t >= land_at) {
      commander.land(t, 3.0);
      landing = true;
    }
    const Setpoint sp = commander.setpoint(t);
    quad.step(controller.update(truth_as_estimate(quad), sp, kDt), kDt);
    if (with_sensors) {
      acc += imu.sample(quad).accel_mps2[2];
      if (i % 10 == 0) {
        if (const auto f = flow.measure(quad)) acc += f->dpixel_x;
      }
      if (i % 25 == 0) {
        if (const auto m = tof.measure(quad)) acc += m->distance_m;
      }
    }
    if (t >= c.start_time_s && t < land_at) {
      const double e = (quad.state().position_m - commander.setpoint(t + kDt).position_m).norm();
      sum_sq += e * e;
      max_e = std::max(max_e, e);
      ++n;
    }
  }
  CircleFlight f;
  f.wall_seconds = seconds_since(t0);
  f.sim_seconds = static_cast<double>(steps) * kDt;
  f.rms_m = std::sqrt(sum_sq / static_cast<double>(n));
  f.max_m = max_e;
  g_sink = g_sink + acc;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench/results.json";
  long steps = 2'000'000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) {
      steps = std::atol(argv[++i]);
      if (steps < 1000) {
        std::fprintf(stderr, "--steps must be at least 1000\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE] [--steps N]\n", argv[0]);
      return 2;
    }
  }

  const double quad_ns = quadrotor_step_ns(steps);
  const double ctrl_ns = controller_update_ns(steps);
  const double loop_ns = closed_loop_step_ns(steps);

  Hovering h;
  h.quad.step(h.controller.update(truth_as_estimate(h.quad), h.sp, kDt), kDt);
  Imu imu(ImuParams{}, Rng::stream(3, {1}));
  FlowSensor flow(FlowSensorParams{}, Rng::stream(3, {2}));
  TofSensor tof(TofSensorParams{}, Rng::stream(3, {3}));
  const double imu_ns = sensor_ns(steps, [&](long) { return double(imu.sample(h.quad).accel_mps2[2]); });
  const double flow_ns = sensor_ns(steps, [&](long) { return double(flow.measure(h.quad)->dpixel_x); });
  const double tof_ns = sensor_ns(steps, [&](long) { return double(tof.measure(h.quad)->distance_m); });

  const CircleFlight bare = fly_circle(false);
  const CircleFlight sensed = fly_circle(true);

  std::printf("%-36s %12s\n", "host cost", "ns");
  std::printf("%-36s %12.1f\n", "quadrotor step (1 kHz)", quad_ns);
  std::printf("%-36s %12.1f\n", "flight controller update", ctrl_ns);
  std::printf("%-36s %12.1f\n", "quadrotor + controller step", loop_ns);
  std::printf("%-36s %12.1f\n", "IMU sample", imu_ns);
  std::printf("%-36s %12.1f\n", "flow reading", flow_ns);
  std::printf("%-36s %12.1f\n", "ToF reading", tof_ns);
  std::printf("\ncircle flight (%.1f s simulated, truth feedback):\n", bare.sim_seconds);
  std::printf("  body + controller + commander: %.0fx real time\n", bare.sim_seconds / bare.wall_seconds);
  std::printf("  with IMU 1 kHz, flow 100 Hz, ToF 40 Hz: %.0fx real time\n", sensed.sim_seconds / sensed.wall_seconds);
  std::printf("  tracking error on the circle: RMS %.2f cm, max %.2f cm\n", bare.rms_m * 100, bare.max_m * 100);

  nlohmann::json v;
  v["step_ns"] = {{"quadrotor", quad_ns},   {"flight_controller", ctrl_ns}, {"quadrotor_and_controller", loop_ns},
                  {"imu_sample", imu_ns},   {"flow_reading", flow_ns},      {"tof_reading", tof_ns}};
  v["circle_flight"] = {{"sim_seconds", bare.sim_seconds},
                        {"realtime_factor", bare.sim_seconds / bare.wall_seconds},
                        {"realtime_factor_with_sensors", sensed.sim_seconds / sensed.wall_seconds},
                        {"tracking_rms_m", bare.rms_m},
                        {"tracking_max_m", bare.max_m}};
  if (!landloc::bench::merge_results(out, {{"vehicle", v}})) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
