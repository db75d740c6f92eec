// SPDX-License-Identifier: MIT
#include "sim/uwb/uwb_device.hpp"

#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "sim/uwb/attacker.hpp"

namespace landloc::sim {
namespace {
SimRadioConfig keyed(const UwbDeviceConfig& c) {
  SimRadioConfig r = c.radio;
  if (r.air_key == 0) r.air_key = c.id;
  return r;
}
}  // namespace

UwbDevice::UwbDevice(EventQueue& queue, Medium& medium, const UwbDeviceConfig& config, uint64_t run_seed)
    : queue_(queue),
      radio_(queue, medium, keyed(config), run_seed),
      node_(config.id),
      initiator_(node_, config.twr, this),
      responder_(node_, config.twr, this),
      messenger_(node_, this) {
  radio_.set_position(config.position);
  radio_.set_event_sink([this](const uwb::RadioEvent& e) { handle(e); });
}

void UwbDevice::handle(const uwb::RadioEvent& event) {
  if (failed_) return;  // events already on their way to the software find it dead
  uwb::EventHandler& h = handler_ != nullptr ? *handler_ : static_cast<uwb::EventHandler&>(node_);
  if (event.type != uwb::RadioEventType::RxGood) {
    arm(h.on_event(radio_, event));
    return;
  }
  const uint32_t sender = radio_.delivered_sender_key();
  const bool hostile = is_attacker_air_key(sender);
  const bool replay = sender == kAttackerAirKey + static_cast<uint32_t>(AttackKind::Replay);
  const auto dispatched_or_used = [this] { return node_.counters().dispatched + (frames_used_ ? *frames_used_ : 0u); };
  const uint32_t dispatched = dispatched_or_used();
  const uint32_t accepted = auth_ ? auth_->counters().accepted : 0;
  const uint32_t rejected = auth_ ? auth_->counters().total_rejected() : 0;
  const uwb::TimeoutUs next = h.on_event(radio_, event);
  const uint32_t now_rejected = auth_ ? auth_->counters().total_rejected() : 0;
  if (hostile) {
    const uint32_t taken = dispatched_or_used() - dispatched;
    const uint32_t passed = auth_ ? auth_->counters().accepted - accepted : 0;
    tally_.attacker_taken += taken;
    const uint8_t type = event.data != nullptr && event.frame_length > 3 ? static_cast<uint8_t>(event.data[3] & ~uwb::kAuthFlag) : 0xFF;
    const bool trusted = type == swarm::kBeaconFrameType || type == swarm::kBroadcastResponseType || type == swarm::kBroadcastPollType ||
                         (uwb::is_known_frame_type(type) && uwb::is_trusted_frame_type(static_cast<uwb::FrameType>(type)));
    if (!replay && trusted) tally_.forgeries_taken += taken;
    if (!replay && !trusted) tally_.untrusted_forgeries_taken += taken;
    if (replay) {
      tally_.replays_accepted += passed;
    } else {
      tally_.attacker_accepted += passed;
    }
    tally_.attacker_rejected += now_rejected - rejected;
  } else {
    tally_.false_rejections += now_rejected - rejected;
  }
  arm(next);
}

void UwbDevice::enable_security(const uint8_t key[16], uint8_t epoch) {
  if (auth_ == nullptr) auth_ = std::make_unique<uwb::FrameAuth>();
  for (int i = 0; i < 16; ++i) key_[i] = key[i];
  auth_->set_key(key_, epoch);
  node_.set_auth(auth_.get());
}

void UwbDevice::reboot_security() {
  if (auth_ == nullptr) return;
  const uint8_t next_epoch = static_cast<uint8_t>(auth_->epoch() + 1);
  auth_->set_key(key_, next_epoch);
  auth_->forget_senders();
}

void UwbDevice::fail() {
  failed_ = true;
  queue_.cancel(timer_);
  timer_ = kNoEvent;
  radio_.sleep();
}

void UwbDevice::arm(uwb::TimeoutUs timeout_us) {
  queue_.cancel(timer_);
  timer_ = kNoEvent;
  if (timeout_us == uwb::kNoTimeout || failed_) return;
  timer_ = queue_.schedule_in(from_microseconds(timeout_us), [this] {
    timer_ = kNoEvent;
    uwb::RadioEvent e;
    e.type = uwb::RadioEventType::SoftwareTimeout;
    handle(e);
  });
}

void UwbDevice::start_listening() {
  if (!failed_) arm(node_.resume(radio_));
}

uwb::StartResult UwbDevice::range_with(uint8_t peer, uwb::TwrMethod method, const float* position_m) {
  if (failed_) return {uwb::RangeStatus::Aborted, uwb::kNoTimeout};  // a dead device starts nothing
  const uwb::StartResult r = initiator_.start(radio_, peer, method, position_m);
  if (r.status == uwb::RangeStatus::Ok) arm(r.timeout_us);
  return r;
}

uwb::MessageStatus UwbDevice::send_msg(uint8_t dst, const uint8_t* payload, uint8_t length) {
  return messenger_.send_msg(radio_, dst, payload, length);
}

uwb::MessageStatus UwbDevice::send_msg_wait_rsp(uint8_t dst, const uint8_t* payload, uint8_t length,
                                                uint16_t timeout_uus) {
  return messenger_.send_msg_wait_rsp(radio_, dst, payload, length, timeout_uus);
}

uwb::MessageStatus UwbDevice::wait_msg(uint16_t timeout_uus) { return messenger_.wait_msg(radio_, timeout_uus); }

void UwbDevice::clear_records() {
  results_.clear();
  messages_.clear();
  wait_outcomes_.clear();
}

void UwbDevice::on_range(const uwb::RangeResult& result) {
  results_.push_back(result);
  if (on_result) on_result(result);
}

void UwbDevice::on_message(const uwb::Frame& frame, const uwb::RadioEvent& event) {
  messages_.push_back({frame, event.timestamp_ticks, queue_.now()});
  if (on_received) on_received(messages_.back());
}

void UwbDevice::on_wait_done(uwb::MessageStatus status) { wait_outcomes_.push_back(status); }

}  // namespace landloc::sim
