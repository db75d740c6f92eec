// SPDX-License-Identifier: MIT
// Anchor self-localization maths (core/estimation/mds) on the MCU and on the host: classical MDS
// + the paper's gauge for the paper's 4 landing points and for 8 and 16 anchors, exact and with
// a fixed pattern of distance errors, and the rejection of bad matrices.
#include <cmath>
#include <cstdint>

#include "core/estimation/mds/classical_mds.hpp"
#include "ports/cortex-m4/runtime/report.hpp"

using landloc::mcu::Report;
using namespace landloc::est;

namespace {

float abs_f(float v) { return v < 0.0f ? -v : v; }

// Deterministic anchor layouts (no RNG: the same numbers on both builds).
void layout(int n, MdsCoordinates* p) {
  *p = MdsCoordinates::Zero(n, 3);
  if (n == 4) {
    *p << -2, 2, 0, 2, -2, 0, 2, 2, 0, -2, -2, 0;  // REFERENCE §1 targets AD0..AD3
    return;
  }
  // A slowly shrinking spiral climbing in steps: no three of the first anchors are collinear,
  // so the gauge (anchor 1 on +x, anchor 2 in the x–y plane) is well defined.
  for (int i = 0; i < n; ++i) {
    const float a = 1.3f * static_cast<float>(i);
    const float r = 2.5f - 0.08f * static_cast<float>(i);
    (*p)(i, 0) = r * std::cos(a);
    (*p)(i, 1) = r * std::sin(a);
    (*p)(i, 2) = 0.4f * static_cast<float>(i % 3) + 0.05f * static_cast<float>(i);
  }
}

void run(Report& r, int n, int dims, float error_scale) {
  MdsCoordinates truth;
  layout(n, &truth);
  if (dims == 2) truth.col(2).setZero();
  DistanceMatrix d(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const float e = i == j ? 0.0f : error_scale * static_cast<float>(((i + 1) * (j + 1)) % 7 - 3);
      d(i, j) = (truth.row(i) - truth.row(j)).norm() + e;
    }
  }
  d = (0.5f * (d + d.transpose())).eval();
  MdsResult m = classical_mds(d, dims);
  r.check(m.status == MdsStatus::Ok, "MDS succeeds");
  fix_gauge(m.coordinates, dims);
  fix_gauge(truth, dims);
  float worst = 0.0f;
  for (int i = 0; i < n; ++i) {
    r.s("mds n").i(n).s("dims").i(dims).s("anchor").i(i);
    for (int a = 0; a < 3; ++a) r.f(m.coordinates(i, a));
    r.end();
    const float e = (m.coordinates.row(i) - truth.row(i)).norm();
    worst = e > worst ? e : worst;
  }
  // With exact distances both numbers are round-off (≈ 1e-6 m) and differ between the builds in
  // their last bits; only their bound is compared then.
  if (error_scale > 0.0f) {
    r.s("mds n").i(n).s("dims").i(dims).s("stress_m").f(m.stress).s("worst_error_m").f(worst).end();
  } else {
    r.s("mds n").i(n).s("dims").i(dims).s("exact_within_1mm").u(worst < 1e-3f && m.stress < 1e-3f).end();
  }
  if (error_scale == 0.0f) r.check(worst < 1e-3f, "exact distances: geometry within 1 mm");
  r.check(n < 3 || m.coordinates(2, 1) > 0.0f, "gauge: anchor 2 at y > 0");
  r.check(abs_f(m.coordinates(1, 1)) < 1e-3f && m.coordinates(1, 0) > 0.0f, "gauge: anchor 1 on +x");
}

}  // namespace

int landloc_run_checks(Report& r) {
  run(r, 4, 2, 0.0f);
  run(r, 4, 2, 0.01f);
  run(r, 8, 3, 0.0f);
  run(r, 16, 3, 0.0f);
  run(r, 16, 3, 0.005f);
  DistanceMatrix bad = DistanceMatrix::Zero(4, 4);
  bad(0, 1) = 1.0f;  // not symmetric
  r.check(classical_mds(bad, 2).status == MdsStatus::BadDistances, "asymmetric matrix rejected");
  return r.failures();
}
