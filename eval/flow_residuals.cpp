// SPDX-License-Identifier: MIT
#include "eval/flow_residuals.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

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

// Flow records against the model fed with mocap motion: shared by both analyses below.
class FlowPredictor {
 public:
  bool load(const io::UsdLog& log, std::string* error) {
    pose_ = log.find("estPose");
    flow_ = log.find("estFlow");
    gyro_ = log.find("estGyroscope");
    if (!pose_ || !flow_ || !gyro_ || pose_->size() < 10 || flow_->size() < 10 || gyro_->size() < 10) {
      *error = "the log needs estPose, estFlow and estGyroscope records";
      return false;
    }
    const char* pn[] = {"locSrv.x", "locSrv.y", "locSrv.z", "locSrv.qx", "locSrv.qy", "locSrv.qz", "locSrv.qw"};
    std::vector<const std::vector<double>*> pc;
    for (const char* n : pn) pc.push_back(pose_->column(n));
    fx_ = flow_->column("motion.deltaX");
    fy_ = flow_->column("motion.deltaY");
    gx_ = gyro_->column("gyro.x");
    gy_ = gyro_->column("gyro.y");
    if (std::count(pc.begin(), pc.end(), nullptr) > 0 || !fx_ || !fy_ || !gx_ || !gy_) {
      *error = "estPose, estFlow or estGyroscope lacks a variable this analysis needs";
      return false;
    }
    for (size_t i = 0; i < pose_->size(); ++i) {
      Eigen::Quaterniond q((*pc[6])[i], (*pc[3])[i], (*pc[4])[i], (*pc[5])[i]);
      if (!(q.norm() > 0.5)) continue;
      poses_.push_back({static_cast<double>(pose_->timestamps_us()[i]) * 1e-6, {(*pc[0])[i], (*pc[1])[i], (*pc[2])[i]}, q.normalized()});
    }
    median_gap_ = median_flow_gap_s(*flow_);
    return true;
  }
  size_t records() const { return flow_->size(); }
  double time_s(size_t i) const { return static_cast<double>(flow_->timestamps_us()[i]) * 1e-6; }

  struct Reading {
    double measured[2], predicted[2];
    double body_z;  // mocap height of the body origin
  };
  // Record i (≥ 1) against the model at height max(floor_m, deck height) with the deck
  // `deck_below_body_m` below the body origin, or at `height_override_m` when ≥ 0.
  std::optional<Reading> reading(size_t i, const ReplayConfig& cfg, double deck_below_body_m, double height_override_m) const {
    constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
    constexpr double kVelocityHalfWindowS = 0.02;  // mocap differenced over ±20 ms
    const double t = time_s(i);
    const double dt = flow_record_interval_s(t - time_s(i - 1), median_gap_);
    if (dt <= 0.0 || dt > 0.1) return std::nullopt;
    // The reading covers the last dt: the motion at its middle.
    const double tm = t - 0.5 * dt;
    const auto c = nearest_pose(tm);
    const auto a = nearest_pose(tm - kVelocityHalfWindowS), b = nearest_pose(tm + kVelocityHalfWindowS);
    if (std::abs(c->t_s - tm) > 0.01 || b->t_s - a->t_s < 0.02) return std::nullopt;
    const Eigen::Vector3d v_world = (b->p - a->p) / (b->t_s - a->t_s);
    const Eigen::Matrix3d R = c->q.toRotationMatrix();
    const Eigen::Vector3d v_body = R.transpose() * v_world;
    const auto& gt = gyro_->timestamps_us();
    const auto g = std::lower_bound(gt.begin(), gt.end(), static_cast<uint64_t>(tm * 1e6));
    if (g == gt.end()) return std::nullopt;
    const size_t gi = static_cast<size_t>(g - gt.begin());
    const double wx = (*gx_)[gi] * kDegToRad, wy = (*gy_)[gi] * kDegToRad;
    const double z = height_override_m >= 0.0 ? height_override_m
                                              : std::max(static_cast<double>(est::kFlowMinHeightM), c->p.z() - deck_below_body_m);
    const double k = dt * est::kFlowNpix / est::kFlowThetaPixRad;
    const double r22 = R(2, 2);
    Reading r{};
    r.predicted[0] = k * (v_body.x() * r22 / z - wy);
    r.predicted[1] = k * (v_body.y() * r22 / z + wx);
    // The replay's mapping of the deck's raw counts to the estimator's axes and units.
    const double dx = cfg.flow_swap_axes ? (*fy_)[i] : (*fx_)[i];
    const double dy = cfg.flow_swap_axes ? (*fx_)[i] : (*fy_)[i];
    r.measured[0] = cfg.flow_x_sign * 0.1 * dx;
    r.measured[1] = cfg.flow_y_sign * 0.1 * dy;
    r.body_z = c->p.z();
    return r;
  }

