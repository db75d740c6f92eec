// SPDX-License-Identifier: MIT
// core's USL stack as a Loco deck algorithm: one uwb::Node with a TwrInitiator and a TwrResponder
// over the DW1000 adapter, driven by the deck's events, plus the anchor's polling schedule.
//
// The Loco deck's task (locodeck.c uwbTask) is the event loop: it calls onEvent for every
// interrupt (TX done, RX good, RX timeout, RX failed) and, when the wait it was told to do runs
// out without one, with eventTimeout; each call returns the next wait in milliseconds. core's
// handlers return microseconds relative to their return, so this class keeps the deadline core
// asked for in absolute time, delivers SoftwareTimeout only once that deadline has passed (the
// deck also wakes every 2 s for its health probe, and this class for the polling schedule), and
// returns the time to the earliest of the deadline and the next poll, rounded up to whole ms.
#pragma once

#include <cstdint>

#include "core/uwb/node.hpp"
#include "core/uwb/ranging/twr_initiator.hpp"
#include "core/uwb/ranging/twr_responder.hpp"
#include "core/uwb/ranging/twr_types.hpp"
#include "dw1000_radio.hpp"

namespace landloc::cf {

// The Loco deck's uwbEvent_t, in its order.
enum class LocoEvent : uint8_t { Timeout = 0, PacketReceived, PacketSent, ReceiveTimeout, ReceiveFailed };

// What onEvent returns for "no timeout": locodeck.h MAX_TIMEOUT (portMAX_DELAY).
inline constexpr uint32_t kWaitForeverMs = 0xFFFFFFFFu;

enum class UwbRole : uint8_t {
  Tag = 0,     // mission-drone side: answers polls, hands ranges + anchor positions to the estimator
  Anchor = 1,  // anchor-drone side: polls its peers in turn with its own position (RangeInitCoords)
};

struct AppConfig {
  UwbRole role = UwbRole::Tag;
  uint8_t id = 0;
  uint8_t first_peer = 0;  // an anchor polls first_peer, first_peer + 1, …, first_peer + peer_count − 1
  uint8_t peer_count = 0;
  uint16_t poll_period_ms = 10;  // between two consecutive polls of an anchor
  uwb::TwrMethod method = uwb::TwrMethod::DoubleSided3;
  float position_m[3] = {0.0f, 0.0f, 0.0f};  // an anchor's own position, sent in every poll
  float range_std_dev_m = 0.25f;             // what the tag tells the estimator
  Dw1000RadioConfig radio{};
  uwb::TwrConfig twr{};
};
bool same_config(const AppConfig& a, const AppConfig& b);

// Where a tag's ranges go (the stock EKF through estimatorEnqueueDistance on the drone).
class RangeSink {
 public:
  virtual void on_distance(uint8_t anchor_id, const float anchor_position_m[3], float range_m, float std_dev_m) = 0;

 protected:
  ~RangeSink() = default;
};

struct AlgorithmCounters {
  uint32_t polls_started = 0;
  uint32_t polls_refused = 0;  // start() did not send (node busy, position out of range, TX refused)
  uint32_t ranges_ok = 0;      // exchanges that ended Ok on this side (with or without a range here)
  uint32_t ranges_failed = 0;
  uint32_t distances_out = 0;  // handed to the RangeSink
  uint32_t software_timeouts = 0;
  uint32_t spurious_wakes = 0;  // eventTimeout before core's deadline (deck probe, poll schedule)
};

using ClockUs = uint64_t (*)();

class LocoAlgorithm final : public uwb::RangingObserver {
 public:
  // Trivially constructible, for static storage; init() builds the stack in place.
  LocoAlgorithm() = default;

  // The deck's init(dev): (re)builds node, initiator and responder and leaves the radio listening.
  void init(dwDevice_s* dev, const AppConfig& config, RangeSink* sink, ClockUs clock);
  // Rebuilds the stack when the configuration changed and no exchange is running.
  void update_config(const AppConfig& config);
  // The deck's onEvent: returns the wait in ms (kWaitForeverMs for none).
  uint32_t on_event(LocoEvent event);

  // Anchors heard in polls (for the deck's getAnchorPosition / getAnchorIdList).
  static constexpr uint8_t kMaxAnchors = 16;
  bool anchor_position(uint8_t anchor_id, float out_m[3]) const;
  uint8_t anchor_ids(uint8_t* out, int max_count) const;

  bool initialized() const { return node_ != nullptr; }
  const AppConfig& config() const { return config_; }
  const AlgorithmCounters& counters() const { return counters_; }
  const uwb::Node* node() const { return node_; }
  Dw1000Radio& radio() { return radio_; }

  void on_range(const uwb::RangeResult& result) override;

 private:
  void build();
  void deliver(const uwb::RadioEvent& event);
  void arm(uwb::TimeoutUs timeout_us);
  void maybe_poll();
  uint32_t next_wait_ms() const;
  bool polling() const { return config_.role == UwbRole::Anchor && config_.peer_count > 0; }
  void remember_anchor(uint8_t id, const float position_m[3]);

  struct KnownAnchor {
    uint8_t id = 0;
    bool valid = false;
    float position_m[3] = {0.0f, 0.0f, 0.0f};
  };

  Dw1000Radio radio_{};
  AppConfig config_{};
  RangeSink* sink_ = nullptr;
  ClockUs clock_ = nullptr;
  // In-place storage: these classes have constructors that must not run at static-init time.
  alignas(uwb::Node) unsigned char node_storage_[sizeof(uwb::Node)] = {};
  alignas(uwb::TwrInitiator) unsigned char initiator_storage_[sizeof(uwb::TwrInitiator)] = {};
  alignas(uwb::TwrResponder) unsigned char responder_storage_[sizeof(uwb::TwrResponder)] = {};
  uwb::Node* node_ = nullptr;
  uwb::TwrInitiator* initiator_ = nullptr;
  uwb::TwrResponder* responder_ = nullptr;
  bool deadline_armed_ = false;
  uint64_t deadline_us_ = 0;
  uint64_t next_poll_us_ = 0;
  uint8_t poll_index_ = 0;
  KnownAnchor anchors_[kMaxAnchors] = {};
  AlgorithmCounters counters_{};
};

}  // namespace landloc::cf
