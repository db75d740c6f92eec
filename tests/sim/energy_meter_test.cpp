// SPDX-License-Identifier: MIT
#include "sim/uwb/energy_meter.hpp"

#include <gtest/gtest.h>

namespace landloc::sim {
namespace {

TEST(EnergyMeter, AccumulatesTimePerStateAndAveragesPower) {
  RadioPowerModel m;
  m.rx_w = 0.357;
  m.tx_w = 0.2;
  m.idle_w = 0.04;
  m.sleep_w = 0.0;
  EnergyMeter e(m);
  e.set_state(RadioPowerState::Rx, from_seconds(1.0));     // idle 0–1 s
  e.set_state(RadioPowerState::Tx, from_seconds(3.0));     // rx 1–3 s
  e.set_state(RadioPowerState::Sleep, from_seconds(3.5));  // tx 3–3.5 s
  const SimTime end = from_seconds(4.0);                   // sleep 3.5–4 s
  EXPECT_NEAR(e.seconds_in(RadioPowerState::Idle, end), 1.0, 1e-12);
  EXPECT_NEAR(e.seconds_in(RadioPowerState::Rx, end), 2.0, 1e-12);
  EXPECT_NEAR(e.seconds_in(RadioPowerState::Tx, end), 0.5, 1e-12);
  EXPECT_NEAR(e.seconds_in(RadioPowerState::Sleep, end), 0.5, 1e-12);
  EXPECT_NEAR(e.energy_j(end), 0.04 + 2 * 0.357 + 0.5 * 0.2, 1e-12);
  EXPECT_NEAR(e.average_power_w(end), (0.04 + 0.714 + 0.1) / 4.0, 1e-12);
  e.reset(end);
  EXPECT_EQ(e.energy_j(end), 0.0);
}

TEST(EnergyMeter, DefaultsFollowThePaperAndDatasheet) {
  const RadioPowerModel m;
  EXPECT_DOUBLE_EQ(m.rx_w, 0.357);  // paper §V-C
  EXPECT_LT(m.tx_w, m.rx_w);        // DW1000: TX draws less than RX
  EXPECT_LT(m.idle_w, m.tx_w);
  EXPECT_LT(m.sleep_w, 1e-4);
}

}  // namespace
}  // namespace landloc::sim
