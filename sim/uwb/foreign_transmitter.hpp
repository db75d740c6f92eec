// SPDX-License-Identifier: MIT
// Another UWB system on the same channel: frames that are not ours, at a given mean rate
// (Poisson arrivals). They occupy the air (and so collide with our frames) and exercise every
// rejection path of the frame decoder and the ranging payload checks.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "sim/event_queue.hpp"
#include "sim/random.hpp"
#include "sim/uwb/dw1000_timing.hpp"
#include "sim/uwb/medium.hpp"

namespace landloc::sim {

enum class ForeignKind : uint8_t {
  BadControlByte,  // byte 0 ≠ 0xDE: another vendor's frames
  UnknownType,     // 0xDE but a type no USL node knows
  BadLength,       // 0xDE, a ranging type, a payload of the wrong length
  Mixed,           // each frame one of the three at random
};

struct ForeignTrafficConfig {
  uint32_t air_key = 0xF0000000u;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double rate_hz = 1000.0;
  ForeignKind kind = ForeignKind::Mixed;
  uint8_t target_id = 0xFF;  // destination byte of the USL-looking frames
  PhyConfig phy{};
};

class ForeignTransmitter {
 public:
  ForeignTransmitter(EventQueue& queue, Medium& medium, const ForeignTrafficConfig& config, uint64_t run_seed);
  ~ForeignTransmitter();
  void start();
  void stop();
  uint64_t sent() const { return sent_; }

 private:
  void emit();
  EventQueue& queue_;
  Medium& medium_;
  ForeignTrafficConfig config_;
  Rng rng_;
  EventId next_ = kNoEvent;
  uint64_t sent_ = 0;
};

}  // namespace landloc::sim
