// SPDX-License-Identifier: MIT
#include "core/estimation/ekf/mm_bias.hpp"

namespace landloc::est {

ScalarMeasurement with_range_bias(const ScalarMeasurement& m, const Ekf& filter, int id_plus, int id_minus) {
  ScalarMeasurement out = m;
  int k = 0;
  const auto term = [&](int id, float sign) {
    if (id < 0 || id >= kMaxBiasAnchors || !filter.extra_enabled(kRangeBias0 + id)) return;
    if (k > 0 && out.extra[0].index == kRangeBias0 + id) {  // the same anchor twice: the terms cancel
      out.extra[0].h += sign;
    } else {
      out.extra[k].index = static_cast<int8_t>(kRangeBias0 + id);
      out.extra[k].h = sign;
      ++k;
    }
    out.predicted += sign * filter.extra(kRangeBias0 + id);
  };
  term(id_plus, 1.0f);
  term(id_minus, -1.0f);
  return out;
}

}  // namespace landloc::est
