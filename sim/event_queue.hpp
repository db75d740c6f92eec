// SPDX-License-Identifier: MIT
// Discrete-event scheduler: integer-picosecond time; events at equal times run in the order they
// were scheduled, so a run is deterministic. Cancelled events are dropped lazily.
#pragma once

#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>
#include <vector>

#include "sim/sim_time.hpp"

namespace landloc::sim {

using EventId = uint64_t;
inline constexpr EventId kNoEvent = 0;

class EventQueue {
 public:
  using Action = std::function<void()>;

  SimTime now() const { return now_; }
  // Schedules at `t` (clamped to now: the past cannot be scheduled).
  EventId schedule_at(SimTime t, Action action);
  EventId schedule_in(SimTime dt, Action action) { return schedule_at(now_ + dt, std::move(action)); }
  // Cancelling an event that already ran, or kNoEvent, does nothing.
  void cancel(EventId id);
  bool pending(EventId id) const { return actions_.count(id) != 0; }

  // Runs the next event; false when none is left.
  bool step();
  // Runs every event with time ≤ t, then sets now to t.
  void run_until(SimTime t);
  size_t size() const { return actions_.size(); }
  uint64_t executed() const { return executed_; }

 private:
  struct Entry {
    SimTime time;
    EventId id;  // ids increase with scheduling order: the tie-break for equal times
    bool operator>(const Entry& o) const { return time != o.time ? time > o.time : id > o.id; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::unordered_map<EventId, Action> actions_;
  SimTime now_ = 0;
  EventId next_id_ = 1;
  uint64_t executed_ = 0;
};

}  // namespace landloc::sim
