// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/twr_types.hpp"

namespace landloc::uwb {

const char* to_string(RangeStatus status) {
  switch (status) {
    case RangeStatus::Ok: return "ok";
    case RangeStatus::Busy: return "node busy with another exchange";
    case RangeStatus::InvalidArgument: return "invalid argument";
    case RangeStatus::TxLate: return "delayed transmission too late";
    case RangeStatus::RxTimeout: return "receive timeout";
    case RangeStatus::RxError: return "receive error (collision or corrupted frame)";
    case RangeStatus::BadPayload: return "malformed payload";
    case RangeStatus::BadTimestamps: return "inconsistent timestamps";
    case RangeStatus::Aborted: return "watchdog expired";
  }
  return "invalid status";
}

}  // namespace landloc::uwb
