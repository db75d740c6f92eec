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
// The intervals as 64-bit counts (non-negative), |Ra − Db| and |Rb − Da| below
// `max_asymmetry_ticks`, which the caller sizes so that Db·y + Da·x + x·y stays below 2^63.
inline bool ds_twr_tof_ticks_wide(int64_t ra, int64_t db, int64_t rb, int64_t da, int64_t max_asymmetry_ticks,
                                  float* tof_ticks) {
  const int64_t x = ra - db;
  const int64_t y = rb - da;
  if (x >= max_asymmetry_ticks || x <= -max_asymmetry_ticks || y >= max_asymmetry_ticks || y <= -max_asymmetry_ticks ||
      tof_ticks == nullptr) {
    return false;
  }
  // Ra·Rb − Da·Db = Db·y + Da·x + x·y.
  const int64_t num = db * y + da * x + x * y;
  const int64_t den = ra + rb + da + db;
  if (den == 0) return false;
  *tof_ticks = static_cast<float>(num) / static_cast<float>(den);
  return true;
}
// 32-bit intervals (one exchange): each term of the numerator < 2^61.
inline bool ds_twr_tof_ticks(uint32_t ra, uint32_t db, uint32_t rb, uint32_t da, float* tof_ticks) {
  return ds_twr_tof_ticks_wide(ra, db, rb, da, detail::kMaxAsymmetryTicks, tof_ticks);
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
