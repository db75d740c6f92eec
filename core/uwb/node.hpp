// SPDX-License-Identifier: MIT
// A USL node: its id, its role state and the dispatch of radio events. Protocols (TWR initiator,
// TWR responder, messaging, later the swarm roles) attach to frame types; while one of them runs
// an exchange it owns the node and receives every event until it releases it. Roles follow the
// Loco deck's event-handler style: on_event(radio, event) -> next timeout, never blocking.
#pragma once

#include <cstdint>

#include "core/uwb/frame.hpp"
#include "core/uwb/frame_auth.hpp"
#include "core/uwb/radio.hpp"

namespace landloc::uwb {

enum class Role : uint8_t { Responder, Initiator };

// Whatever the firmware loop (or the simulator) hands radio events to: a Node, or a role that
// wraps one. Returns the next software timeout.
class EventHandler {
 public:
  virtual TimeoutUs on_event(Radio& radio, const RadioEvent& event) = 0;

 protected:
  ~EventHandler() = default;
};

// Sees every valid USL frame the radio received, before the destination filter: how an
// anchor-drone overhears AD0's poll to a mission-drone and times its own slot (paper §IV).
class FrameMonitor {
 public:
  virtual void on_frame_heard(const Frame& frame, const RadioEvent& event) = 0;

 protected:
  ~FrameMonitor() = default;
};

class Protocol {
 public:
  // A decoded frame for this node, of a type this protocol is attached to (or, while it owns the
  // node, of any type it is attached to).
  virtual TimeoutUs on_frame(Radio& radio, const Frame& frame, const RadioEvent& event) = 0;
  // TxDone, RxTimeout, RxError, SoftwareTimeout while this protocol owns the node.
  virtual TimeoutUs on_radio_event(Radio& radio, const RadioEvent& event) = 0;
  // A frame arrived during this protocol's exchange but was not for it (foreign, other
  // destination, other type): the radio stopped receiving, so the protocol re-arms it.
  virtual TimeoutUs on_ignored_frame(Radio& radio) = 0;

 protected:
  ~Protocol() = default;
};

struct NodeCounters {
  uint32_t rx_frames = 0;        // RxGood events
  uint32_t dispatched = 0;       // frames handed to a protocol
  uint32_t not_for_us = 0;       // valid USL frames for another destination
  uint32_t no_handler = 0;       // valid frames of a type nobody handles (or not now)
  uint32_t decode_errors[6] = {};  // indexed by DecodeStatus
  uint32_t rx_errors = 0;
  uint32_t rx_timeouts = 0;
};

class Node final : public EventHandler {
 public:
  explicit Node(uint8_t id) : id_(id) {}

  uint8_t id() const { return id_; }
  Role role() const { return role_; }
  // Paper §III-B: every node is a responder by default; one switches to initiator to start an
  // exchange and back afterwards. Polls are answered only in the responder role.
  void set_role(Role role) { role_ = role; }

  // Whether the radio listens when no exchange is running (responder mode). When false the node
  // leaves the transceiver idle between exchanges (e.g. an anchor-drone outside its slot).
  void set_listening(bool listening) { listening_ = listening; }
  bool listening() const { return listening_; }

  // Route frames of `type` to `protocol` (nullptr detaches). Returns false for an unknown type.
  bool attach(FrameType type, Protocol* protocol);
  Protocol* handler(FrameType type) const;

  // Exchange ownership: false when another protocol already owns the node.
  bool acquire(Protocol* protocol);
  void release(const Protocol* protocol);
  Protocol* owner() const { return owner_; }

  TimeoutUs on_event(Radio& radio, const RadioEvent& event) override;
  void set_monitor(FrameMonitor* monitor) { monitor_ = monitor; }

  // Receiver on with no timeout if listening, transceiver idle otherwise.
  TimeoutUs resume(Radio& radio) const;

  const NodeCounters& counters() const { return counters_; }

  // Frame authentication (frame_auth.hpp): when set, trusted frames go out sealed (send_frame
  // with auth()) and come in only verified; rejected frames are counted there and ignored here.
  void set_auth(FrameAuth* auth) { auth_ = auth; }
  FrameAuth* auth() const { return auth_; }

 private:
  TimeoutUs ignore_frame(Radio& radio);

  uint8_t id_;
  Role role_ = Role::Responder;
  bool listening_ = true;
  Protocol* handlers_[kFrameTypeCount] = {};
  Protocol* owner_ = nullptr;
  FrameMonitor* monitor_ = nullptr;
  FrameAuth* auth_ = nullptr;
  NodeCounters counters_{};
};

}  // namespace landloc::uwb
