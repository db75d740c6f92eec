// SPDX-License-Identifier: MIT
#include "sim/uwb/foreign_transmitter.hpp"

#include <memory>

#include "core/uwb/frame.hpp"

namespace landloc::sim {

ForeignTransmitter::ForeignTransmitter(EventQueue& queue, Medium& medium, const ForeignTrafficConfig& config,
                                       uint64_t run_seed)
    : queue_(queue), medium_(medium), config_(config), rng_(Rng::stream(run_seed, {0xF0E16, config.air_key})) {}

ForeignTransmitter::~ForeignTransmitter() { stop(); }

void ForeignTransmitter::start() {
  if (next_ != kNoEvent || config_.rate_hz <= 0.0) return;
  next_ = queue_.schedule_in(from_seconds(rng_.exponential(1.0 / config_.rate_hz)), [this] { emit(); });
}

void ForeignTransmitter::stop() {
  queue_.cancel(next_);
  next_ = kNoEvent;
}

void ForeignTransmitter::emit() {
  auto t = std::make_shared<Transmission>();
  t->sender_key = config_.air_key;
  ForeignKind kind = config_.kind;
  if (kind == ForeignKind::Mixed) kind = static_cast<ForeignKind>(rng_.next_u64() % 3);
  auto byte = [this] { return static_cast<uint8_t>(rng_.next_u64()); };
  uint16_t n = 0;  // bytes before the FCS
  switch (kind) {
    case ForeignKind::BadControlByte: {
      n = static_cast<uint16_t>(4 + rng_.next_u64() % 60);
      for (uint16_t i = 0; i < n; ++i) t->bytes[i] = byte();
      if (t->bytes[0] == uwb::kControlByte) t->bytes[0] = 0x41;
      break;
    }
    case ForeignKind::UnknownType: {
      n = static_cast<uint16_t>(4 + rng_.next_u64() % 30);
      for (uint16_t i = 0; i < n; ++i) t->bytes[i] = byte();
      t->bytes[0] = uwb::kControlByte;
      t->bytes[2] = config_.target_id;
      uint8_t type = byte();
      while (uwb::is_known_frame_type(type)) type = byte();
      t->bytes[3] = type;
      break;
    }
    case ForeignKind::BadLength:
    case ForeignKind::Mixed: {
      // A ranging type whose payload matches none of the fixed lengths (2, 8, 9, 13, 5).
      static constexpr uint8_t kTypes[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06};
      static constexpr uint8_t kWrongLengths[] = {0, 1, 3, 4, 6, 7, 10, 11, 12, 14, 20, 40};
      const uint8_t payload = kWrongLengths[rng_.next_u64() % sizeof kWrongLengths];
      n = static_cast<uint16_t>(uwb::kHeaderLength + payload);
      for (uint16_t i = 0; i < n; ++i) t->bytes[i] = byte();
      t->bytes[0] = uwb::kControlByte;
      t->bytes[2] = config_.target_id;
      t->bytes[3] = kTypes[rng_.next_u64() % sizeof kTypes];
      break;
    }
  }
  t->frame_length = static_cast<uint16_t>(n + uwb::kFcsLength);
  const FrameTiming timing = frame_timing(config_.phy, t->frame_length);
  t->start = queue_.now();
  t->rmarker = t->start + timing.preamble_and_sfd;
  t->end = t->rmarker + timing.phr_and_data;
  ++sent_;
  medium_.transmit(t, config_.position);
  next_ = queue_.schedule_in(timing.total() + from_seconds(rng_.exponential(1.0 / config_.rate_hz)), [this] { emit(); });
}

}  // namespace landloc::sim
