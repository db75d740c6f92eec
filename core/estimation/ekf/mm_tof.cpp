// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_tof.hpp"

#include <cmath>

namespace landloc::est {
namespace {
constexpr float kCosTofCone = 0.99144486f;  // cos 7.5° (kTofConeHalfAngleRad): no static initialiser in core/
}  // namespace

ScalarMeasurement tof_model(const NavState& x, const TofMeasurement& m) {
  ScalarMeasurement out;
  const Eigen::Matrix3f R = x.attitude.toRotationMatrix();
  const float r22 = R(2, 2);
  if (!(r22 > 0.1f) || !(m.distance_m < kTofMaxRangeM) || !(m.distance_m > 0.0f)) return out;
  // Tilted beyond the cone (θ > θ_cone ⇔ R22 < cos θ_cone); within it no trigonometry is needed.
  const float a = r22 < kCosTofCone ? std::acos(r22) - kTofConeHalfAngleRad : 0.0f;
  const float c = a > 0.0f ? std::cos(a) : 1.0f;
  const float z = x.position.z();
  out.predicted = z / c;
  out.H(kPz) = 1.0f / c;
  if (a > 0.0f) {
    // dh/dR22 = −z/c² · dc/dR22 = −z/c² · (−sin a) · dθ/dR22, dθ/dR22 = −1/√(1 − R22²).
    const float dh_dr22 = -z / (c * c) * std::sin(a) / std::sqrt(std::fmax(1e-12f, 1.0f - r22 * r22));
    // R22 of R·(I + [δ]×) = R22 + R20·δy − R21·δx.
    out.H(kDx) = -R(2, 1) * dh_dr22;
    out.H(kDy) = R(2, 0) * dh_dr22;
  }
  out.observation = m.distance_m;
  out.variance = m.std_m * m.std_m;
  out.valid = true;
  return out;
}

}  // namespace landloc::est
