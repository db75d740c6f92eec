// SPDX-License-Identifier: MIT
// DS-TWR and SS-TWR maths of core/uwb/ranging on the MCU and on the host:
//  - ds_twr_ratio_tof_ticks on every exchange of MILUV's range_data.csv (real DW1000 timestamps,
//    data/README §6), which must give MILUV's range_raw within 1 mm, wrapped rows included;
//  - ds_twr_tof_ticks and ss_twr_tof_ticks on synthetic exchanges with known ToF and crystals.
#include <cstdint>

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"
#include "core/uwb/ranging/ss_twr.hpp"
#include "miluv_ds_twr_rows.hpp"  // generated at build time by programs/miluv_rows_gen.cpp
#include "ports/cortex-m4/runtime/report.hpp"

using landloc::mcu::Report;
using namespace landloc::uwb;

namespace {

constexpr int kExpectedRows = 185;       // data/README §6
constexpr int kExpectedWrappedRows = 13;  // rows whose intervals cross a 2^32-tick wrap
constexpr float kMiluvToleranceM = 1e-3f;

float abs_f(float v) { return v < 0.0f ? -v : v; }

void miluv_rows(Report& r) {
  int wrapped = 0;
  float worst_m = 0.0f;
  for (int k = 0; k < kMiluvRowCount; ++k) {
    const MiluvRow& row = kMiluvRows[k];
    float tof = 0.0f;
    const bool ok = ds_twr_ratio_tof_ticks(row.ra, row.db, row.ra2, row.db2, &tof);
    const float range_m = ticks_to_metres(tof);
    const float error_m = abs_f(range_m - row.range_raw_m);
    worst_m = error_m > worst_m ? error_m : worst_m;
    wrapped += row.wrapped;
    r.s("miluv row").i(k).s("wrapped").u(row.wrapped).s("ok").u(ok).s("tof_ticks").f(tof).s("range_m").f(range_m).end();
    r.check(ok && error_m < kMiluvToleranceM, "DS-TWR range equals MILUV's range_raw within 1 mm");
  }
  r.s("miluv rows").i(kMiluvRowCount).s("wrapped").i(wrapped).s("worst_error_m").f(worst_m).end();
  r.check(kMiluvRowCount == kExpectedRows && wrapped == kExpectedWrappedRows, "all 185 rows, 13 of them wrapped");
}

// An interval of true duration `ticks` on a clock running fast by `ppm`, to the nearest tick.
uint32_t on_clock(int64_t ticks, int64_t ppm) {
  return static_cast<uint32_t>((ticks * (1000000 + ppm) + 500000) / 1000000);
}

struct Exchange {
  uint32_t ra, db, rb, da;
};

// Poll A→B, response B→A, final A→B with true ToF `tof`, reply delays d1 (B), d2 (A). The
// intervals are taken from 32-bit timestamps that start just below the wrap, as a frame carries.
Exchange exchange(int64_t tof, int64_t d1, int64_t d2, int64_t ppm_a, int64_t ppm_b) {
  const uint32_t poll_tx = 0xFFFF0000u, poll_rx = 0xFFFFFF00u;
  const uint32_t resp_rx = poll_tx + on_clock(2 * tof + d1, ppm_a);
  const uint32_t resp_tx = poll_rx + on_clock(d1, ppm_b);
  const uint32_t final_tx = resp_rx + on_clock(d2, ppm_a);
  const uint32_t final_rx = resp_tx + on_clock(2 * tof + d2, ppm_b);
  return {interval32(resp_rx, poll_tx), interval32(resp_tx, poll_rx), interval32(final_rx, resp_tx),
          interval32(final_tx, resp_rx)};
}

constexpr int64_t kReplyTicks = 850 * 65536;  // 850 uus, the USL reply delay

void asymmetric_ds_twr(Report& r) {
  struct Case {
    int64_t tof, d1, d2, ppm_a, ppm_b;
  };
  const Case cases[] = {
      {213, kReplyTicks, kReplyTicks * 13 / 10, 20, -20},     // 1 m
      {1066, kReplyTicks, kReplyTicks * 13 / 10, 20, -20},    // 5 m
      {2132, kReplyTicks, kReplyTicks * 13 / 10, -20, 20},    // 10 m
      {500, 3833856000, 3833856000, 5, 3},                    // 60 ms replies: products > 2^64
      {0, kReplyTicks, 2 * kReplyTicks, 0, 0},                // touching antennas
  };
  for (const Case& c : cases) {
    const Exchange x = exchange(c.tof, c.d1, c.d2, c.ppm_a, c.ppm_b);
    float tof = 0.0f;
    const bool ok = ds_twr_tof_ticks(x.ra, x.db, x.rb, x.da, &tof);
    // The clock errors leave ToF·(e_A + e_B)/2: in A's ticks, ToF·(1 + e_A) within a tick.
    const float expected = static_cast<float>(c.tof) * (1.0f + static_cast<float>(c.ppm_a) * 1e-6f);
    r.s("ds_twr ra").u(x.ra).s("db").u(x.db).s("rb").u(x.rb).s("da").u(x.da).s("ok").u(ok).s("tof_ticks").f(tof).end();
    r.check(ok && abs_f(tof - expected) < 1.0f, "asymmetric DS-TWR within 1 tick of the true ToF");
  }
  float tof = 0.0f;
  const bool mismatched = ds_twr_tof_ticks(4000000000u, 1000u, 1000u, 1000u, &tof);
  const bool all_zero = ds_twr_tof_ticks(0, 0, 0, 0, &tof);
  const bool no_output = ds_twr_tof_ticks(1000u, 1000u, 1000u, 1000u, nullptr);
  r.s("ds_twr reject mismatched").u(mismatched).s("all_zero").u(all_zero).s("no_output").u(no_output).end();
  r.check(!mismatched && !all_zero && !no_output, "ds_twr_tof_ticks rejects impossible intervals");
}

void ratio_ds_twr(Report& r) {
  // Responder answers twice, 1.5 ms apart: Ra2/Db2 is the pure clock ratio.
  const int64_t tof = 700, d = 19936051, d2 = 95846400, ppm_a = 10, ppm_b = -7;  // 312 µs, 1.5 ms
  const uint32_t ra = on_clock(2 * tof + d, ppm_a), db = on_clock(d, ppm_b);
  const uint32_t ra2 = on_clock(d2, ppm_a), db2 = on_clock(d2, ppm_b);
  float est = 0.0f;
  const bool ok = ds_twr_ratio_tof_ticks(ra, db, ra2, db2, &est);
  r.s("ds_twr_ratio ok").u(ok).s("tof_ticks").f(est).end();
  r.check(ok && abs_f(est - 700.0f * (1.0f + 10e-6f)) < 0.5f, "ratio DS-TWR within half a tick");
  const bool skewed = ds_twr_ratio_tof_ticks(1000u, 4000000000u, 1000u, 1000u, &est);
  const bool zero_db2 = ds_twr_ratio_tof_ticks(1000u, 1000u, 1000u, 0u, &est);
  r.s("ds_twr_ratio reject skewed").u(skewed).s("zero_db2").u(zero_db2).end();
  r.check(!skewed && !zero_db2, "ds_twr_ratio_tof_ticks rejects impossible intervals");
}

void single_sided(Report& r) {
  const int64_t tof = 1066, ppm_a = -20, ppm_b = 20;
  const uint32_t ra = on_clock(2 * tof + kReplyTicks, ppm_a), db = on_clock(kReplyTicks, ppm_b);
  float raw = 0.0f, corrected = 0.0f;
  const bool ok_raw = ss_twr_tof_ticks(ra, db, 0.0f, &raw);
  // The receiver's estimate of B's clock against A's: (1 + e_B)/(1 + e_A) − 1.
  const float offset_ppm = ((1.0f + 20e-6f) / (1.0f - 20e-6f) - 1.0f) * 1e6f;
  const bool ok_corrected = ss_twr_tof_ticks(ra, db, offset_ppm, &corrected);
  // Uncorrected bias ½·T_reply·(e_A − e_B) = −1114 ticks (−5.2 m).
  const float predicted_bias = 0.5f * static_cast<float>(kReplyTicks) * -40e-6f;
  r.s("ss_twr raw_ticks").f(raw).s("corrected_ticks").f(corrected).s("offset_ppm").f(offset_ppm).end();
  r.check(ok_raw && abs_f(raw - 1066.0f - predicted_bias) < 0.02f * abs_f(predicted_bias),
          "uncorrected SS-TWR shows the predicted clock bias within 2 %");
  r.check(ok_corrected && abs_f(corrected - 1066.0f * (1.0f - 20e-6f)) < 2.0f, "corrected SS-TWR within 2 ticks");
  const bool far_apart = ss_twr_tof_ticks(1u << 30, 0u, 0.0f, &raw);
  r.s("ss_twr reject far_apart").u(far_apart).end();
  r.check(!far_apart, "ss_twr_tof_ticks rejects intervals of different exchanges");
}

}  // namespace

int landloc_run_checks(Report& r) {
  miluv_rows(r);
  asymmetric_ds_twr(r);
  ratio_ds_twr(r);
  single_sided(r);
  return r.failures();
}
