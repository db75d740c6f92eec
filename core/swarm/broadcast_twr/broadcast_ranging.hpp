// SPDX-License-Identifier: MIT
// The range an MD takes from one chained broadcast DS-TWR round with one AD: the asymmetric DS-TWR
// of ds_twr.hpp whose poll is the MD's poll of round k, whose response is that AD's response, and
// whose final is the MD's poll of round k + 1:
//   Ra = resp_rx − poll_tx, Da = next_poll_tx − resp_rx        (the MD's clock, its own)
//   Db = resp_tx − poll_rx, Rb = next_poll_rx − resp_tx        (the AD's clock, in its next response)
// Da and Rb span a whole cycle (13.7 ms with 8 MDs, ≈ 220 ms with 128), Ra and Db one reply; the
// asymmetric form tolerates that: the clock error stays ToF·(e_A + e_B)/2 (REFERENCE.md §3), and
// the range is that of the poll and the response (Ra·Rb − Da·Db ≈ Da·(ToF_poll + ToF_resp) when
// Da ≫ Db), one reply apart, not smeared over the cycle. The intervals exceed 32 bits beyond
// 4.3e9 ticks (67 ms), so this form takes them in 64 bits (ds_twr_tof_ticks_wide, the same
// expansion around Ra = Db + x, Rb = Da + y with small x, y).
#pragma once

#include <cstdint>

namespace landloc::swarm {

struct BroadcastRoundTimes {
  uint64_t poll_tx = 0, resp_rx = 0, next_poll_tx = 0;  // MD device time (40 bit)
  uint32_t db = 0;   // AD ticks
  uint64_t rb = 0;   // AD ticks
};

// The time of flight in ticks; false when the intervals cannot belong to one round (not positive,
// Ra or Db longer than `max_reply_ticks`, Da or Rb longer than `max_cycle_ticks` (≤ 2^36), or Ra − Db,
// Rb − Da beyond 2^24 ticks, 262 µs: no clock and no distance gives that).
bool broadcast_tof_ticks(const BroadcastRoundTimes& t, int64_t max_reply_ticks, int64_t max_cycle_ticks, float* tof_ticks);

}  // namespace landloc::swarm
