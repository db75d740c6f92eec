// SPDX-License-Identifier: MIT
#include "core/estimation/mds/weighted_procrustes.hpp"

#include <cmath>

#include "core/estimation/mds/symmetric_eigen.hpp"

namespace landloc::est {

const char* to_string(ProcrustesStatus status) {
  switch (status) {
    case ProcrustesStatus::Ok: return "ok";
    case ProcrustesStatus::BadInput: return "dims not 2 or 3, more than 16 points or a covariance not positive definite";
    case ProcrustesStatus::TooFewPoints: return "fewer present points than the rotation needs";
    case ProcrustesStatus::Degenerate: return "the points do not fix a rotation";
  }
  return "invalid status";
}

namespace {

struct Fit {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  float cost = 0.0f;
  bool ok = false;
};

// ‖v‖² over the first dims coordinates.
float squared_norm(const Eigen::Vector3f& v, int dims) {
  return v.x() * v.x() + v.y() * v.y() + (dims == 3 ? v.z() * v.z() : 0.0f);
}

// Scalar weight of a point: the inverse of its mean horizontal (dims 2) or 3D variance. The closed
// forms below need one weight per point; the full covariance is used by the gate.
float weight_of(const AlignmentPoint& p, int dims) {
  const float var = dims == 2 ? 0.5f * (p.covariance(0, 0) + p.covariance(1, 1)) : p.covariance.trace() / 3.0f;
  return 1.0f / var;
}

// Closed-form weighted fit of the points with use[i]; `mirror` reflects the source in y first.
Fit fit(const AlignmentPoint* pts, int n, const bool* use, int dims, bool mirror) {
  Fit f;
  Eigen::Vector3f sc = Eigen::Vector3f::Zero(), tc = Eigen::Vector3f::Zero();
  float wz = 0.0f, wsum = 0.0f, zoff = 0.0f;
  const Eigen::Vector3f m(1.0f, mirror ? -1.0f : 1.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    const float w = weight_of(pts[i], dims);
    const Eigen::Vector3f s = pts[i].source.cwiseProduct(m);
    sc += w * s;
    tc += w * pts[i].target;
    wsum += w;
    const float w_z = 1.0f / pts[i].covariance(2, 2);
    zoff += w_z * (pts[i].target.z() - s.z());
    wz += w_z;
  }
  sc /= wsum;
  tc /= wsum;
  Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
  if (dims == 2) {
    float a = 0.0f, b = 0.0f;  // Σ w (s·e), Σ w (s × e)_z on the centred xy
    for (int i = 0; i < n; ++i) {
      if (!use[i]) continue;
      const float w = weight_of(pts[i], dims);
      const Eigen::Vector3f s = pts[i].source.cwiseProduct(m) - sc, e = pts[i].target - tc;
      a += w * (s.x() * e.x() + s.y() * e.y());
      b += w * (s.x() * e.y() - s.y() * e.x());
    }
    if (!(std::sqrt(a * a + b * b) > 1e-9f)) return f;
    const float th = std::atan2(b, a), c = std::cos(th), sn = std::sin(th);
    R << c, -sn, 0, sn, c, 0, 0, 0, 1;
  } else {
    // Horn (1987): the rotation's quaternion is the top eigenvector of the 4 × 4 matrix built from
    // the weighted cross-covariance M = Σ w s eᵀ.
    Eigen::Matrix3f M = Eigen::Matrix3f::Zero();
    for (int i = 0; i < n; ++i) {
      if (!use[i]) continue;
      const float w = weight_of(pts[i], dims);
      M += w * (pts[i].source.cwiseProduct(m) - sc) * (pts[i].target - tc).transpose();
    }
    SymmetricMatrix K(4, 4);
    const float sxx = M(0, 0), sxy = M(0, 1), sxz = M(0, 2), syx = M(1, 0), syy = M(1, 1), syz = M(1, 2),
                szx = M(2, 0), szy = M(2, 1), szz = M(2, 2);
    K << sxx + syy + szz, syz - szy, szx - sxz, sxy - syx,  //
        syz - szy, sxx - syy - szz, sxy + syx, szx + sxz,   //
        szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy,  //
        sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz;
    const SymmetricEigen e = symmetric_eigen(K);
    if (!e.converged || !(e.values(0) - e.values(1) > 1e-6f * std::fabs(e.values(0)))) return f;
    const float qw = e.vectors(0, 0), qx = e.vectors(1, 0), qy = e.vectors(2, 0), qz = e.vectors(3, 0);
    R << 1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw),  //
        2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw),     //
        2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy);
  }
  f.rotation = R * m.asDiagonal();
  f.translation = tc - R * sc;
  if (dims == 2) f.translation.z() = zoff / wz;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    f.cost += weight_of(pts[i], dims) * squared_norm(f.rotation * pts[i].source + f.translation - pts[i].target, dims);
  }
  f.ok = true;
  return f;
}

