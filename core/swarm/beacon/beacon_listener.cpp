// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_listener.hpp"

#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/swarm/role_clock.hpp"
#include "core/uwb/device_time.hpp"

namespace landloc::swarm {

uwb::TimeoutUs BeaconListenerRole::start(uwb::Radio& radio) {
  running_ = true;
  synced_ = false;
  rx_.reset();
  return schedule_radio(radio);
}

void BeaconListenerRole::stop(uwb::Radio& radio) {
  running_ = false;
  rx_.stopped();
  radio.idle();
}

void BeaconListenerRole::on_frame(const uwb::RadioEvent& event) {
  ++counters_.frames;
  Beacon beacon;
  uint8_t src = 0;
  const BeaconOpen opened = open_beacon(auth_, event.data, event.frame_length, &src, &beacon);
  if (opened != BeaconOpen::Ok) {
    ++(opened == BeaconOpen::Rejected ? counters_.frames_rejected : counters_.frames_ignored);
    return;
  }
  const int j = static_cast<int>(src) - config_.tdoa.first_ad_id;
  if (j < 0 || j >= config_.tdoa.anchors) return;
  ++counters_.beacons_used;
  est::TdoaMeasurement m;
  if (tdoa_.on_beacon(src, beacon, event.timestamp_ticks, &m) && sink_ != nullptr) sink_->on_tdoa(m, event.timestamp_ticks);
  // AD_j's RMARKER came j slots after the burst's start (ToF ≪ a slot).
  burst_start_ = uwb::add40(event.timestamp_ticks, -static_cast<int64_t>(us_to_ticks(config_.schedule.slot_offset_us(static_cast<uint8_t>(j)))));
  synced_ = true;
  heard_this_burst_ = true;
  silent_cycles_ = 0;
}

uwb::TimeoutUs BeaconListenerRole::schedule_radio(uwb::Radio& radio) {
  if (!config_.duty_cycled || !synced_) return rx_.listen(radio) ? uwb::kNoTimeout : config_.wake_up_us;
  const BeaconSchedule& s = config_.schedule;
  const uint64_t now = radio.device_time_ticks();
  const int64_t cycle = static_cast<int64_t>(us_to_ticks(s.cycle_us));
  // The burst ends with its last slot; the whole slot is kept for the frame's tail and latency.
  const int64_t burst = static_cast<int64_t>(us_to_ticks(uint64_t{config_.tdoa.anchors} * s.slot_us));
  const int64_t guard = static_cast<int64_t>(us_to_ticks(config_.guard_us));
  const int64_t wake = static_cast<int64_t>(us_to_ticks(config_.wake_up_us));
  // On to the burst still to come (or in progress); a burst with nothing heard counts as silent.
  while (uwb::diff40(now, uwb::add40(burst_start_, burst)) >= 0) {
    burst_start_ = uwb::add40(burst_start_, cycle);
    if (!heard_this_burst_ && ++silent_cycles_ >= config_.resync_after_cycles) {
      synced_ = false;
      ++counters_.resyncs;
      return schedule_radio(radio);
    }
    heard_this_burst_ = false;
  }
  const uint64_t listen_from = uwb::add40(burst_start_, -guard);
  const uint64_t listen_to = uwb::add40(burst_start_, burst);
  if (uwb::diff40(now, listen_from) >= -kDueTicks) {
    if (!rx_.listen(radio)) return config_.wake_up_us;
    return timeout_until(listen_to, now);
  }
  const uint64_t wake_at = uwb::add40(listen_from, -wake);
  if (uwb::diff40(now, wake_at) >= -kDueTicks) {
    rx_.prepare(radio);
    return timeout_until(listen_from, now);
  }
  if (rx_.sleep(radio)) ++counters_.bursts_slept;
  return timeout_until(wake_at, now);
}

uwb::TimeoutUs BeaconListenerRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  if (!running_) return uwb::kNoTimeout;
  switch (event.type) {
    case uwb::RadioEventType::RxGood:
      rx_.stopped();  // the receiver stops after every frame
      on_frame(event);
      break;
    case uwb::RadioEventType::RxError:
      rx_.stopped();
      ++counters_.rx_errors;
      break;
    case uwb::RadioEventType::RxTimeout:
    case uwb::RadioEventType::TxDone:
      rx_.stopped();
      break;
    case uwb::RadioEventType::SoftwareTimeout:
      break;
  }
  return schedule_radio(radio);
}

}  // namespace landloc::swarm
