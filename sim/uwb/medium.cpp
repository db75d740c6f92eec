// SPDX-License-Identifier: MIT
#include "sim/uwb/medium.hpp"

#include <algorithm>

namespace landloc::sim {

void Medium::attach(AirReceiver* receiver) {
  if (std::find(receivers_.begin(), receivers_.end(), receiver) == receivers_.end()) receivers_.push_back(receiver);
}

void Medium::detach(AirReceiver* receiver) {
  receivers_.erase(std::remove(receivers_.begin(), receivers_.end(), receiver), receivers_.end());
}

void Medium::transmit(const std::shared_ptr<const Transmission>& tx, const Eigen::Vector3d& position) {
  ++counters_.transmissions;
  for (AirReceiver* r : receivers_) {
    if (r->air_key() == tx->sender_key) continue;
    const ChannelSample ch = channel_.sample(tx->sender_key, r->air_key(), position, r->air_position(), tx->rmarker);
    if (!ch.delivered) {
      ++counters_.lost;
      continue;
    }
    ++counters_.arrivals;
    auto arrival = std::make_shared<Arrival>();
    arrival->tx = tx;
    arrival->channel = ch;
    const SimTime delay = from_seconds(ch.propagation_s);
    arrival->start = tx->start + delay;
    arrival->rmarker = tx->rmarker + delay;
    arrival->end = tx->end + delay;
    std::shared_ptr<const Arrival> a = arrival;
    queue_.schedule_at(a->start, [r, a] { r->on_arrival_start(a); });
    queue_.schedule_at(a->end, [r, a] { r->on_arrival_end(a); });
  }
}

}  // namespace landloc::sim
