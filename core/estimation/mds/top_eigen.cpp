// SPDX-License-Identifier: MIT
#include "core/estimation/mds/top_eigen.hpp"

#include <cmath>

namespace landloc::est {
namespace {

using Small = Eigen::Matrix<float, kMaxTopEigenpairs, kMaxTopEigenpairs>;

// Jacobi eigen-decomposition of the k × k Ritz matrix t (k ≤ 3: a handful of rotations); on
// return t is diagonal and q holds its eigenvectors as columns.
void small_jacobi(Small& t, Small& q, int k) {
  q.setIdentity();
  for (int sweep = 0; sweep < 12; ++sweep) {
    float off = 0.0f, diag = 0.0f;
    for (int p = 0; p < k; ++p) {
      diag += t(p, p) * t(p, p);
      for (int r = p + 1; r < k; ++r) off += t(p, r) * t(p, r);
    }
    if (off <= 1e-14f * diag || off == 0.0f) return;
    for (int p = 0; p < k; ++p) {
      for (int r = p + 1; r < k; ++r) {
        const float apr = t(p, r);
        if (std::fabs(apr) < 1e-30f) continue;
        const float theta = (t(r, r) - t(p, p)) / (2.0f * apr);
        const float tan_phi = (theta >= 0.0f ? 1.0f : -1.0f) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0f));
        const float c = 1.0f / std::sqrt(tan_phi * tan_phi + 1.0f), s = tan_phi * c;
        for (int m = 0; m < k; ++m) {
          const float amp = t(m, p), amr = t(m, r);
          t(m, p) = c * amp - s * amr;
          t(m, r) = s * amp + c * amr;
        }
        for (int m = 0; m < k; ++m) {
          const float apm = t(p, m), arm = t(r, m);
          t(p, m) = c * apm - s * arm;
          t(r, m) = s * apm + c * arm;
        }
        for (int m = 0; m < k; ++m) {
          const float qmp = q(m, p), qmr = q(m, r);
          q(m, p) = c * qmp - s * qmr;
          q(m, r) = s * qmp + c * qmr;
        }
      }
    }
  }
}

// The iteration works on plain arrays: Eigen's runtime-sized products carry a dispatch and
// blocking overhead that, at -Os on the Cortex-M4, cost several times the 16 × 16 × 3 arithmetic.
using Block = float[kMaxEigenSize][kMaxTopEigenpairs];

float dot_columns(const Block& x, int p, const Block& y, int r, int n) {
  float s = 0.0f;
  for (int m = 0; m < n; ++m) s += x[m][p] * y[m][r];
  return s;
}

// Modified Gram–Schmidt, twice (float loses orthogonality once), on the k columns of v. A column
// that vanishes (rank below k) is replaced by the unit vector least represented so far.
void orthonormalize(Block& v, int n, int k) {
  for (int j = 0; j < k; ++j) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int l = 0; l < j; ++l) {
        const float c = dot_columns(v, l, v, j, n);
        for (int m = 0; m < n; ++m) v[m][j] -= c * v[m][l];
      }
    }
    float norm = std::sqrt(dot_columns(v, j, v, j, n));
    if (!(norm > 1e-20f)) {
      int best = 0;
      float least = 2.0f;
      for (int m = 0; m < n; ++m) {
        float covered = 0.0f;
        for (int l = 0; l < j; ++l) covered += v[m][l] * v[m][l];
        if (covered < least) least = covered, best = m;
      }
      for (int m = 0; m < n; ++m) v[m][j] = m == best ? 1.0f : 0.0f;
      for (int l = 0; l < j; ++l) {
        const float c = dot_columns(v, l, v, j, n);
        for (int m = 0; m < n; ++m) v[m][j] -= c * v[m][l];
      }
      norm = std::sqrt(dot_columns(v, j, v, j, n));
    }
    const float inv = 1.0f / norm;
    for (int m = 0; m < n; ++m) v[m][j] *= inv;
  }
}

// Subspace iteration on a + shift·I (the shift applied on the fly: no shifted copy of a).
void iterate_subspace(const SymmetricMatrix& a, float shift, int k, int max_iterations, float tolerance,
                      TopEigenWork& work, TopEigen& out);

}  // namespace

TopEigen top_symmetric_eigen(const SymmetricMatrix& a, int k, int max_iterations, float tolerance) {
  TopEigenWork work;
  TopEigen out;
  top_symmetric_eigen(a, k, work, out, max_iterations, tolerance);
  return out;
}

void top_symmetric_eigen(const SymmetricMatrix& a, int k, TopEigenWork& work, TopEigen& out, int max_iterations,
                         float tolerance) {
  // Subspace iteration finds the eigenvalues of largest magnitude. A noisy MDS matrix can have a
  // negative eigenvalue larger in magnitude than its smallest layout eigenvalue; then it shows
  // among the Ritz values, and the iteration is repeated on a + σI, σ = its magnitude (the most
  // negative eigenvalue is the negative one of largest magnitude, so a + σI has no negative part
  // to speak of and its top k are the algebraic top k of a, shifted by σ).
  iterate_subspace(a, 0.0f, k, max_iterations, tolerance, work, out);
  if (k < 1 || out.values.size() != k || !(out.values(k - 1) < 0.0f)) return;
  const float sigma = -out.values(k - 1);
  const int used = out.iterations;
  iterate_subspace(a, sigma, k, max_iterations, tolerance, work, out);
  out.values.array() -= sigma;
  out.iterations += used;
}

