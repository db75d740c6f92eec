// SPDX-License-Identifier: MIT
// The air shared by every UWB antenna of a run. A transmission is handed to the channel model once
// per receiver; what survives arrives at that receiver delayed by its propagation time, as an
// arrival-start and an arrival-end event. Each receiver's ReceptionModel decides about
// acquisition, collisions and capture, since only it knows what it was listening to (ns-3's
// channel/PHY split, STYLE.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/uwb/frame.hpp"
#include "sim/event_queue.hpp"
#include "sim/uwb/channel_model.hpp"

namespace landloc::sim {

struct Transmission {
  uint32_t sender_key = 0;
  std::array<uint8_t, uwb::kMaxFrameLength> bytes{};  // header + payload + FCS
  uint16_t frame_length = 0;                           // including the 2-byte FCS
  SimTime start = 0, rmarker = 0, end = 0;             // at the sender's antenna
  double sender_clock_ppm = 0.0;
  bool aborted = false;  // the sender turned its transmitter off mid-frame
};

struct Arrival {
  std::shared_ptr<const Transmission> tx;
  SimTime start = 0, rmarker = 0, end = 0;  // at the receiver's antenna
  ChannelSample channel;
};

class AirReceiver {
 public:
  virtual uint32_t air_key() const = 0;
  virtual Eigen::Vector3d air_position() const = 0;
  virtual void on_arrival_start(const std::shared_ptr<const Arrival>& arrival) = 0;
  virtual void on_arrival_end(const std::shared_ptr<const Arrival>& arrival) = 0;

 protected:
  ~AirReceiver() = default;
};

struct MediumCounters {
  uint64_t transmissions = 0;
  uint64_t arrivals = 0;  // scheduled arrivals (not lost by the channel)
  uint64_t lost = 0;      // dropped by the channel model (loss, out of range)
};

class Medium {
 public:
  Medium(EventQueue& queue, ChannelModel& channel) : queue_(queue), channel_(channel) {}
  void attach(AirReceiver* receiver);
  void detach(AirReceiver* receiver);
  void transmit(const std::shared_ptr<const Transmission>& tx, const Eigen::Vector3d& position);
  const MediumCounters& counters() const { return counters_; }
  EventQueue& queue() { return queue_; }
  ChannelModel& channel() { return channel_; }

 private:
  EventQueue& queue_;
  ChannelModel& channel_;
  std::vector<AirReceiver*> receivers_;
  MediumCounters counters_{};
};

}  // namespace landloc::sim
