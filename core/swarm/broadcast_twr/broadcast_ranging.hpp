// SPDX-License-Identifier: MIT
// The range one AD takes from one broadcast DS-TWR round: the asymmetric DS-TWR of ds_twr.hpp on
// its own four instants. With the poll at P, this AD's response at R_i and the final at F:
//   Ra = resp_rx_i − poll_tx, Da = final_tx − resp_rx_i        (the MD's clock, from the final)
//   Db = resp_tx_i − poll_rx, Rb = final_rx − resp_tx_i        (the AD's own clock)
// Each AD's reply time differs (its stagger), which asymmetric DS-TWR tolerates: the clock error
// stays ToF·(e_A + e_B)/2 (REFERENCE.md §3). Intervals come from 40-bit timestamps through
// diff40, so a round across the counter's wrap ranges as any other.
#pragma once

#include <cstdint>

namespace landloc::swarm {

struct BroadcastRoundTimes {
  uint64_t poll_tx = 0, resp_rx = 0, final_tx = 0;   // MD device time (40 bit)
  uint64_t poll_rx = 0, resp_tx = 0, final_rx = 0;   // AD device time (40 bit)
};

// The time of flight in ticks; false when the intervals cannot belong to one round (negative,
// longer than `max_round_ticks`, or too asymmetric for ds_twr_tof_ticks).
bool broadcast_tof_ticks(const BroadcastRoundTimes& t, int64_t max_round_ticks, float* tof_ticks);

}  // namespace landloc::swarm
