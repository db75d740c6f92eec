// SPDX-License-Identifier: MIT
#include "sim/event_queue.hpp"

#include <cstdio>
#include <cstdlib>

namespace landloc::sim {

EventId EventQueue::schedule_at(SimTime t, Action action) {
  uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    if (slots_.size() > kSlotMask) {
      std::fprintf(stderr, "EventQueue: more than %llu events pending\n", static_cast<unsigned long long>(kSlotMask));
      std::abort();
    }
    slot = static_cast<uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  const EventId id = (next_sequence_++ << kSlotBits) | slot;
  slots_[slot].id = id;
  slots_[slot].action = std::move(action);
  ++live_;
  heap_.push({t < now_ ? now_ : t, id});
  return id;
}

bool EventQueue::pending(EventId id) const {
  const uint64_t slot = id & kSlotMask;
  return id != kNoEvent && slot < slots_.size() && slots_[slot].id == id;
}

EventQueue::Action EventQueue::take(EventId id) {
  Slot& s = slots_[id & kSlotMask];
  Action a = std::move(s.action);
  s.id = kNoEvent;
  free_slots_.push_back(static_cast<uint32_t>(id & kSlotMask));
  --live_;
  return a;
}

void EventQueue::cancel(EventId id) {
  if (pending(id)) take(id);  // its heap entry is skipped when it comes up
}

bool EventQueue::step() {
  while (!heap_.empty()) {
    const Entry e = heap_.top();
    heap_.pop();
    if (!live(e)) continue;  // cancelled
    Action action = take(e.id);
    now_ = e.time;
    ++executed_;
    action();
    return true;
  }
  return false;
}

void EventQueue::run_until(SimTime t) {
  while (!heap_.empty()) {
    const Entry& e = heap_.top();
    if (!live(e)) {
      heap_.pop();
      continue;
    }
    if (e.time > t) break;
    step();
  }
  if (t > now_) now_ = t;
}

}  // namespace landloc::sim
