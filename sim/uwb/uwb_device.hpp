// SPDX-License-Identifier: MIT
// One simulated UWB device: a SimRadio and the firmware stack of core/ on top of it (Node, TWR
// initiator and responder, messenger), connected the way the firmware's event loop connects them:
// radio events go to Node::on_event, and the timeout it returns arms a software timer.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/uwb/frame_auth.hpp"
#include "core/uwb/messaging.hpp"
#include "core/uwb/node.hpp"
#include "core/uwb/ranging/twr_initiator.hpp"
#include "core/uwb/ranging/twr_responder.hpp"
#include "sim/uwb/sim_radio.hpp"

namespace landloc::sim {

struct UwbDeviceConfig {
  uint8_t id = 0;
  SimRadioConfig radio{};  // radio.air_key defaults to the id when left 0
  uwb::TwrConfig twr{};
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// What the simulator, which knows who really sent each frame, sees of frame authentication.
struct SecurityTally {
  uint32_t false_rejections = 0;   // genuine frames (not the attacker's) the node rejected
  uint32_t attacker_accepted = 0;  // authenticated frames from the attacker the node accepted (forged: must be 0)
  uint32_t attacker_rejected = 0;
  uint32_t attacker_taken = 0;     // attacker frames handed to a protocol (with or without security)
  uint32_t forgeries_taken = 0;    // … of them forged trusted frames (beacons included): with security, always 0
  uint32_t untrusted_forgeries_taken = 0;  // … forged plain ranging frames (a Final racing the genuine one)
  uint32_t replays_accepted = 0;   // replays that passed authentication (frames the node never got)
};

struct ReceivedMessage {
  uwb::Frame frame;
  uint64_t rx_ticks = 0;
  SimTime at = 0;
};

class UwbDevice final : public uwb::RangingObserver, public uwb::MessageObserver {
 public:
  UwbDevice(EventQueue& queue, Medium& medium, const UwbDeviceConfig& config, uint64_t run_seed);
  UwbDevice(const UwbDevice&) = delete;
  UwbDevice& operator=(const UwbDevice&) = delete;

  // Receiver on, as a responder (the default state of every USL node).
  void start_listening();
  uwb::StartResult range_with(uint8_t peer, uwb::TwrMethod method, const float* position_m = nullptr);
  uwb::MessageStatus send_msg(uint8_t dst, const uint8_t* payload, uint8_t length);
  uwb::MessageStatus send_msg_wait_rsp(uint8_t dst, const uint8_t* payload, uint8_t length, uint16_t timeout_uus);
  uwb::MessageStatus wait_msg(uint16_t timeout_uus);

  uint8_t id() const { return node_.id(); }
  uwb::Node& node() { return node_; }
  SimRadio& radio() { return radio_; }
  uwb::TwrInitiator& initiator() { return initiator_; }
  uwb::TwrResponder& responder() { return responder_; }
  uwb::Messenger& messenger() { return messenger_; }
  void set_position(const Eigen::Vector3d& p) { radio_.set_position(p); }
  // Route radio events to a role that wraps the node (nullptr: the node itself), and re-arm the
  // software timer with what the caller's own action returned.
  // `frames_used`, when given, is the role's count of frames it acted on (the beacon roles, which
  // bypass the node): the security tally then attributes its increments as it does dispatches.
  void set_handler(uwb::EventHandler* handler, const uint32_t* frames_used = nullptr) {
    handler_ = handler;
    frames_used_ = frames_used;
  }
  void arm_timeout(uwb::TimeoutUs timeout_us) { arm(timeout_us); }
  // The device dies (a crashed drone, a flat battery, a browned-out deck): the radio sleeps and
  // the firmware stops, so no event, timeout, transmission or reception happens any more.
  void fail();
  bool failed() const { return failed_; }

  // Frame authentication with the swarm key; `epoch` is the device's boot number. A reboot
  // (reboot_security) keeps the key, starts the next epoch at counter 0 and forgets every
  // sender's last counter, as a real power cycle does.
  void enable_security(const uint8_t key[16], uint8_t epoch);
  void reboot_security();
  const uwb::FrameAuth* auth() const { return auth_.get(); }
  uwb::FrameAuth* auth() { return auth_.get(); }  // for roles that bypass the node (beacons)
  const SecurityTally& security_tally() const { return tally_; }

  // Everything this device's stack reported, in order.
  const std::vector<uwb::RangeResult>& results() const { return results_; }
  const std::vector<ReceivedMessage>& messages() const { return messages_; }
  const std::vector<uwb::MessageStatus>& wait_outcomes() const { return wait_outcomes_; }
  void clear_records();
  // Optional hook, called after each result is recorded.
  std::function<void(const uwb::RangeResult&)> on_result;
  // Optional hook, called after each received message is recorded (it may reply with send_msg).
  std::function<void(const ReceivedMessage&)> on_received;

  void on_range(const uwb::RangeResult& result) override;
  void on_message(const uwb::Frame& frame, const uwb::RadioEvent& event) override;
  void on_wait_done(uwb::MessageStatus status) override;

 private:
  void handle(const uwb::RadioEvent& event);
  void arm(uwb::TimeoutUs timeout_us);

  EventQueue& queue_;
  SimRadio radio_;
  uwb::Node node_;
  uwb::TwrInitiator initiator_;
  uwb::TwrResponder responder_;
  uwb::Messenger messenger_;
  uwb::EventHandler* handler_ = nullptr;
  const uint32_t* frames_used_ = nullptr;
  EventId timer_ = kNoEvent;
  bool failed_ = false;
  std::unique_ptr<uwb::FrameAuth> auth_;
  uint8_t key_[16] = {};
  SecurityTally tally_{};
  std::vector<uwb::RangeResult> results_;
  std::vector<ReceivedMessage> messages_;
  std::vector<uwb::MessageStatus> wait_outcomes_;
};

}  // namespace landloc::sim
