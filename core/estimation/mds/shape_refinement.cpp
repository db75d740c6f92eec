// SPDX-License-Identifier: MIT
#include "core/estimation/mds/shape_refinement.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "core/estimation/mds/weighted_procrustes.hpp"

namespace landloc::est {

const char* to_string(ShapeStatus status) {
  switch (status) {
    case ShapeStatus::Ok: return "ok";
    case ShapeStatus::BadInput: return "dims, anchor count, start size or a pair distance / sigma invalid";
    case ShapeStatus::TooFewAnchors: return "fewer than dims + 1 anchors with enough measured pairs";
    case ShapeStatus::NotRigid: return "the measured pairs do not fix the shape";
  }
  return "invalid status";
}

namespace {

}  // namespace

// ‖x_i − x_j‖ over the first dims coordinates (written out: Eigen's dynamic head() of a 3-vector
// trips GCC's array-bounds warning through its SIMD loads).
float pair_distance(const MdsCoordinates& x, int i, int j, int dims) {
  const float dx = x(i, 0) - x(j, 0), dy = x(i, 1) - x(j, 1), dz = dims == 3 ? x(i, 2) - x(j, 2) : 0.0f;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

namespace {

float huber_rho(float u, float k) {
  const float a = std::fabs(u);
  return a <= k ? 0.5f * u * u : k * a - 0.5f * k * k;
}

}  // namespace

bool ShapeRefiner::used(int i, int j) const {
  return active_[i] && active_[j] && pairs_.std_m[i][j] > 0.0f && !rejected_[i][j];
}

void ShapeRefiner::update_active() {
  // An anchor with fewer than dims measured pairs cannot be placed (a dead AD); dropping one can
  // leave another short, hence the repeat.
  const int n = pairs_.n;
  for (int i = 0; i < n; ++i) active_[i] = true;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      int degree = 0;
      for (int j = 0; j < n; ++j) degree += j != i && used(i, j);
      if (degree < config_.dims) active_[i] = false, changed = true;
    }
  }
}

float ShapeRefiner::cost_of(const MdsCoordinates& x) const {
  float c = 0.0f;
  for (int i = 0; i < pairs_.n; ++i) {
    for (int j = i + 1; j < pairs_.n; ++j) {
      if (!used(i, j)) continue;
      const float h = pair_distance(x, i, j, config_.dims);
      c += huber_rho((pairs_.distance_m[i][j] - h) / pairs_.std_m[i][j], config_.huber_k);
    }
  }
  return c;
}

void ShapeRefiner::build_normal(bool robust_weights) {
  const int n = pairs_.n, d = config_.dims, P = n * d;
  normal_.setZero(P, P);
  gradient_.setZero(P);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!used(i, j)) continue;
      const Eigen::Vector3f diff = (x_.row(i) - x_.row(j)).transpose();
      const float h = pair_distance(x_, i, j, d);
      if (!(h > 1e-6f)) continue;  // coincident anchors: no direction (the start is degenerate)
      const float sigma = pairs_.std_m[i][j], r = pairs_.distance_m[i][j] - h, u = r / sigma;
      float w = 1.0f / (sigma * sigma);
      if (robust_weights && std::fabs(u) > config_.huber_k) w *= config_.huber_k / std::fabs(u);
      // h = ‖x_i − x_j‖: ∂h/∂x_i = e, ∂h/∂x_j = −e (e the unit vector from j to i).
      for (int a = 0; a < d; ++a) {
        const float ea = diff(a) / h;
        gradient_(i * d + a) += w * r * ea;
        gradient_(j * d + a) -= w * r * ea;
        for (int b = 0; b < d; ++b) {
          const float v = w * ea * diff(b) / h;
          normal_(i * d + a, i * d + b) += v;
          normal_(j * d + a, j * d + b) += v;
          normal_(i * d + a, j * d + b) -= v;
          normal_(j * d + a, i * d + b) -= v;
        }
      }
    }
  }
}

