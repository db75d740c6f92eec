// SPDX-License-Identifier: MIT
#include "sim/uwb/reception_model.hpp"

#include <algorithm>
#include <cmath>

namespace landloc::sim {
namespace {
double dbm_to_mw(double dbm) { return std::pow(10.0, dbm / 10.0); }
}  // namespace

void ReceptionModel::add_interference(const Arrival& interferer) {
  overlapped_ = true;
  interference_mw_ += dbm_to_mw(interferer.channel.rx_power_dbm);
}

ArrivalStart ReceptionModel::on_arrival_start(const std::shared_ptr<const Arrival>& arrival, bool listening,
                                              SimTime listening_since) {
  on_antenna_.push_back(arrival);
  if (locked_) {
    add_interference(*arrival);  // a second frame overlaps the one being received
    return ArrivalStart::Interferer;
  }
  const SimTime window = config_.acquisition_symbols * preamble_symbol(config_.phy);
  if (!listening || listening_since > arrival->start + window) return ArrivalStart::Missed;
  locked_ = arrival;
  overlapped_ = false;
  interference_mw_ = 0.0;
  // A frame still on the air here when this one starts spoils it too.
  for (const auto& other : on_antenna_) {
    if (other != arrival) add_interference(*other);
  }
  return ArrivalStart::Acquired;
}

ArrivalEnd ReceptionModel::on_arrival_end(const std::shared_ptr<const Arrival>& arrival) {
  on_antenna_.erase(std::remove(on_antenna_.begin(), on_antenna_.end(), arrival), on_antenna_.end());
  if (locked_ != arrival) return ArrivalEnd::NotLocked;
  locked_.reset();
  if (arrival->tx->aborted) return ArrivalEnd::Truncated;
  if (!overlapped_) return ArrivalEnd::Good;
  if (std::isinf(config_.capture_margin_db)) return ArrivalEnd::Collided;
  const double sir_db = arrival->channel.rx_power_dbm - 10.0 * std::log10(interference_mw_);
  return sir_db >= config_.capture_margin_db ? ArrivalEnd::Good : ArrivalEnd::Collided;
}

void ReceptionModel::drop_lock() { locked_.reset(); }

}  // namespace landloc::sim
