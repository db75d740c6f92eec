// SPDX-License-Identifier: MIT
#include "sim/ranging_mode.hpp"

namespace landloc::sim {

const char* to_string(RangingMode mode) {
  switch (mode) {
    case RangingMode::TdmaTwr: return "tdma-twr";
    case RangingMode::BroadcastTwr: return "broadcast-twr";
    case RangingMode::Tdoa: return "tdoa";
  }
  return "?";
}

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