float ShapeRefiner::build_gauge() {
  // Orthonormal translations and infinitesimal rotations of the active anchors about their centroid.
  const int n = pairs_.n, d = config_.dims, P = n * d;
  const int g = d == 2 ? 3 : 6;
  gauge_.setZero(P, g);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (active_[i]) centroid += x_.row(i).transpose(), ++m;
  }
  centroid /= static_cast<float>(m);
  for (int i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    const Eigen::Vector3f p = x_.row(i).transpose() - centroid;
    for (int a = 0; a < d; ++a) gauge_(i * d + a, a) = 1.0f;
    if (d == 2) {
      gauge_(i * d + 0, 2) = -p.y();
      gauge_(i * d + 1, 2) = p.x();
    } else {
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3f v = Eigen::Vector3f::Unit(axis).cross(p);
        for (int a = 0; a < 3; ++a) gauge_(i * d + a, 3 + axis) = v(a);
      }
    }
  }
  int kept = 0;
  for (int c = 0; c < g; ++c) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int l = 0; l < kept; ++l) gauge_.col(c) -= gauge_.col(l).dot(gauge_.col(c)) * gauge_.col(l);
    }
    const float norm = gauge_.col(c).norm();
    if (norm > 1e-4f) {  // a rotation about the line of collinear anchors moves nothing: no gauge
      gauge_.col(kept) = gauge_.col(c) / norm;
      if (kept != c) gauge_.col(c).setZero();
      ++kept;
    } else {
      gauge_.col(c).setZero();
    }
  }
  // Scale of the gauge term: the mean diagonal of the normal matrix over the active parameters.
  float diag = 0.0f;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    for (int a = 0; a < d; ++a) diag += normal_(i * d + a, i * d + a), ++count;
  }
  return count > 0 && diag > 0.0f ? diag / static_cast<float>(count) : 1.0f;
}

bool ShapeRefiner::factor() {
  // Cholesky of factor_ in place (lower triangle; the caller filled it), no second P × P matrix on
  // the stack; a pivot below 1e-6 of the largest diagonal is singular.
  const int P = static_cast<int>(factor_.rows());
  const float scale = factor_.diagonal().maxCoeff();
  for (int k = 0; k < P; ++k) {
    float pivot = factor_(k, k);
    for (int l = 0; l < k; ++l) pivot -= factor_(k, l) * factor_(k, l);
    if (!(pivot > 1e-6f * scale)) return false;
    const float root = std::sqrt(pivot);
    factor_(k, k) = root;
    for (int r = k + 1; r < P; ++r) {
      float v = factor_(r, k);
      for (int l = 0; l < k; ++l) v -= factor_(r, l) * factor_(k, l);
      factor_(r, k) = v / root;
    }
  }
  return true;
}

void ShapeRefiner::solve(Vector& b) const {
  const int P = static_cast<int>(b.rows());
  for (int k = 0; k < P; ++k) {
    float v = b(k);
    for (int l = 0; l < k; ++l) v -= factor_(k, l) * b(l);
    b(k) = v / factor_(k, k);
  }
  for (int k = P - 1; k >= 0; --k) {
    float v = b(k);
    for (int l = k + 1; l < P; ++l) v -= factor_(l, k) * b(l);
    b(k) = v / factor_(k, k);
  }
}

ShapeStatus ShapeRefiner::begin(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config) {
  const int n = pairs.n;
  if ((config.dims != 2 && config.dims != 3) || n < config.dims + 1 || n > kMaxMdsAnchors || start.rows() != n ||
      !start.allFinite() || !(config.huber_k > 0.0f) || !(config.reject_sigma > 0.0f) || config.max_iterations < 1 ||
      config.max_rejected_pairs < 0) {
    return ShapeStatus::BadInput;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const float d = pairs.distance_m[i][j], s = pairs.std_m[i][j];
      if (i == j || !(s > 0.0f)) continue;
      if (!std::isfinite(d) || d < 0.0f || !std::isfinite(s) || d != pairs.distance_m[j][i] || s != pairs.std_m[j][i]) {
        return ShapeStatus::BadInput;
      }
    }
  }
  pairs_ = pairs;
  for (int i = 0; i < n; ++i) pairs_.std_m[i][i] = 0.0f;
  config_ = config;
  x_ = start;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) rejected_[i][j] = false;
  }
  rejected_count_ = 0;
  iterations_ = 0;
  update_active();
  int m = 0;
  for (int i = 0; i < n; ++i) m += active_[i];
  if (m < config.dims + 1) return ShapeStatus::TooFewAnchors;
  mu_ = 1e-3f;
  cost_ = cost_of(x_);
  return ShapeStatus::Ok;
}

