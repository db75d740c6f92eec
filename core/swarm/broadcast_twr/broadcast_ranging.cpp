// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"

namespace landloc::swarm {

bool broadcast_tof_ticks(const BroadcastRoundTimes& t, int64_t max_round_ticks, float* tof_ticks) {
  const int64_t ra = uwb::diff40(t.resp_rx, t.poll_tx);
  const int64_t da = uwb::diff40(t.final_tx, t.resp_rx);
  const int64_t db = uwb::diff40(t.resp_tx, t.poll_rx);
  const int64_t rb = uwb::diff40(t.final_rx, t.resp_tx);
  const auto ok = [max_round_ticks](int64_t v) { return v > 0 && v <= max_round_ticks && v < (int64_t{1} << 32); };
  if (!ok(ra) || !ok(da) || !ok(db) || !ok(rb)) return false;
  return uwb::ds_twr_tof_ticks(static_cast<uint32_t>(ra), static_cast<uint32_t>(db), static_cast<uint32_t>(rb),
                               static_cast<uint32_t>(da), tof_ticks);
}

}  // namespace landloc::swarm
