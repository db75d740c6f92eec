// SPDX-License-Identifier: MIT
#include "eval/range_residuals.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace landloc::eval {
namespace {

struct Pose {
  double t_s;
  Eigen::Vector3d tag;
  double z;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

ResidualSeries range_residuals(const io::UsdLog& log, const std::map<int, Eigen::Vector3d>& anchors,
                               const Eigen::Vector3d& tag_offset_m, double min_z_m) {
  ResidualSeries out;
  const io::EventLog* pose = log.find("estPose");
  const io::EventLog* tdoa = log.find("estTDOA");
  const io::EventLog* dist = log.find("estDistance");
  if (pose == nullptr || pose->size() == 0) {
    out.error = "the log has no estPose (mocap) records to compare with";
    return out;
  }
  const bool use_tdoa = tdoa != nullptr && tdoa->size() > 0;
  if (!use_tdoa && (dist == nullptr || dist->size() == 0)) {
    out.error = "the log has neither estTDOA nor estDistance records";
    return out;
  }
  out.mode = use_tdoa ? "tdoa" : "twr";
  const char* names[] = {"locSrv.x", "locSrv.y", "locSrv.z", "locSrv.qx", "locSrv.qy", "locSrv.qz", "locSrv.qw"};
  std::vector<const std::vector<double>*> pc;
  for (const char* n : names) pc.push_back(pose->column(n));
  const io::EventLog* m = use_tdoa ? tdoa : dist;
  std::vector<const std::vector<double>*> mc;
  for (const char* n : use_tdoa ? std::vector<const char*>{"idA", "idB", "distanceDiff"}
                                : std::vector<const char*>{"id", "distance"}) {
    mc.push_back(m->column(n));
  }
  if (std::count(pc.begin(), pc.end(), nullptr) + std::count(mc.begin(), mc.end(), nullptr) > 0) {
    out.error = "estPose or the ranging event lacks a variable this analysis needs";
    return out;
  }
  const uint64_t t0 = std::min(pose->timestamps_us().front(), m->timestamps_us().front());
  std::vector<Pose> poses;
  for (size_t i = 0; i < pose->size(); ++i) {
    Eigen::Quaterniond q((*pc[6])[i], (*pc[3])[i], (*pc[4])[i], (*pc[5])[i]);
    if (!(q.norm() > 0.5)) continue;
    q.normalize();
    const Eigen::Vector3d p((*pc[0])[i], (*pc[1])[i], (*pc[2])[i]);
    poses.push_back({static_cast<double>(pose->timestamps_us()[i] - t0) * 1e-6, p + q * tag_offset_m, p.z()});
  }
  if (poses.size() < 2) {
    out.error = "too few valid estPose records";
    return out;
  }
  // Raw residuals first, then each key's median off.
  std::map<int, std::vector<double>> per_key;
  for (size_t i = 0; i < m->size(); ++i) {
    const double t = static_cast<double>(m->timestamps_us()[i] - t0) * 1e-6;
    const auto it = std::lower_bound(poses.begin(), poses.end(), t, [](const Pose& p, double x) { return p.t_s < x; });
    if (it == poses.end() || it == poses.begin()) continue;
    const auto near = (it->t_s - t < t - (it - 1)->t_s) ? it : it - 1;
    if (std::abs(near->t_s - t) > 0.010 || near->z <= min_z_m) continue;
    // Speed from the neighbouring poses (mocap at ≈ 200–280 Hz).
    const auto a = near == poses.begin() ? near : near - 1;
    const auto b = near + 1 == poses.end() ? near : near + 1;
    const double speed = b->t_s > a->t_s ? (b->tag - a->tag).norm() / (b->t_s - a->t_s) : 0.0;
    ResidualSample s;
    s.t_s = t;
    s.speed_mps = speed;
    if (use_tdoa) {
      const auto A = anchors.find(static_cast<int>((*mc[0])[i]));
      const auto B = anchors.find(static_cast<int>((*mc[1])[i]));
      if (A == anchors.end() || B == anchors.end()) continue;
      // distanceDiff ≈ ‖p − a_idB‖ − ‖p − a_idA‖ (shared/data/README §2, as in mm_tdoa).
      s.key = 256 * A->first + B->first;
      s.r_m = (*mc[2])[i] - ((near->tag - B->second).norm() - (near->tag - A->second).norm());
    } else {
      const auto A = anchors.find(static_cast<int>((*mc[0])[i]));
      if (A == anchors.end()) continue;
      s.key = A->first;
      s.r_m = (*mc[1])[i] - (near->tag - A->second).norm();
    }
    if (!std::isfinite(s.r_m)) continue;
    per_key[s.key].push_back(s.r_m);
    out.samples.push_back(s);
  }
  std::map<int, double>& med = out.key_median_m;
  for (auto& [k, v] : per_key) med[k] = median(v);
  double speed_sum = 0;
  for (auto& s : out.samples) {
    s.r_m -= med[s.key];
    speed_sum += s.speed_mps;
  }
  if (!out.samples.empty()) out.mean_speed_mps = speed_sum / static_cast<double>(out.samples.size());
  return out;
}

std::vector<CorrelationPoint> residual_autocorrelation(const ResidualSeries& series, const std::vector<double>& lags_s,
                                                       double tolerance_s, double clip_m) {
  std::map<int, std::vector<std::pair<double, double>>> by_key;  // time order kept
  for (const auto& s : series.samples) {
    if (std::abs(s.r_m) <= clip_m) by_key[s.key].push_back({s.t_s, s.r_m});
  }
  std::vector<CorrelationPoint> out;
  for (double lag : lags_s) {
    double sxy = 0, sxx = 0, syy = 0;
    size_t n = 0;
    for (const auto& [key, v] : by_key) {
      size_t j = 0;
      for (size_t i = 0; i < v.size(); ++i) {
        // First partner at or after t_i + lag − tolerance; every one up to + tolerance counts.
        j = std::max(j, i + 1);
        while (j < v.size() && v[j].first < v[i].first + lag - tolerance_s) ++j;
        for (size_t k = j; k < v.size() && v[k].first <= v[i].first + lag + tolerance_s; ++k) {
          sxy += v[i].second * v[k].second;
          sxx += v[i].second * v[i].second;
          syy += v[k].second * v[k].second;
          ++n;
        }
      }
    }
    CorrelationPoint p;
    p.lag_s = lag;
    p.pairs = n;
    p.correlation = n > 0 && sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
    out.push_back(p);
  }
  return out;
}

std::map<int, double> anchor_biases_from_mocap(const ResidualSeries& series) {
  if (series.mode != "tdoa") return series.key_median_m;
  // Normal equations of min Σ_pairs (b_B − b_A − m_AB)² + (Σ b)², which pins the free common offset
  // at Σ b = 0; solved by Gauss–Seidel (a handful of anchors, a well-conditioned Laplacian + 11ᵀ).
  std::map<int, double> b;
  for (const auto& [key, m] : series.key_median_m) {
    b[key / 256] = 0.0;
    b[key % 256] = 0.0;
  }
  for (int iter = 0; iter < 500; ++iter) {
    double sum = 0.0;
    for (const auto& [id, v] : b) sum += v;
    for (auto& [id, v] : b) {
      double rhs = -(sum - v);  // from (Σ b)²: ∂/∂b_id gives Σ b
      double diag = 1.0;
      for (const auto& [key, m] : series.key_median_m) {
        const int a = key / 256, c = key % 256;
        if (a == c) continue;
        if (c == id) {
          rhs += b[a] + m;
          diag += 1.0;
        } else if (a == id) {
          rhs += b[c] - m;
          diag += 1.0;
        }
      }
      const double next = rhs / diag;
      sum += next - v;
      v = next;
    }
  }
  return b;
}

double robust_sigma(const ResidualSeries& series, double clip_m) {
  std::vector<double> v;
  for (const auto& s : series.samples) {
    if (std::abs(s.r_m) <= clip_m) v.push_back(s.r_m);
  }
  if (v.empty()) return 0.0;
  const double m = median(v);
  for (double& x : v) x = std::abs(x - m);
  return 1.4826 * median(v);
}

ResidualTail residual_tail(const ResidualSeries& series, double k_sigma, double clip_m, double fixed_m) {
  ResidualTail t;
  if (series.samples.empty()) return t;
  t.robust_sigma_m = robust_sigma(series, clip_m);
  t.threshold_m = k_sigma * t.robust_sigma_m;
  std::vector<double> beyond;
  size_t fixed = 0;
  for (const auto& s : series.samples) {
    const double a = std::abs(s.r_m);
    if (a > t.threshold_m) beyond.push_back(a);
    if (a > fixed_m) ++fixed;
  }
  const auto n = static_cast<double>(series.samples.size());
  t.share = static_cast<double>(beyond.size()) / n;
  t.share_beyond_fixed = static_cast<double>(fixed) / n;
  if (!beyond.empty()) t.median_size_m = median(beyond);
  return t;
}

}  // namespace landloc::eval