bool ShapeRefiner::iterate() {
  const int n = pairs_.n, d = config_.dims, P = n * d;
  build_normal(true);
  const float c = build_gauge();
  for (int attempt = 0; attempt < 8; ++attempt) {
    // Coefficient-wise (lazy) product: at 48 × 6 Eigen would pick its blocked GEMM, whose scratch
    // can come from the heap (malloc is referenced), which core/ must never call.
    factor_.noalias() = (c * gauge_).lazyProduct(gauge_.transpose());
    factor_ += normal_;
    for (int p = 0; p < P; ++p) factor_(p, p) += mu_ * normal_(p, p);
    for (int i = 0; i < n; ++i) {
      if (active_[i]) continue;
      for (int k = 0; k < d; ++k) factor_(i * d + k, i * d + k) = c;  // an inactive anchor stays put
    }
    if (!factor()) {
      mu_ *= 10.0f;
      continue;
    }
    Vector step = gradient_;
    solve(step);
    MdsCoordinates trial = x_;
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < d; ++k) trial(i, k) += step(i * d + k);
    }
    const float trial_cost = cost_of(trial);
    if (trial_cost <= cost_) {
      x_ = trial;
      cost_ = trial_cost;
      mu_ = mu_ * 0.1f > 1e-6f ? mu_ * 0.1f : 1e-6f;
      ++iterations_;
      return step.cwiseAbs().maxCoeff() > config_.step_tolerance_m;
    }
    mu_ *= 10.0f;
  }
  ++iterations_;
  return false;  // no step decreases the cost: converged to float precision
}

int ShapeRefiner::fit() {
  int it = 0;
  while (it < config_.max_iterations && iterate()) ++it;
  return it;
}

bool ShapeRefiner::rigid() {
  const int n = pairs_.n, d = config_.dims;
  build_normal(true);
  const float c = build_gauge();
  // Coefficient-wise (lazy) product: at 48 × 6 Eigen would pick its blocked GEMM, whose scratch
  // can come from the heap (malloc is referenced), which core/ must never call.
  factor_.noalias() = (c * gauge_).lazyProduct(gauge_.transpose());
  factor_ += normal_;
  for (int i = 0; i < n; ++i) {
    if (active_[i]) continue;
    for (int k = 0; k < d; ++k) factor_(i * d + k, i * d + k) = c;
  }
  return factor();
}

int ShapeRefiner::worst_pair(int* wa, int* wb) const {
  float worst = config_.reject_sigma;
  int found = 0;
  for (int i = 0; i < pairs_.n; ++i) {
    for (int j = i + 1; j < pairs_.n; ++j) {
      if (!used(i, j)) continue;
      const float h = pair_distance(x_, i, j, config_.dims);
      const float u = std::fabs(pairs_.distance_m[i][j] - h) / pairs_.std_m[i][j];
      if (u > worst) worst = u, *wa = i, *wb = j, found = 1;
    }
  }
  return found;
}

namespace {

// Field by field: `out = ShapeResult{}` may build a 1 kB temporary on the stack.
void reset(ShapeResult& out) {
  out.status = ShapeStatus::BadInput;
  out.coordinates.resize(0, 3);
  for (int i = 0; i < kMaxMdsAnchors; ++i) {
    out.covariance[i].setZero();
    out.surveyed[i] = false;
    for (int j = 0; j < kMaxMdsAnchors; ++j) out.pair_rejected[i][j] = false;
  }
  out.rejected_pairs = out.used_pairs = out.iterations = 0;
  out.rms_normalized_residual = 0.0f;
}

}  // namespace

ShapeResult ShapeRefiner::finish() {
  ShapeResult out;
  finish(out);
  return out;
}

