// SPDX-License-Identifier: MIT
#include "core/estimation/mds/classical_mds.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "core/estimation/mds/top_eigen.hpp"

namespace landloc::est {

const char* to_string(MdsStatus status) {
  switch (status) {
    case MdsStatus::Ok: return "ok";
    case MdsStatus::BadSize: return "need at least dims + 1 and at most 16 anchors";
    case MdsStatus::BadDistances: return "distance matrix not symmetric, negative, non-finite or with a non-zero diagonal";
    case MdsStatus::Degenerate: return "anchors do not span the requested dimensions";
  }
  return "invalid status";
}

MdsResult classical_mds(const DistanceMatrix& d, int dims) {
  MdsWorkspace work;
  MdsResult out;
  classical_mds(d, dims, work, out);
  return out;
}

void classical_mds(const DistanceMatrix& d, int dims, MdsWorkspace& work, MdsResult& out) {
  out.status = MdsStatus::BadSize;
  out.stress = 0.0f;
  const int n = static_cast<int>(d.rows());
  if (dims < 2 || dims > 3 || n != d.cols() || n < dims + 1 || n > kMaxMdsAnchors) return;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const float v = d(i, j);
      const bool bad = !std::isfinite(v) || v < 0.0f || (i == j && v > 1e-6f) || std::fabs(v - d(j, i)) > 1e-3f * (1.0f + v);
      if (bad) {
        out.status = MdsStatus::BadDistances;
        return;
      }
    }
  }
  // B = −½ J D² J with J = I − 11ᵀ/n: double centring of the squared distances.
  DistanceMatrix& sq = work.squared;
  sq = d.cwiseProduct(d);
  const Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxMdsAnchors, 1> row_mean = sq.rowwise().mean();
  const float all_mean = row_mean.mean();
  DistanceMatrix& B = work.centred;
  B.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) B(i, j) = -0.5f * (sq(i, j) - row_mean(i) - row_mean(j) + all_mean);
  }
  // Only the top `dims` eigenpairs are needed (paper §IV-C: X = V·√Λ of the largest ones):
  // subspace iteration costs O(n²·dims) per iteration where full Jacobi cost O(n³) per sweep.
  TopEigen& eig = work.eigen;
  top_symmetric_eigen(B, dims, work.eigen_work, eig);
  if (!eig.converged) {
    out.status = MdsStatus::Degenerate;
    return;
  }
  out.coordinates = MdsCoordinates::Zero(n, 3);
  const float largest = eig.values(0);
  for (int k = 0; k < dims; ++k) {
    const float lambda = eig.values(k);
    if (!(lambda > 1e-6f * largest) || !(lambda > 0.0f)) {
      out.status = MdsStatus::Degenerate;
      return;
    }
    out.coordinates.col(k) = eig.vectors.col(k) * std::sqrt(lambda);
  }
  float s = 0.0f;
  int pairs = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const float dx = out.coordinates(i, 0) - out.coordinates(j, 0), dy = out.coordinates(i, 1) - out.coordinates(j, 1),
                  dz = out.coordinates(i, 2) - out.coordinates(j, 2);
      const float e = std::sqrt(dx * dx + dy * dy + dz * dz) - d(i, j);
      s += e * e;
      ++pairs;
    }
  }
  out.stress = std::sqrt(s / static_cast<float>(pairs));
  out.status = MdsStatus::Ok;
}

bool fix_gauge(MdsCoordinates& x, int dims) {
  const int n = static_cast<int>(x.rows());
  if (n < 2) return false;
  const Eigen::RowVector3f origin = x.row(0);
  for (int i = 0; i < n; ++i) x.row(i) -= origin;
  const Eigen::Vector3f a1 = x.row(1).transpose();
  if (a1.norm() < 1e-6f) return false;
  // Rotation taking anchor 1 onto +x: in 2D about z; in 3D the shortest rotation.
  Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
  if (dims == 2) {
    const float c = a1.x() / a1.head<2>().norm(), s = a1.y() / a1.head<2>().norm();
    R << c, s, 0, -s, c, 0, 0, 0, 1;
  } else {
    // Shortest rotation of a1 onto +x (Quaternion::FromTwoVectors would pull in an SVD, and with
    // it heap symbols, for its antiparallel case).
    const Eigen::Vector3f u = a1.normalized();
    const Eigen::Vector3f axis = u.cross(Eigen::Vector3f::UnitX());
    const float sin_a = axis.norm(), cos_a = u.x();
    if (sin_a > 1e-6f) {
      R = Eigen::AngleAxisf(std::atan2(sin_a, cos_a), axis / sin_a).toRotationMatrix();
    } else if (cos_a < 0.0f) {
      R = Eigen::AngleAxisf(3.14159265f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    }
  }
  for (int i = 0; i < n; ++i) x.row(i) = (R * x.row(i).transpose()).transpose();
  // Anchor 2 on the x axis (collinear with 0 and 1) leaves the frame undefined.
  if (n > 2 && x.block<1, 2>(2, 1).norm() < 1e-3f * a1.norm()) return false;
  if (n > 2 && x(2, 1) < 0.0f) x.col(1) = -x.col(1);
  if (dims == 3) {
    if (n > 2) {
      // Rotate about x so that anchor 2 lies in the x–y plane (y > 0).
      const float ang = std::atan2(x(2, 2), x(2, 1));
      const Eigen::Matrix3f Rx = Eigen::AngleAxisf(-ang, Eigen::Vector3f::UnitX()).toRotationMatrix();
      for (int i = 0; i < n; ++i) x.row(i) = (Rx * x.row(i).transpose()).transpose();
    }
    if (n > 3 && x(3, 2) < 0.0f) x.col(2) = -x.col(2);
  }
  return true;
}

}  // namespace landloc::est
