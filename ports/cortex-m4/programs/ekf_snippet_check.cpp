// SPDX-License-Identifier: MIT
// core's estimator on 2 s of a real Crazyflie log (UTIL log00: IMU, ToF and LPS TWR ranges to
// the surveyed anchors), on the MCU and on the host; the state every 100 ms is compared between
// the two builds. The drone stands still on the floor, so the estimate must stay bounded too.
#include <cstdint>

#include "core/estimation/ekf/estimator.hpp"
#include "log00_snippet.hpp"  // generated at build time by programs/log00_snippet_gen.cpp
#include "ports/cortex-m4/runtime/report.hpp"

using landloc::mcu::Report;
using namespace landloc::est;

int landloc_run_checks(Report& r) {
  static Estimator e;  // static storage: keep the 9×9 matrices off the small MCU stack
  // Unknown start near the room's centre; the LPS ranges are short by 0.24–0.39 m (data/README §7).
  e.reset_unknown_xy(Eigen::Vector3f(0.0f, 0.0f, 0.1f), 0.0f, 2.0f);
  ImuSample imu;
  uint32_t next_print_us = 0;
  int ranges = 0;
  for (int k = 0; k < kLog00EventCount; ++k) {
    const Log00Event& ev = kLog00Events[k];
    switch (ev.kind) {
      case 0:
        for (int i = 0; i < 3; ++i) imu.gyro_rad_s[i] = ev.v[i];
        break;
      case 3:
        for (int i = 0; i < 3; ++i) imu.accel_mps2[i] = ev.v[i];
        e.add_imu(imu, ev.t_us);
        break;
      case 1: {
        TofMeasurement t;
        t.distance_m = ev.v[0];
        t.std_m = 0.005f;
        e.add_tof(t, ev.t_us);
        break;
      }
      case 2: {
        RangeMeasurement m;
        for (int i = 0; i < 3; ++i) m.anchor_m[i] = ev.v[i];
        m.distance_m = ev.v[3];
        m.std_m = 0.25f;  // REFERENCE §4 (the stock default)
        e.add_range(m, ev.t_us);
        ++ranges;
        break;
      }
      default: break;
    }
    if (ev.t_us >= next_print_us) {
      const NavState& x = e.state();
      r.s("t_us").u(ev.t_us).s("p").f(x.position.x()).f(x.position.y()).f(x.position.z());
      r.s("v").f(x.velocity.x()).f(x.velocity.y()).f(x.velocity.z()).end();
      next_print_us += 100000;
    }
  }
  const NavState& x = e.state();
  r.s("final p").f(x.position.x()).f(x.position.y()).f(x.position.z()).s("ranges").i(ranges).end();
  r.check(ranges > 100, "the snippet holds LPS ranges (13 Hz per anchor)");
  r.check(e.status(Source::Range).fused_count > 50, "ranges were fused");
  r.check(x.velocity.norm() < 0.5f, "a standing drone's velocity stays small");
  r.check(x.position.z() > -0.5f && x.position.z() < 0.6f, "height stays near the floor (ToF)");
  return r.failures();
}
