// SPDX-License-Identifier: MIT
// Discrete-event scheduler: integer-picosecond time; events at equal times run in the order they
// were scheduled, so a run is deterministic. Cancelled events are dropped lazily.
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

#include "sim/event_action.hpp"
#include "sim/sim_time.hpp"

namespace landloc::sim {

using EventId = uint64_t;
inline constexpr EventId kNoEvent = 0;

class EventQueue {
 public:
  using Action = EventAction;

  SimTime now() const { return now_; }
  // Schedules at `t` (clamped to now: the past cannot be scheduled).
  EventId schedule_at(SimTime t, Action action);
  EventId schedule_in(SimTime dt, Action action) { return schedule_at(now_ + dt, std::move(action)); }
  // Cancelling an event that already ran, or kNoEvent, does nothing.
  void cancel(EventId id);
  bool pending(EventId id) const;

  // Runs the next event; false when none is left.
  bool step();
  // Runs every event with time ≤ t, then sets now to t.
  void run_until(SimTime t);
  size_t size() const { return live_; }
  uint64_t executed() const { return executed_; }

 private:
  // An id is (scheduling sequence number << kSlotBits) | slot: ids still increase with scheduling
  // order (the tie-break for equal times), and the slot holding the action is found without a map.
  static constexpr int kSlotBits = 24;
  static constexpr uint64_t kSlotMask = (uint64_t{1} << kSlotBits) - 1;
  struct Entry {
    SimTime time;
    EventId id;
    bool operator>(const Entry& o) const { return time != o.time ? time > o.time : id > o.id; }
  };
  struct Slot {
    EventId id = kNoEvent;  // the event it holds; kNoEvent when free
    Action action;
  };
  bool live(const Entry& e) const { return slots_[e.id & kSlotMask].id == e.id; }
  Action take(EventId id);  // frees the slot, returns its action

  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::vector<Slot> slots_;
  std::vector<uint32_t> free_slots_;
  size_t live_ = 0;
  SimTime now_ = 0;
  uint64_t next_sequence_ = 1;
  uint64_t executed_ = 0;
};

}  // namespace landloc::sim
