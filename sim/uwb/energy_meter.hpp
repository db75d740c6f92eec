// SPDX-License-Identifier: MIT
// Time per radio state and the energy it costs, per node.
#pragma once

#include <array>
#include <cstdint>

#include "sim/sim_time.hpp"

namespace landloc::sim {

enum class RadioPowerState : uint8_t { Tx = 0, Rx, Idle, Sleep };
inline constexpr int kRadioPowerStates = 4;

struct RadioPowerModel {
  // RX: 357 mW, measured on the Crazyflie's UWB module in the paper (§V-C).
  double rx_w = 0.357;
  // TX: the paper's RX figure scaled by the DW1000's TX/RX mean-current ratio, 31 mA / 64 mA
  // (datasheet figures at 6.8 Mb/s): 0.357 · 31/64 ≈ 0.173 W. Not measured here.
  double tx_w = 0.357 * 31.0 / 64.0;
  // IDLE: ≈ 12 mA at 3.3 V (DW1000 datasheet order of magnitude for IDLE, clocks running). Assumed.
  double idle_w = 0.012 * 3.3;
  // SLEEP: 1 µA at 3.3 V (REFERENCE.md §3).
  double sleep_w = 1e-6 * 3.3;
  double watts(RadioPowerState s) const;
};

class EnergyMeter {
 public:
  explicit EnergyMeter(RadioPowerModel model = {}) : model_(model) {}
  void set_state(RadioPowerState state, SimTime now);
  RadioPowerState state() const { return state_; }
  // Seconds spent in `state` up to `now` (the current state counted up to now).
  double seconds_in(RadioPowerState state, SimTime now) const;
  double energy_j(SimTime now) const;
  // Average power since the meter's start (time 0 or reset()).
  double average_power_w(SimTime now) const;
  void reset(SimTime now);
  const RadioPowerModel& model() const { return model_; }

 private:
  RadioPowerModel model_;
  RadioPowerState state_ = RadioPowerState::Idle;
  SimTime since_ = 0;
  SimTime start_ = 0;
  std::array<SimTime, kRadioPowerStates> accumulated_{};
};

}  // namespace landloc::sim
