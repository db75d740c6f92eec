// SPDX-License-Identifier: MIT
#include "sim/uwb/energy_meter.hpp"

namespace landloc::sim {

double RadioPowerModel::watts(RadioPowerState s) const {
  switch (s) {
    case RadioPowerState::Tx: return tx_w;
    case RadioPowerState::Rx: return rx_w;
    case RadioPowerState::Idle: return idle_w;
    case RadioPowerState::Sleep: return sleep_w;
  }
  return 0.0;
}

void EnergyMeter::set_state(RadioPowerState state, SimTime now) {
  accumulated_[static_cast<int>(state_)] += now - since_;
  since_ = now;
  state_ = state;
}

double EnergyMeter::seconds_in(RadioPowerState state, SimTime now) const {
  SimTime t = accumulated_[static_cast<int>(state)];
  if (state == state_) t += now - since_;
  return to_seconds(t);
}

double EnergyMeter::energy_j(SimTime now) const {
  double e = 0.0;
  for (int s = 0; s < kRadioPowerStates; ++s) {
    const auto st = static_cast<RadioPowerState>(s);
    e += seconds_in(st, now) * model_.watts(st);
  }
  return e;
}

double EnergyMeter::average_power_w(SimTime now) const {
  const double span = to_seconds(now - start_);
  return span > 0 ? energy_j(now) / span : 0.0;
}

void EnergyMeter::reset(SimTime now) {
  accumulated_.fill(0);
  since_ = now;
  start_ = now;
}

}  // namespace landloc::sim
