// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"

namespace landloc::swarm {

bool broadcast_tof_ticks(const BroadcastRoundTimes& t, int64_t max_reply_ticks, int64_t max_cycle_ticks, float* tof_ticks) {
  if (tof_ticks == nullptr || max_cycle_ticks > (int64_t{1} << 36)) return false;
  const int64_t ra = uwb::diff40(t.resp_rx, t.poll_tx);
  const int64_t da = uwb::diff40(t.next_poll_tx, t.resp_rx);
  const auto db = static_cast<int64_t>(t.db);
  const auto rb = static_cast<int64_t>(t.rb);
  if (ra <= 0 || db <= 0 || ra > max_reply_ticks || db > max_reply_ticks) return false;
  if (da <= 0 || rb <= 0 || da > max_cycle_ticks || rb > max_cycle_ticks) return false;
  // |Ra − Db|, |Rb − Da| < 2^24 with Da ≤ 2^36: |Db·y| < 2^53, |Da·x| < 2^60, |x·y| < 2^48.
  return uwb::ds_twr_tof_ticks_wide(ra, db, rb, da, int64_t{1} << 24, tof_ticks);
}

}  // namespace landloc::swarm
