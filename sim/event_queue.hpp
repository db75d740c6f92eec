// SPDX-License-Identifier: MIT
// Discrete-event scheduler: integer-picosecond time; events at equal times run in the order they
// were scheduled, so a run is deterministic. Cancelled events are dropped lazily.
//
// Cost matters: a paper-swarm mission runs 1.7 M events, 128 MDs 20 M. So an action is built
// straight into its slot (no temporary moved in), runs in place (slots live in chunks that never
// move, so events it schedules cannot invalidate it), and the time order is a 4-ary heap of
// 16-byte entries (half the depth of a binary heap; a pop touches fewer cache lines).
#pragma once

#include <cstdint>
#include <climits>
#include <memory>
#include <type_traits>
#include <utility>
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
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, EventAction>>>
  EventId schedule_at(SimTime t, F&& f) {
    const uint32_t s = acquire_slot();
    slot(s).action.emplace(std::forward<F>(f));
    return push(t, s, next_sequence_++);
  }
  EventId schedule_at(SimTime t, Action action);
  template <class F>
  EventId schedule_in(SimTime dt, F&& f) {
    return schedule_at(now_ + dt, std::forward<F>(f));
  }
  // A series of events known at once (a frame's arrivals at every receiver) can run as one heap
  // entry: reserve their sequence numbers when they would have been scheduled, schedule the first
  // with schedule_at_sequence, and from inside it claim() each next one. claim(t, seq) is true when
  // (t, seq) comes before every pending event and within the running run_until; the clock then
  // moves to t and the caller runs that event at once. Otherwise the caller schedules it (again
  // with its own sequence number). Either way every event runs at the time and in the order it
  // would have as an event of its own, so results are the same to the bit.
  uint64_t reserve_sequences(uint64_t n) {
    const uint64_t first = next_sequence_;
    next_sequence_ += n;
    return first;
  }
  template <class F>
  EventId schedule_at_sequence(SimTime t, uint64_t sequence, F&& f) {
    const uint32_t s = acquire_slot();
    slot(s).action.emplace(std::forward<F>(f));
    return push(t, s, sequence);
  }
  bool claim(SimTime t, uint64_t sequence);
  // Cancelling an event that already ran (or is running), or kNoEvent, does nothing.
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
  static constexpr int kChunkBits = 6;  // 64 slots per chunk
  static constexpr uint32_t kChunkMask = (1u << kChunkBits) - 1;
  struct Entry {
    SimTime time;
    EventId id;
  };
  static bool earlier(const Entry& a, const Entry& b) { return a.time != b.time ? a.time < b.time : a.id < b.id; }
  struct Slot {
    EventId id = kNoEvent;  // the event it holds; kNoEvent when free (or running)
    Action action;
  };
  Slot& slot(uint64_t s) { return chunks_[s >> kChunkBits][s & kChunkMask]; }
  const Slot& slot(uint64_t s) const { return chunks_[s >> kChunkBits][s & kChunkMask]; }
  bool live(const Entry& e) const { return slot(e.id & kSlotMask).id == e.id; }
  uint32_t acquire_slot();
  EventId push(SimTime t, uint32_t slot, uint64_t sequence);
  void pop_top();
  void run(const Entry& e);  // runs a live entry already popped

  std::vector<Entry> heap_;  // 4-ary min-heap by (time, id)
  std::vector<std::unique_ptr<Slot[]>> chunks_;
  uint32_t slot_count_ = 0;
  std::vector<uint32_t> free_slots_;
  size_t live_ = 0;
  SimTime now_ = 0;
  SimTime claim_limit_ = INT64_MIN;  // run_until's bound while it runs; nothing is claimed outside it
  uint64_t next_sequence_ = 1;
  uint64_t executed_ = 0;
};

}  // namespace landloc::sim
