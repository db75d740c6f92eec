// SPDX-License-Identifier: MIT
#include "eval/frame_metrics.hpp"

#include <cmath>

namespace landloc::eval {

Result<double> anchor_frame_error_m(const std::vector<AnchorPlacement>& anchors) {
  if (anchors.empty()) return Result<double>::failure("anchor frame error: no live anchor");
  double sq = 0.0;
  for (const auto& a : anchors) sq += (a.announced_m - a.truth_m).squaredNorm();
  return Result<double>::success(std::sqrt(sq / static_cast<double>(anchors.size())));
}

Result<FrameAlignment> best_rigid_alignment(const std::vector<Trajectory>& trajectories, const std::vector<TimeWindow>& windows) {
  if (trajectories.size() != windows.size()) return Result<FrameAlignment>::failure("frame alignment: one window per trajectory");
  // Closed form (2D Kabsch in x–y, mean offset in z) on the centred samples.
  Eigen::Vector3d ce = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  const auto each = [&](auto&& f) {
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
      const Trajectory& t = trajectories[i];
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (t.t_s[k] < windows[i].begin_s || t.t_s[k] > windows[i].end_s) continue;
        f(t.estimate_m[k], t.truth_m[k]);
      }
    }
  };
  each([&](const Eigen::Vector3d& e, const Eigen::Vector3d& x) {
    ce += e;
    ct += x;
    ++n;
  });
  if (n < 2) return Result<FrameAlignment>::failure("frame alignment: fewer than 2 samples in the windows");
  ce /= static_cast<double>(n);
  ct /= static_cast<double>(n);
  double a = 0.0, b = 0.0;  // Σ (e·x), Σ (e × x)_z over the centred x–y
  each([&](const Eigen::Vector3d& e0, const Eigen::Vector3d& x0) {
    const Eigen::Vector3d e = e0 - ce, x = x0 - ct;
    a += e.x() * x.x() + e.y() * x.y();
    b += e.x() * x.y() - e.y() * x.x();
  });
  if (!(std::hypot(a, b) > 1e-12)) return Result<FrameAlignment>::failure("frame alignment: the samples do not fix a heading");
  FrameAlignment f;
  f.yaw_rad = std::atan2(b, a);
  const double c = std::cos(f.yaw_rad), s = std::sin(f.yaw_rad);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  f.translation_m = ct - R * ce;
  double sq = 0.0;
  each([&](const Eigen::Vector3d& e, const Eigen::Vector3d& x) { sq += (R * e + f.translation_m - x).squaredNorm(); });
  f.aligned_rmse_m = std::sqrt(sq / static_cast<double>(n));
  f.samples = n;
  return Result<FrameAlignment>::success(f);
}

}  // namespace landloc::eval
