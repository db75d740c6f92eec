// SPDX-License-Identifier: MIT
// The receiver of a beacon-mode role (AD or listening MD), duty-cycled around the bursts it
// expects: asleep between them, woken `wake_up_us` ahead (the DW1000 needs ≈ 0.5 ms out of SLEEP
// before it takes a receive command), listening through the burst. The DW1000 turns its receiver
// off after every frame, TX or refused command; the role says so with `stopped()`.
#pragma once

#include <cstdint>

#include "core/uwb/radio.hpp"

namespace landloc::swarm {

class BeaconReceiver {
 public:
  // Receiver off, radio awake: how a role starts.
  void reset() {
    phase_ = Phase::Listening;
    rx_on_ = false;
  }
  // The chip turned its receiver off (a frame, a TX, a refused command, an idle command).
  void stopped() { rx_on_ = false; }

  // Receiver on now, waking the radio first if it sleeps. False while it is still waking up
  // (the receive command is refused as Busy): try again later.
  bool listen(uwb::Radio& radio) {
    if (phase_ == Phase::Asleep) {
      radio.wake();
      phase_ = Phase::Waking;
    }
    if (!rx_on_) rx_on_ = radio.receive(0) == uwb::RadioStatus::Ok;  // Busy while still waking up
    if (rx_on_) phase_ = Phase::Listening;
    return rx_on_;
  }

  // A burst is close: wake a sleeping radio, or stop a listening receiver until then.
  void prepare(uwb::Radio& radio) {
    if (phase_ == Phase::Asleep) {
      radio.wake();
    } else if (phase_ == Phase::Listening) {
      radio.idle();
    }
    rx_on_ = false;
    phase_ = Phase::Waking;
  }

  // Nothing is due for a while: SLEEP. True when the radio went to sleep now.
  bool sleep(uwb::Radio& radio) {
    if (phase_ == Phase::Asleep) return false;
    radio.sleep();
    rx_on_ = false;
    phase_ = Phase::Asleep;
    return true;
  }

 private:
  enum class Phase : uint8_t { Listening, Asleep, Waking };
  Phase phase_ = Phase::Listening;
  bool rx_on_ = false;
};

}  // namespace landloc::swarm
