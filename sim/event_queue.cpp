// SPDX-License-Identifier: MIT
#include "sim/event_queue.hpp"

namespace landloc::sim {

EventId EventQueue::schedule_at(SimTime t, Action action) {
  const EventId id = next_id_++;
  heap_.push({t < now_ ? now_ : t, id});
  actions_.emplace(id, std::move(action));
  return id;
}

void EventQueue::cancel(EventId id) { actions_.erase(id); }

bool EventQueue::step() {
  while (!heap_.empty()) {
    const Entry e = heap_.top();
    heap_.pop();
    auto it = actions_.find(e.id);
    if (it == actions_.end()) continue;  // cancelled
    Action action = std::move(it->second);
    actions_.erase(it);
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
    if (!actions_.count(e.id)) {
      heap_.pop();
      continue;
    }
    if (e.time > t) break;
    step();
  }
  if (t > now_) now_ = t;
}

}  // namespace landloc::sim
