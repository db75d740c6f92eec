// SPDX-License-Identifier: MIT
// What one receiver makes of the frames that reach its antenna: acquisition, collision and
// capture, kept apart from the radio's state machine (ns-3's PHY / InterferenceHelper split,
// STYLE.md). SimRadio tells it when its receiver is on and when arrivals start and end; the model
// says whether a frame was missed, acquired, or lost to an overlap.
//
// The rule:
// - acquisition: a frame is acquired only if the receiver was on before `acquisition_symbols`
//   preamble symbols of it had passed (PAC-based preamble detection needs that much preamble
//   left), and only if the receiver is not already locked to another frame;
// - lock: the receiver stays on the first frame it acquired. The DW1000 does not re-synchronise
//   to a later preamble while it is receiving, so a later frame is never captured, however strong;
// - collision: any other frame on the antenna while the locked frame is received (one already on
//   the air when the lock began, or one starting during it) spoils the locked frame;
// - preamble capture (stated, off by default): the locked frame survives such an overlap when its
//   power exceeds the summed power of every frame that overlapped it by `capture_margin_db`.
//   A finite margin is an assumption of this model, not a measured DW1000 figure; the default
//   (infinite margin: every overlap loses the frame) is what every result so far was produced with;
// - a frame its sender aborted mid-air is truncated and lost.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "sim/sim_time.hpp"
#include "sim/uwb/dw1000_timing.hpp"
#include "sim/uwb/medium.hpp"

namespace landloc::sim {

struct ReceptionConfig {
  // The receiver must be on before this many preamble symbols have passed (half of the
  // 128-symbol preamble; PAC 8).
  uint16_t acquisition_symbols = 64;
  // Capture margin of the locked frame over its interferers, in dB; infinity: no capture.
  double capture_margin_db = std::numeric_limits<double>::infinity();
  PhyConfig phy{};
};

enum class ArrivalStart : uint8_t {
  Missed,      // receiver off, or on too late in the preamble
  Acquired,    // the receiver locks to this frame
  Interferer,  // the receiver is locked to another frame, which this one overlaps
};

enum class ArrivalEnd : uint8_t {
  NotLocked,  // not the frame the receiver was locked to: nothing to report
  Good,       // the locked frame was received
  Collided,   // the locked frame was lost to an overlap
  Truncated,  // the locked frame's sender aborted it
};

class ReceptionModel {
 public:
  explicit ReceptionModel(const ReceptionConfig& config = {}) : config_(config) {}

  // A frame starts at the antenna; `listening` and `listening_since` describe the receiver then.
  ArrivalStart on_arrival_start(const std::shared_ptr<const Arrival>& arrival, bool listening, SimTime listening_since);
  // A frame ends at the antenna. A locked frame's lock is released.
  ArrivalEnd on_arrival_end(const std::shared_ptr<const Arrival>& arrival);
  // The receiver was turned off (or re-armed): any lock is dropped; arrivals on the antenna stay.
  void drop_lock();

  bool locked() const { return locked_ != nullptr; }
  std::size_t on_antenna() const { return on_antenna_.size(); }
  const ReceptionConfig& config() const { return config_; }

 private:
  void add_interference(const Arrival& interferer);

  ReceptionConfig config_;
  std::shared_ptr<const Arrival> locked_;
  double interference_mw_ = 0.0;  // summed power of the frames that overlapped the locked one
  bool overlapped_ = false;
  std::vector<std::shared_ptr<const Arrival>> on_antenna_;  // arrivals in progress here
};

}  // namespace landloc::sim
