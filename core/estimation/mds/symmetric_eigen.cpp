// SPDX-License-Identifier: MIT
#include "core/estimation/mds/symmetric_eigen.hpp"

#include <cmath>

namespace landloc::est {

SymmetricEigen symmetric_eigen(const SymmetricMatrix& input, int max_sweeps) {
  SymmetricEigen out;
  SymmetricMatrix work;
  symmetric_eigen(input, work, out, max_sweeps);
  return out;
}

void symmetric_eigen(const SymmetricMatrix& input, SymmetricMatrix& a, SymmetricEigen& out, int max_sweeps) {
  const int n = static_cast<int>(input.rows());
  a = input;
  out.converged = false;
  out.vectors.setIdentity(n, n);
  float total = 0.0f;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) total += a(i, j) * a(i, j);
  }
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    float off = 0.0f;
    for (int p = 0; p < n; ++p) {
      for (int q = p + 1; q < n; ++q) off += a(p, q) * a(p, q);
    }
    if (off <= 1e-14f * total || off == 0.0f) {
      out.converged = true;
      break;
    }
    for (int p = 0; p < n; ++p) {
      for (int q = p + 1; q < n; ++q) {
        const float apq = a(p, q);
        if (std::fabs(apq) < 1e-30f) continue;
        // Rotation zeroing a(p, q): t = tan φ, the smaller root of t² + 2θt − 1 = 0.
        const float theta = (a(q, q) - a(p, p)) / (2.0f * apq);
        const float t = (theta >= 0.0f ? 1.0f : -1.0f) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0f));
        const float c = 1.0f / std::sqrt(t * t + 1.0f), s = t * c;
        for (int k = 0; k < n; ++k) {
          const float akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {
          const float apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        for (int k = 0; k < n; ++k) {
          const float vkp = out.vectors(k, p), vkq = out.vectors(k, q);
          out.vectors(k, p) = c * vkp - s * vkq;
          out.vectors(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  // Sort by decreasing eigenvalue (selection sort: n ≤ 16).
  out.values = a.diagonal();
  for (int i = 0; i < n; ++i) {
    int best = i;
    for (int j = i + 1; j < n; ++j) {
      if (out.values(j) > out.values(best)) best = j;
    }
    if (best != i) {
      const float v = out.values(i);
      out.values(i) = out.values(best);
      out.values(best) = v;
      out.vectors.col(i).swap(out.vectors.col(best));
    }
  }
}

}  // namespace landloc::est