void ShapeRefiner::finish(ShapeResult& out) {
  reset(out);
  const int n = pairs_.n, d = config_.dims, P = n * d;
  out.coordinates = x_;
  out.iterations = iterations_;
  out.rejected_pairs = rejected_count_;
  for (int i = 0; i < n; ++i) {
    out.surveyed[i] = active_[i];
    out.covariance[i].setZero();
    for (int j = 0; j < n; ++j) out.pair_rejected[i][j] = rejected_[i][j];
  }
  if (!rigid()) {
    out.status = ShapeStatus::NotRigid;
    return;
  }
  // Inverse normal matrix, one column at a time (only each anchor's diagonal block is kept).
  const float c = build_gauge();
  float ss = 0.0f;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!used(i, j)) continue;
      const float h = pair_distance(x_, i, j, d);
      const float u = (pairs_.distance_m[i][j] - h) / pairs_.std_m[i][j];
      ss += u * u;
      ++m;
    }
  }
  int active = 0;
  for (int i = 0; i < n; ++i) active += active_[i];
  const int redundancy = m - (active * d - static_cast<int>(gauge_.cols()));
  const float factor_s2 = redundancy > 0 && ss / static_cast<float>(redundancy) > 1.0f ? ss / static_cast<float>(redundancy) : 1.0f;
  for (int p = 0; p < P; ++p) {
    const int i = p / d, a = p % d;
    if (!active_[i]) continue;
    Vector e = Vector::Zero(P);
    e(p) = 1.0f;
    solve(e);
    for (int b = 0; b < d; ++b) {
      out.covariance[i](a, b) = factor_s2 * (e(i * d + b) - gauge_.row(p).dot(gauge_.row(i * d + b)) / c);
    }
  }
  out.used_pairs = m;
  out.rms_normalized_residual = m > 0 ? std::sqrt(ss / static_cast<float>(m)) : 0.0f;
  out.status = ShapeStatus::Ok;
}

ShapeResult ShapeRefiner::refine(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config) {
  ShapeResult out;
  refine(pairs, start, config, out);
  return out;
}

void ShapeRefiner::refine(const PairSurvey& pairs, const MdsCoordinates& start, const ShapeRefinementConfig& config,
                          ShapeResult& out) {
  const ShapeStatus status = begin(pairs, start, config);
  if (status != ShapeStatus::Ok) {
    reset(out);
    out.status = status;
    out.coordinates = start;
    return;
  }
  fit();
  while (rejected_count_ < config_.max_rejected_pairs) {
    int a = -1, b = -1;
    if (!worst_pair(&a, &b)) break;
    rejected_[a][b] = rejected_[b][a] = true;
    bool all_active[kMaxMdsAnchors];
    for (int i = 0; i < pairs_.n; ++i) all_active[i] = active_[i];
    update_active();
    bool lost = false;
    for (int i = 0; i < pairs_.n; ++i) lost = lost || (all_active[i] && !active_[i]);
    const MdsCoordinates before = x_;
    if (!lost) {
      cost_ = cost_of(x_);
      mu_ = 1e-3f;
      fit();
    }
    if (lost || !rigid()) {  // the pair was needed: keep it, stop rejecting
      rejected_[a][b] = rejected_[b][a] = false;
      for (int i = 0; i < pairs_.n; ++i) active_[i] = all_active[i];
      x_ = before;
      cost_ = cost_of(x_);
      break;
    }
    ++rejected_count_;
  }
  finish(out);
}

bool resolve_reflection(ShapeResult& shape, const MdsCoordinates& commanded, int dims) {
  AlignmentPoint pts[kMaxMdsAnchors];
  return resolve_reflection(shape, commanded, dims, pts);
}

bool resolve_reflection(ShapeResult& shape, const MdsCoordinates& commanded, int dims, AlignmentPoint* pts) {
  const int n = static_cast<int>(shape.coordinates.rows());
  if (commanded.rows() != n || n > kMaxMdsAnchors) return false;
  for (int i = 0; i < n; ++i) {
    pts[i].source = shape.coordinates.row(i).transpose();
    pts[i].target = commanded.row(i).transpose();
    if (dims == 2) pts[i].target.z() = pts[i].source.z();  // only the horizontal layout is commanded
    pts[i].present = shape.surveyed[i];
  }
  ProcrustesConfig config;
  config.dims = dims;
  config.allow_reflection = true;
  config.max_rejected = 0;  // the commanded layout is only roughly where the ADs landed
  const ProcrustesResult r = weighted_procrustes(pts, n, config);
  if (r.status != ProcrustesStatus::Ok) return false;
  for (int i = 0; i < n; ++i) {
    shape.coordinates.row(i) = r.apply(shape.coordinates.row(i).transpose()).transpose();
    shape.covariance[i] = r.rotation * shape.covariance[i] * r.rotation.transpose();
  }
  return true;
}

}  // namespace landloc::est
