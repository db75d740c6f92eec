// SPDX-License-Identifier: MIT
// Double-sided TWR time of flight from four intervals (REFERENCE.md §2). Both forms are exact in
// integers up to the final division, so a 32-bit MCU needs no double arithmetic:
// the large products are expanded around Ra = Db + x, Rb = Da + y with small x, y.
#pragma once

#include <cstdint>

namespace landloc::uwb {

namespace detail {
inline constexpr int64_t kMaxAsymmetryTicks = int64_t{1} << 29;  // ≈ 8.4 ms: keeps products < 2^62
inline bool small(int64_t v) { return v < kMaxAsymmetryTicks && v > -kMaxAsymmetryTicks; }
}  // namespace detail

// Asymmetric DS-TWR, poll (A→B), response (B→A), final (A→B):
//   Ra = resp_rx − poll_tx, Da = final_tx − resp_rx   (initiator A's clock)
//   Rb = final_rx − resp_tx, Db = resp_tx − poll_rx   (responder B's clock)
//   ToF = (Ra·Rb − Da·Db) / (Ra + Rb + Da + Db)
// Clock error enters only as ToF·(e_A + e_B)/2 (< 1 mm indoors).
inline bool ds_twr_tof_ticks(uint32_t ra, uint32_t db, uint32_t rb, uint32_t da, float* tof_ticks) {
  const int64_t x = static_cast<int64_t>(ra) - static_cast<int64_t>(db);
  const int64_t y = static_cast<int64_t>(rb) - static_cast<int64_t>(da);
  if (!detail::small(x) || !detail::small(y) || tof_ticks == nullptr) return false;
  // Ra·Rb − Da·Db = Db·y + Da·x + x·y, each term < 2^61.
  const int64_t num = static_cast<int64_t>(db) * y + static_cast<int64_t>(da) * x + x * y;
  const uint64_t den = uint64_t{ra} + rb + da + db;
  if (den == 0) return false;
  *tof_ticks = static_cast<float>(num) / static_cast<float>(den);
  return true;
}

// DS-TWR with a double response (poll A→B, response B→A, second response B→A), as MILUV
// records it (data/README §6): the second pair of intervals measures the clock ratio only.
//   Ra = rx2 − tx1, Db = tx2 − rx1, Ra2 = rx3 − rx2 (A's clock), Db2 = tx3 − tx2 (B's clock)
//   ToF = (Ra − Db·Ra2/Db2) / 2
inline bool ds_twr_ratio_tof_ticks(uint32_t ra, uint32_t db, uint32_t ra2, uint32_t db2, float* tof_ticks) {
  const int64_t x = static_cast<int64_t>(ra) - static_cast<int64_t>(db);
  const int64_t z = static_cast<int64_t>(ra2) - static_cast<int64_t>(db2);
  if (!detail::small(x) || !detail::small(z) || db2 == 0 || tof_ticks == nullptr) return false;
  // Db·Ra2/Db2 = Db + Db·(Ra2 − Db2)/Db2.
  const float skew = static_cast<float>(static_cast<int64_t>(db) * z) / static_cast<float>(db2);
  *tof_ticks = 0.5f * (static_cast<float>(x) - skew);
  return true;
}

}  // namespace landloc::uwb
