// SPDX-License-Identifier: MIT
#include "eval/flow_residuals.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/estimation/ekf/mm_flow.hpp"

namespace landloc::eval {
namespace {

struct Pose {
  double t_s;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

double robust_sigma(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto med = [](std::vector<double>& x) {
    const auto mid = x.begin() + static_cast<long>(x.size() / 2);
    std::nth_element(x.begin(), mid, x.end());
    return *mid;
  };
  const double m = med(v);
  for (double& x : v) x = std::abs(x - m);
  return 1.4826 * med(v);
}

}  // namespace

FlowResidualStats flow_residuals(const io::UsdLog& log, const ReplayConfig& cfg, double deck_below_body_m) {
  FlowResidualStats out;
  const io::EventLog* pose = log.find("estPose");
  const io::EventLog* flow = log.find("estFlow");
  const io::EventLog* gyro = log.find("estGyroscope");
  if (!pose || !flow || !gyro || pose->size() < 10 || flow->size() < 10 || gyro->size() < 10) {
    out.error = "the log needs estPose, estFlow and estGyroscope records";
    return out;
  }
  const char* pn[] = {"locSrv.x", "locSrv.y", "locSrv.z", "locSrv.qx", "locSrv.qy", "locSrv.qz", "locSrv.qw"};
  std::vector<const std::vector<double>*> pc;
  for (const char* n : pn) pc.push_back(pose->column(n));
  const auto* fx = flow->column("motion.deltaX");
  const auto* fy = flow->column("motion.deltaY");
  const auto* gx = gyro->column("gyro.x");
  const auto* gy = gyro->column("gyro.y");
  if (std::count(pc.begin(), pc.end(), nullptr) > 0 || !fx || !fy || !gx || !gy) {
    out.error = "estPose, estFlow or estGyroscope lacks a variable this analysis needs";
    return out;
  }
  std::vector<Pose> poses;
  for (size_t i = 0; i < pose->size(); ++i) {
    Eigen::Quaterniond q((*pc[6])[i], (*pc[3])[i], (*pc[4])[i], (*pc[5])[i]);
    if (!(q.norm() > 0.5)) continue;
    poses.push_back({static_cast<double>(pose->timestamps_us()[i]) * 1e-6, {(*pc[0])[i], (*pc[1])[i], (*pc[2])[i]}, q.normalized()});
  }
  const auto nearest_pose = [&](double t) {
    auto it = std::lower_bound(poses.begin(), poses.end(), t, [](const Pose& p, double x) { return p.t_s < x; });
    if (it == poses.end()) --it;
    if (it != poses.begin() && t - (it - 1)->t_s < it->t_s - t) --it;
    return it;
  };
  const auto& gt = gyro->timestamps_us();
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  constexpr double kVelocityHalfWindowS = 0.02;  // mocap differenced over ±20 ms
  std::vector<double> meas[2], pred[2];
  const double median_gap = median_flow_gap_s(*flow);
  for (size_t i = 1; i < flow->size(); ++i) {
    const double t = static_cast<double>(flow->timestamps_us()[i]) * 1e-6;
    const double dt = flow_record_interval_s(t - static_cast<double>(flow->timestamps_us()[i - 1]) * 1e-6, median_gap);
    if (dt <= 0.0 || dt > 0.1) continue;
    // The reading covers the last dt: the motion at its middle.
    const double tm = t - 0.5 * dt;
    const auto c = nearest_pose(tm);
    const auto a = nearest_pose(tm - kVelocityHalfWindowS), b = nearest_pose(tm + kVelocityHalfWindowS);
    if (std::abs(c->t_s - tm) > 0.01 || b->t_s - a->t_s < 0.02 || c->p.z() <= cfg.airborne_min_z_m) continue;
    const Eigen::Vector3d v_world = (b->p - a->p) / (b->t_s - a->t_s);
    const Eigen::Matrix3d R = c->q.toRotationMatrix();
    const Eigen::Vector3d v_body = R.transpose() * v_world;
    const auto g = std::lower_bound(gt.begin(), gt.end(), static_cast<uint64_t>(tm * 1e6));
    if (g == gt.end()) continue;
    const size_t gi = static_cast<size_t>(g - gt.begin());
    const double wx = (*gx)[gi] * kDegToRad, wy = (*gy)[gi] * kDegToRad;
    const double z = std::max(static_cast<double>(est::kFlowMinHeightM), c->p.z() - deck_below_body_m);
    const double k = dt * est::kFlowNpix / est::kFlowThetaPixRad;
    const double r22 = R(2, 2);
    const double px = k * (v_body.x() * r22 / z - wy);
    const double py = k * (v_body.y() * r22 / z + wx);
    // The replay's mapping of the deck's raw counts to the estimator's axes and units.
    const double dx = cfg.flow_swap_axes ? (*fy)[i] : (*fx)[i];
    const double dy = cfg.flow_swap_axes ? (*fx)[i] : (*fy)[i];
    meas[0].push_back(cfg.flow_x_sign * 0.1 * dx);
    meas[1].push_back(cfg.flow_y_sign * 0.1 * dy);
    pred[0].push_back(px);
    pred[1].push_back(py);
  }
  out.samples = meas[0].size();
  if (out.samples < 10) {
    out.error = "too few airborne flow records";
    return out;
  }
  for (int ax = 0; ax < 2; ++ax) {
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < meas[ax].size(); ++i) {
      sxy += meas[ax][i] * pred[ax][i];
      sxx += pred[ax][i] * pred[ax][i];
    }
    out.slope[ax] = sxx > 0 ? sxy / sxx : 0.0;
    out.predicted_rms[ax] = std::sqrt(sxx / static_cast<double>(meas[ax].size()));
    std::vector<double> res;
    for (size_t i = 0; i < meas[ax].size(); ++i) res.push_back(meas[ax][i] - out.slope[ax] * pred[ax][i]);
    out.residual_sigma[ax] = robust_sigma(res);
  }
  return out;
}

}  // namespace landloc::eval
