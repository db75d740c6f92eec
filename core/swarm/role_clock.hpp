// SPDX-License-Identifier: MIT
// What a role that wraps a Node needs of time: device-tick ↔ µs conversions, and one software
// timer shared by the role's own schedule and the node's exchange watchdog. A software timeout
// goes to the node only when the node's own deadline has come; the role returns the earlier of
// the two timeouts to the firmware loop.
#pragma once

#include <cstdint>

#include "core/uwb/device_time.hpp"
#include "core/uwb/node.hpp"

namespace landloc::swarm {

// 63897.6 ticks per µs, exactly: × 638976 / 10.
constexpr uint64_t us_to_ticks(uint64_t us) { return us * 638976u / 10u; }
constexpr int64_t ticks_to_us(int64_t ticks) { return ticks * 10 / 638976; }
// An action this close (2 µs) counts as due.
inline constexpr int64_t kDueTicks = 2 * 63898;

// Microseconds until `target` (device ticks), at least 1; kNoTimeout for none.
inline uwb::TimeoutUs timeout_until(uint64_t target_ticks, uint64_t now_ticks) {
  const int64_t us = ticks_to_us(uwb::diff40(target_ticks, now_ticks));
  return us < 1 ? uwb::TimeoutUs{1} : static_cast<uwb::TimeoutUs>(us);
}

class NodeTimer {
 public:
  // Hands `event` to the node if it is a radio event, or a software timeout at the node's
  // deadline; remembers the node's next deadline.
  void forward(uwb::Node& node, uwb::Radio& radio, const uwb::RadioEvent& event) {
    const uint64_t now = radio.device_time_ticks();
    const bool for_node = event.type != uwb::RadioEventType::SoftwareTimeout ||
                          (valid_ && uwb::diff40(deadline_, now) <= kDueTicks);
    if (!for_node) return;
    valid_ = false;
    note(radio, node.on_event(radio, event));
  }
  // Records a timeout the node (or one of its protocols) returned outside forward().
  void note(uwb::Radio& radio, uwb::TimeoutUs node_timeout) {
    if (node_timeout == uwb::kNoTimeout) return;
    deadline_ = uwb::add40(radio.device_time_ticks(), static_cast<int64_t>(us_to_ticks(node_timeout)));
    valid_ = true;
  }
  // The earlier of the node's deadline and the role's own timeout.
  uwb::TimeoutUs merge(uwb::Radio& radio, uwb::TimeoutUs role_timeout) const {
    if (!valid_) return role_timeout;
    const uwb::TimeoutUs node_left = timeout_until(deadline_, radio.device_time_ticks());
    return node_left < role_timeout ? node_left : role_timeout;
  }

 private:
  uint64_t deadline_ = 0;
  bool valid_ = false;
};

}  // namespace landloc::swarm