 private:
  std::vector<Pose>::const_iterator nearest_pose(double t) const {
    auto it = std::lower_bound(poses_.begin(), poses_.end(), t, [](const Pose& p, double x) { return p.t_s < x; });
    if (it == poses_.end()) --it;
    if (it != poses_.begin() && t - (it - 1)->t_s < it->t_s - t) --it;
    return it;
  }

  const io::EventLog *pose_ = nullptr, *flow_ = nullptr, *gyro_ = nullptr;
  const std::vector<double> *fx_ = nullptr, *fy_ = nullptr, *gx_ = nullptr, *gy_ = nullptr;
  std::vector<Pose> poses_;
  double median_gap_ = 0.01;
};

}  // namespace

FlowResidualStats flow_residuals(const io::UsdLog& log, const ReplayConfig& cfg, double deck_below_body_m) {
  FlowResidualStats out;
  FlowPredictor fp;
  if (!fp.load(log, &out.error)) return out;
  std::vector<double> meas[2], pred[2];
  for (size_t i = 1; i < fp.records(); ++i) {
    const auto r = fp.reading(i, cfg, deck_below_body_m, -1.0);
    if (!r || r->body_z <= cfg.airborne_min_z_m) continue;
    for (int ax = 0; ax < 2; ++ax) {
      meas[ax].push_back(r->measured[ax]);
      pred[ax].push_back(r->predicted[ax]);
    }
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

NearGroundFlowStats near_ground_flow(const io::UsdLog& log, const ReplayConfig& cfg, double below_height_m,
                                     size_t min_records) {
  NearGroundFlowStats out;
  FlowPredictor fp;
  if (!fp.load(log, &out.error)) return out;
  const io::EventLog* tof = log.find("estTOF");
  const std::vector<double>* zr = tof ? tof->column("range.zrange") : nullptr;
  if (!zr || tof->size() < 10) {
    out.error = "the log needs estTOF records (range.zrange) for the deck's height";
    return out;
  }
  const auto& tt = tof->timestamps_us();
  const auto deck_height_m = [&](double t) {
    auto it = std::lower_bound(tt.begin(), tt.end(), static_cast<uint64_t>(t * 1e6));
    if (it == tt.end()) --it;
    return (*zr)[static_cast<size_t>(it - tt.begin())] * 1e-3;
  };
  const double floor_m = est::kFlowMinHeightM;
  // Consecutive near-ground readings form an episode.
  struct Raw {
    double t_s;
    double e[2];
  };
  std::vector<std::vector<Raw>> runs;
  double last_t = -1.0;
  for (size_t i = 1; i < fp.records(); ++i) {
    const double t = fp.time_s(i);
    if (deck_height_m(t) >= below_height_m) continue;
    const auto r = fp.reading(i, cfg, 0.0, floor_m);
    if (!r) continue;
    if (runs.empty() || t - last_t > 0.1) runs.emplace_back();
    runs.back().push_back({t, {r->measured[0] - r->predicted[0], r->measured[1] - r->predicted[1]}});
    last_t = t;
  }
  const double metres_per_unit = floor_m * est::kFlowThetaPixRad / est::kFlowNpix;
  double ss[2] = {0, 0}, lag_num = 0, lag_den = 0, motion_ss = 0;
  size_t n = 0;
  for (const auto& run : runs) {
    if (run.size() < min_records) continue;
    NearGroundEpisode ep;
    ep.from_s = run.front().t_s - fp.time_s(0);
    ep.duration_s = run.back().t_s - run.front().t_s;
    ep.records = run.size();
    for (int ax = 0; ax < 2; ++ax) {
      double sum = 0;
      for (const Raw& x : run) sum += x.e[ax];
      ep.mean_error[ax] = sum / static_cast<double>(run.size());
      ep.spurious_motion_m[ax] = sum * metres_per_unit;
      motion_ss += ep.spurious_motion_m[ax] * ep.spurious_motion_m[ax];
      for (size_t k = 0; k < run.size(); ++k) {
        const double d = run[k].e[ax] - ep.mean_error[ax];
        ss[ax] += d * d;
        lag_den += d * d;
        if (k > 0) lag_num += d * (run[k - 1].e[ax] - ep.mean_error[ax]);
      }
    }
    n += run.size();
    out.episodes.push_back(ep);
  }
  if (out.episodes.empty()) {
    out.error = "no near-ground flow episode (motors running with the deck below the height)";
    return out;
  }
  for (int ax = 0; ax < 2; ++ax) out.error_sigma[ax] = std::sqrt(ss[ax] / static_cast<double>(n));
  out.lag1_correlation = lag_den > 0 ? lag_num / lag_den : 0.0;
  out.spurious_motion_rms_m = std::sqrt(motion_ss / (2.0 * static_cast<double>(out.episodes.size())));
  return out;
}

}  // namespace landloc::eval
