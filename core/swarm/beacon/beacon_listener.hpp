// SPDX-License-Identifier: MIT
// A mission-drone in TDoA mode: its receiver only listens, and each AD beacon it hears becomes a
// TDoA for its EKF (beacon_tdoa.hpp). It never transmits, so the anchors' schedule is the same for
// one listening MD or a thousand.
// Power (issue 14, item 5): the ADs' beacons come in one burst per cycle (M slots), so once it
// has heard one the MD knows when the next burst is due; it listens from `guard_us` before the
// burst to the end of its last slot and sleeps in between (waking `wake_up_us` early, REFERENCE.md
// §3: ≈ 0.5 ms from sleep). A cycle with nothing heard keeps the predicted timing; after
// `resync_after_cycles` such cycles the receiver stays on until a beacon is heard again.
#pragma once

#include <cstdint>

#include "core/estimation/ekf/measurements.hpp"
#include "core/swarm/beacon/beacon_auth.hpp"
#include "core/swarm/beacon/beacon_receiver.hpp"
#include "core/swarm/beacon/beacon_schedule.hpp"
#include "core/swarm/beacon/beacon_tdoa.hpp"
#include "core/uwb/node.hpp"
#include "core/uwb/radio.hpp"

namespace landloc::swarm {

class TdoaSink {
 public:
  virtual void on_tdoa(const est::TdoaMeasurement& m, uint64_t rx_timestamp) = 0;

 protected:
  ~TdoaSink() = default;
};

struct BeaconListenerConfig {
  BeaconTdoaConfig tdoa{};
  BeaconSchedule schedule{};     // the ADs' (anchors = tdoa.anchors)
  bool duty_cycled = true;       // false: the receiver is always on
  uint32_t guard_us = 300;       // listen this long before a burst's first RMARKER (≥ its preamble)
  uint32_t wake_up_us = 600;     // wake the radio this long before listening
  uint8_t resync_after_cycles = 3;
};

struct BeaconListenerCounters {
  uint32_t frames = 0;
  uint32_t frames_ignored = 0;  // foreign, malformed, or no beacon of our ADs
  uint32_t frames_rejected = 0; // beacons that failed authentication (reasons: the FrameAuth's counters)
  uint32_t beacons_used = 0;    // beacons of our ADs handed to the TDoA
  uint32_t rx_errors = 0;
  uint32_t bursts_slept = 0;    // times the radio slept between bursts
  uint32_t resyncs = 0;         // times the receiver stayed on to find the burst again
};

class BeaconListenerRole final : public uwb::EventHandler {
 public:
  explicit BeaconListenerRole(const BeaconListenerConfig& config) : config_(config), tdoa_(config.tdoa) {}
  explicit BeaconListenerRole(const BeaconTdoaConfig& tdoa) : BeaconListenerRole(BeaconListenerConfig{tdoa}) {}
  void set_sink(TdoaSink* sink) { sink_ = sink; }
  // Frame authentication (beacon_auth.hpp; nullptr: off): only verified beacons are used.
  void set_auth(uwb::FrameAuth* auth) { auth_ = auth; }

  uwb::TimeoutUs start(uwb::Radio& radio);
  void stop(uwb::Radio& radio);
  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;

  const BeaconTdoa& tdoa() const { return tdoa_; }
  const BeaconListenerCounters& counters() const { return counters_; }

 private:
  void on_frame(const uwb::RadioEvent& event);
  uwb::TimeoutUs schedule_radio(uwb::Radio& radio);

  BeaconListenerConfig config_;
  BeaconTdoa tdoa_;
  TdoaSink* sink_ = nullptr;
  uwb::FrameAuth* auth_ = nullptr;
  bool running_ = false;
  BeaconReceiver rx_;
  bool synced_ = false;
  uint64_t burst_start_ = 0;  // predicted RMARKER of slot 0 of the current/next burst, own ticks
  uint8_t silent_cycles_ = 0;
  bool heard_this_burst_ = false;
  BeaconListenerCounters counters_{};
};

}  // namespace landloc::swarm