namespace {

void iterate_subspace(const SymmetricMatrix& a, float shift, int k, int max_iterations, float tolerance,
                      TopEigenWork& work, TopEigen& out) {
  out.values.resize(0);
  out.vectors.resize(0, 0);
  out.iterations = 0;
  out.converged = false;
  const int n = static_cast<int>(a.rows());
  if (k < 1 || k > kMaxTopEigenpairs || n < k || n > kMaxEigenSize || a.cols() != n) return;
  const float* A = a.data();  // column-major, leading dimension n; symmetric, so column r = row r
  // Start: columns of a chosen greedily by their norm left after projecting out those chosen.
  Block& v = work.v;
  Block& w = work.w;
  Block& tmp = work.tmp;
  for (int m = 0; m < kMaxEigenSize; ++m) {
    for (int j = 0; j < kMaxTopEigenpairs; ++j) v[m][j] = w[m][j] = tmp[m][j] = 0.0f;
  }
  for (int j = 0; j < k; ++j) {
    int best = 0;
    float best_norm = -1.0f;
    for (int c = 0; c < n; ++c) {
      const float* col = A + c * n;
      float r = 0.0f;
      // Column c of a + shift·I.
      const auto at = [col, c, shift](int m) { return col[m] + (m == c ? shift : 0.0f); };
      for (int m = 0; m < n; ++m) r += at(m) * at(m);
      for (int l = 0; l < j; ++l) {
        float p = 0.0f;
        for (int m = 0; m < n; ++m) p += v[m][l] * at(m);
        r -= p * p;
      }
      if (r > best_norm) best_norm = r, best = c;
    }
    for (int m = 0; m < n; ++m) v[m][j] = A[best * n + m] + (m == best ? shift : 0.0f);
    orthonormalize(v, n, j + 1);
  }
  Small t = Small::Zero(), q;
  out.values.resize(k);  // sized on every path: the caller reads values even unconverged
  for (int it = 1; it <= max_iterations; ++it) {
    for (int r = 0; r < n; ++r) {  // w = a·v
      const float* row = A + r * n;
      float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f;
      for (int c = 0; c < n; ++c) {
        s0 += row[c] * v[c][0];
        s1 += row[c] * v[c][1];
        s2 += row[c] * v[c][2];
      }
      w[r][0] = s0 + shift * v[r][0];
      w[r][1] = s1 + shift * v[r][1];
      w[r][2] = s2 + shift * v[r][2];
    }
    for (int p = 0; p < k; ++p) {
      for (int r = p; r < k; ++r) t(p, r) = t(r, p) = dot_columns(v, p, w, r, n);
    }
    small_jacobi(t, q, k);
    // Rotate onto the Ritz vectors, sorted by decreasing Ritz value.
    int order[kMaxTopEigenpairs] = {0, 1, 2};
    for (int p = 0; p < k; ++p) {
      for (int r = p + 1; r < k; ++r) {
        if (t(order[r], order[r]) > t(order[p], order[p])) {
          const int s = order[p];
          order[p] = order[r];
          order[r] = s;
        }
      }
    }
    float scale = 0.0f, worst = 0.0f;
    for (int j = 0; j < k; ++j) {
      out.values(j) = t(order[j], order[j]);
      scale = std::fabs(out.values(j)) > scale ? std::fabs(out.values(j)) : scale;
    }
    for (int m = 0; m < n; ++m) {
      float vr[kMaxTopEigenpairs], wr[kMaxTopEigenpairs];
      for (int j = 0; j < k; ++j) {
        vr[j] = wr[j] = 0.0f;
        for (int l = 0; l < k; ++l) {
          vr[j] += v[m][l] * q(l, order[j]);
          wr[j] += w[m][l] * q(l, order[j]);
        }
      }
      for (int j = 0; j < k; ++j) v[m][j] = vr[j], tmp[m][j] = wr[j];
    }
    for (int j = 0; j < k; ++j) {
      float res = 0.0f;
      for (int m = 0; m < n; ++m) {
        const float e = tmp[m][j] - out.values(j) * v[m][j];
        res += e * e;
      }
      worst = res > worst ? res : worst;
    }
    out.iterations = it;
    if (std::sqrt(worst) <= tolerance * scale || scale == 0.0f) {
      out.converged = scale > 0.0f;
      break;
    }
    for (int m = 0; m < n; ++m) {
      for (int j = 0; j < k; ++j) v[m][j] = tmp[m][j];
    }
    orthonormalize(v, n, k);
  }
  out.vectors.resize(n, k);
  for (int m = 0; m < n; ++m) {
    for (int j = 0; j < k; ++j) out.vectors(m, j) = v[m][j];
  }
}

}  // namespace
}  // namespace landloc::est
