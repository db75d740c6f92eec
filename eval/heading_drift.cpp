// SPDX-License-Identifier: MIT
#include "eval/heading_drift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

namespace landloc::eval {
namespace {

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

double wrap(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace

HeadingStats heading_stats(const io::UsdLog& log, double rest_window_s) {
  HeadingStats out;
  const io::EventLog* pose = log.find("estPose");
  const io::EventLog* gyro = log.find("estGyroscope");
  if (!pose || !gyro || pose->size() < 10 || gyro->size() < 10) {
    out.error = "the log needs estPose and estGyroscope records";
    return out;
  }
  const char* qn[] = {"locSrv.qx", "locSrv.qy", "locSrv.qz", "locSrv.qw"};
  const std::vector<double>* qc[4];
  for (int k = 0; k < 4; ++k) qc[k] = pose->column(qn[k]);
  const auto* gx = gyro->column("gyro.x");
  const auto* gy = gyro->column("gyro.y");
  const auto* gz = gyro->column("gyro.z");
  if (!qc[0] || !qc[1] || !qc[2] || !qc[3] || !gx || !gy || !gz) {
    out.error = "estPose or estGyroscope lacks a variable this analysis needs";
    return out;
  }
  struct Att {
    double t_s;
    Eigen::Quaterniond q;
  };
  std::vector<Att> att;
  for (size_t i = 0; i < pose->size(); ++i) {
    Eigen::Quaterniond q((*qc[3])[i], (*qc[0])[i], (*qc[1])[i], (*qc[2])[i]);
    if (!(q.norm() > 0.5)) continue;  // no pose received yet
    att.push_back({static_cast<double>(pose->timestamps_us()[i]) * 1e-6, q.normalized()});
  }
  if (att.size() < 10) {
    out.error = "fewer than 10 valid mocap attitudes";
    return out;
  }
  std::vector<double> rest;
  for (const Att& a : att) {
    if (a.t_s > att.front().t_s + rest_window_s) break;
    rest.push_back(yaw_of(a.q));
  }
  std::nth_element(rest.begin(), rest.begin() + static_cast<long>(rest.size() / 2), rest.end());
  out.rest_yaw_rad = rest[rest.size() / 2];

  // Integrate the world yaw rate over the gyro records inside the mocap span; compare with the
  // (unwrapped) mocap heading at the same times.
  const double deg = std::numbers::pi / 180.0;
  size_t j = 0;  // attitude index at or before the gyro time
  double integrated = 0.0, mocap = 0.0, prev_t = -1.0, prev_rate = 0.0, prev_yaw = 0.0, start_t = -1.0;
  for (size_t i = 0; i < gyro->size(); ++i) {
    const double t = static_cast<double>(gyro->timestamps_us()[i]) * 1e-6;
    if (t < att.front().t_s || t > att.back().t_s) continue;
    while (j + 1 < att.size() && att[j + 1].t_s <= t) ++j;
    const Eigen::Vector3d w_body((*gx)[i] * deg, (*gy)[i] * deg, (*gz)[i] * deg);
    const double rate = (att[j].q * w_body).z();
    const double yaw = yaw_of(att[j].q);
    if (prev_t >= 0.0) {
      const double dt = t - prev_t;
      integrated += 0.5 * (rate + prev_rate) * dt;  // a logger gap is bridged (trapezoid)
      mocap += wrap(yaw - prev_yaw);
      out.max_abs_drift_rad = std::max(out.max_abs_drift_rad, std::abs(integrated - mocap));
    } else {
      start_t = t;
    }
    prev_t = t;
    prev_rate = rate;
    prev_yaw = yaw;
  }
  if (start_t < 0.0 || prev_t <= start_t) {
    out.error = "no gyro records inside the mocap span";
    return out;
  }
  out.span_s = prev_t - start_t;
  out.gyro_heading_drift_rad = integrated - mocap;
  return out;
}

}  // namespace landloc::eval
