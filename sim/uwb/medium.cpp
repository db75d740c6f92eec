// SPDX-License-Identifier: MIT
#include "sim/uwb/medium.hpp"

#include <algorithm>
#include <numeric>

namespace landloc::sim {
namespace {

// One transmission's arrivals at every receiver that hears it, in one allocation (each arrival
// handed out is an aliasing shared_ptr into it), with the order in which their starts and their
// ends fall due: (time, sequence number), as the event queue would run them one by one.
struct ArrivalSet {
  std::vector<Arrival> arrivals;
  std::vector<AirReceiver*> receivers;
  std::vector<uint32_t> start_order, end_order;
  uint64_t first_sequence = 0;  // arrival k's start has first_sequence + 2k, its end the next
};

// Arrival indices by (time, index): the order of their sequence numbers at equal times. The key is
// unique, so std::sort gives the stable order without the buffer std::stable_sort allocates.
template <class Time>
void sort_by_time(std::vector<uint32_t>& order, Time time) {
  std::sort(order.begin(), order.end(), [&time](uint32_t i, uint32_t j) {
    const SimTime ti = time(i), tj = time(j);
    return ti != tj ? ti < tj : i < j;
  });
}

// Runs arrival `order[pos]` (its start or its end) and then every next one the queue lets it
// claim; the first it may not claim becomes an event of its own, with its own sequence number.
void run_arrivals(EventQueue& q, std::shared_ptr<ArrivalSet> set, bool end, size_t pos) {
  const std::vector<uint32_t>& order = end ? set->end_order : set->start_order;
  while (true) {
    const uint32_t k = order[pos];
    const std::shared_ptr<const Arrival> a(set, &set->arrivals[k]);
    if (end) {
      set->receivers[k]->on_arrival_end(a);
    } else {
      set->receivers[k]->on_arrival_start(a);
    }
    if (++pos == order.size()) return;
    const uint32_t next = order[pos];
    const SimTime t = end ? set->arrivals[next].end : set->arrivals[next].start;
    const uint64_t sequence = set->first_sequence + 2 * uint64_t{next} + (end ? 1 : 0);
    if (!q.claim(t, sequence)) {
      q.schedule_at_sequence(t, sequence, [&q, set = std::move(set), end, pos]() mutable { run_arrivals(q, std::move(set), end, pos); });
      return;
    }
  }
}

}  // namespace

void Medium::attach(AirReceiver* receiver) {
  if (std::find(receivers_.begin(), receivers_.end(), receiver) == receivers_.end()) receivers_.push_back(receiver);
}

void Medium::detach(AirReceiver* receiver) {
  receivers_.erase(std::remove(receivers_.begin(), receivers_.end(), receiver), receivers_.end());
}

void Medium::transmit(const std::shared_ptr<const Transmission>& tx, const Eigen::Vector3d& position) {
  ++counters_.transmissions;
  auto set = std::make_shared<ArrivalSet>();
  set->arrivals.reserve(receivers_.size());  // never reallocated: arrivals are pointed into
  set->receivers.reserve(receivers_.size());
  for (AirReceiver* r : receivers_) {
    if (r->air_key() == tx->sender_key) continue;
    const ChannelSample ch = channel_.sample(tx->sender_key, r->air_key(), position, r->air_position(), tx->rmarker);
    if (!ch.delivered) {
      ++counters_.lost;
      continue;
    }
    ++counters_.arrivals;
    Arrival& arrival = set->arrivals.emplace_back();
    arrival.tx = tx;
    arrival.channel = ch;
    const SimTime delay = from_seconds(ch.propagation_s);
    const SimTime now = queue_.now();  // the queue clamps the past to now; so do these
    arrival.start = std::max(tx->start + delay, now);
    arrival.rmarker = tx->rmarker + delay;
    arrival.end = std::max(tx->end + delay, now);
    set->receivers.push_back(r);
  }
  const auto n = static_cast<uint32_t>(set->arrivals.size());
  if (n == 0) return;
  // Each arrival used to be two events, its start and its end, scheduled in receiver order.
  set->first_sequence = queue_.reserve_sequences(2 * uint64_t{n});
  set->start_order.resize(n);
  std::iota(set->start_order.begin(), set->start_order.end(), 0u);
  set->end_order = set->start_order;
  const std::vector<Arrival>& a = set->arrivals;
  sort_by_time(set->start_order, [&a](uint32_t k) { return a[k].start; });
  sort_by_time(set->end_order, [&a](uint32_t k) { return a[k].end; });
  const uint32_t first_start = set->start_order[0], first_end = set->end_order[0];
  queue_.schedule_at_sequence(a[first_start].start, set->first_sequence + 2 * uint64_t{first_start},
                              [q = &queue_, set] { run_arrivals(*q, set, false, 0); });
  queue_.schedule_at_sequence(a[first_end].end, set->first_sequence + 2 * uint64_t{first_end} + 1,
                              [q = &queue_, set] { run_arrivals(*q, set, true, 0); });
}

}  // namespace landloc::sim
