// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"

#include "core/uwb/device_time.hpp"

namespace landloc::swarm {

bool broadcast_tof_ticks(const BroadcastRoundTimes& t, int64_t max_reply_ticks, int64_t max_cycle_ticks, float* tof_ticks) {
  if (tof_ticks == nullptr || max_cycle_ticks > (int64_t{1} << 36)) return false;
  const int64_t ra = uwb::diff40(t.resp_rx, t.poll_tx);
  const int64_t da = uwb::diff40(t.next_poll_tx, t.resp_rx);
  const auto db = static_cast<int64_t>(t.db);
  const auto rb = static_cast<int64_t>(t.rb);
  if (ra <= 0 || db <= 0 || ra > max_reply_ticks || db > max_reply_ticks) return false;
  if (da <= 0 || rb <= 0 || da > max_cycle_ticks || rb > max_cycle_ticks) return false;
  const int64_t x = ra - db;
  const int64_t y = rb - da;
  constexpr int64_t kSmall = int64_t{1} << 24;
  if (x >= kSmall || x <= -kSmall || y >= kSmall || y <= -kSmall) return false;
  // Ra·Rb − Da·Db = Db·y + Da·x + x·y: |Db·y| < 2^53, |Da·x| < 2^60, |x·y| < 2^48.
  const int64_t num = db * y + da * x + x * y;
  const int64_t den = ra + rb + da + db;
  *tof_ticks = static_cast<float>(num) / static_cast<float>(den);
  return true;
}

}  // namespace landloc::swarm