Fit best_fit(const AlignmentPoint* pts, int n, const bool* use, const ProcrustesConfig& c) {
  Fit f = fit(pts, n, use, c.dims, false);
  if (c.allow_reflection) {
    const Fit g = fit(pts, n, use, c.dims, true);
    if (g.ok && (!f.ok || g.cost < f.cost)) f = g;
  }
  return f;
}

float mahalanobis2(const AlignmentPoint& p, const Fit& f, int dims) {
  const Eigen::Vector3f r = f.rotation * p.source + f.translation - p.target;
  if (dims == 2) return r.head<2>().dot(p.covariance.topLeftCorner<2, 2>().inverse() * r.head<2>());
  return r.dot(p.covariance.inverse() * r);
}

}  // namespace

ProcrustesResult weighted_procrustes(const AlignmentPoint* pts, int n, const ProcrustesConfig& c) {
  ProcrustesResult out;
  if ((c.dims != 2 && c.dims != 3) || n < 0 || n > kMaxMdsAnchors || pts == nullptr) return out;
  bool use[kMaxMdsAnchors] = {};
  int present = 0;
  for (int i = 0; i < n; ++i) {
    if (!pts[i].present) continue;
    const Eigen::Matrix3f& P = pts[i].covariance;
    const bool finite = P.allFinite() && pts[i].source.allFinite() && pts[i].target.allFinite();
    const float det2 = P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0);
    if (!finite || !(P(0, 0) > 0.0f) || !(det2 > 0.0f) || !(P(2, 2) > 0.0f) || (c.dims == 3 && !(P.determinant() > 0.0f))) {
      return out;
    }
    use[i] = true;
    ++present;
  }
  const int minimum = c.dims == 2 ? 2 : 3;
  if (present < minimum) {
    out.status = ProcrustesStatus::TooFewPoints;
    return out;
  }
  Fit f = best_fit(pts, n, use, c);
  if (!f.ok) {
    out.status = ProcrustesStatus::Degenerate;
    return out;
  }
  // Reject while a point fails the gate against the fit of the others. The candidate is the point
  // whose removal leaves the best fit of the rest (least Σ Mahalanobis² of the others): with few
  // points a 1 m error pulls the fit of all of them, so a good point can look as bad as the wrong
  // one against a fit that still contains it, but the rest fits well only without the wrong one.
  int used = present;
  for (int round = 0; round < c.max_rejected && used > minimum + 1; ++round) {
    int worst = -1;
    float best_rest = 0.0f, worst_d2 = 0.0f;
    for (int i = 0; i < n; ++i) {
      if (!use[i]) continue;
      use[i] = false;
      const Fit g = best_fit(pts, n, use, c);
      use[i] = true;
      if (!g.ok) continue;
      float rest = 0.0f;
      for (int j = 0; j < n; ++j) {
        if (use[j] && j != i) rest += mahalanobis2(pts[j], g, c.dims);
      }
      if (worst < 0 || rest < best_rest) {
        best_rest = rest;
        worst = i;
        // The fit of the m others is itself uncertain: its prediction at a point has roughly
        // (1 + 2/m) times the point's covariance (translation 1/m, rotation about as much again).
        worst_d2 = mahalanobis2(pts[i], g, c.dims) / (1.0f + 2.0f / static_cast<float>(used - 1));
      }
    }
    if (worst >= 0) out.mahalanobis2[worst] = worst_d2;
    if (worst >= 0 && !(worst_d2 > c.gate_chi2)) worst = -1;
    if (worst < 0) break;
    use[worst] = false;
    out.rejected[worst] = true;
    --used;
    f = best_fit(pts, n, use, c);
    if (!f.ok) {
      out.status = ProcrustesStatus::Degenerate;
      return out;
    }
  }
  out.rotation = f.rotation;
  out.translation = f.translation;
  out.reflected = f.rotation.determinant() < 0.0f;
  out.used = used;
  float ss = 0.0f;
  for (int i = 0; i < n; ++i) {
    if (!pts[i].present) continue;
    if (!out.rejected[i]) out.mahalanobis2[i] = mahalanobis2(pts[i], f, c.dims);
    if (use[i]) ss += squared_norm(f.rotation * pts[i].source + f.translation - pts[i].target, c.dims);
  }
  out.rms_residual_m = std::sqrt(ss / static_cast<float>(used));
  out.status = ProcrustesStatus::Ok;
  return out;
}

}  // namespace landloc::est
