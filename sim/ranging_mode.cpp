// SPDX-License-Identifier: MIT
#include "sim/ranging_mode.hpp"

namespace landloc::sim {

bool parse_ranging_mode(const std::string& name, RangingMode* out) {
  for (RangingMode m : {RangingMode::TdmaTwr, RangingMode::BroadcastTwr, RangingMode::Tdoa}) {
    if (name == to_string(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

}  // namespace landloc::sim
