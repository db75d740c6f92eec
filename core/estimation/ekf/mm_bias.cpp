// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_bias.hpp"

namespace landloc::est {

AugmentedMeasurement with_range_bias(const ScalarMeasurement& m, const AugmentedEkf& filter, int id_plus, int id_minus) {
  AugmentedMeasurement out;
  out.m = m;
  out.H.head<kStateDim>() = m.H;
  const auto term = [&](int id, float sign) {
    if (id < 0 || id >= kMaxBiasAnchors || !filter.extra_enabled(kRangeBias0 + id)) return;
    out.H(kRangeBias0 + id) += sign;
    out.m.predicted += sign * filter.extra(kRangeBias0 + id);
  };
  term(id_plus, 1.0f);
  term(id_minus, -1.0f);
  return out;
}

}  // namespace landloc::est
