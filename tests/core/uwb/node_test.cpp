// SPDX-License-Identifier: MIT
// Node dispatch without any simulator: a fake radio records what the node asks of it.
#include "core/uwb/node.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace landloc::uwb {
namespace {

class FakeRadio final : public Radio {
 public:
  uint64_t device_time_ticks() override { return now; }
  RadioStatus transmit(const TxRequest&) override {
    ++transmits;
    return RadioStatus::Ok;
  }
  RadioStatus receive(uint16_t timeout_uus, bool, uint64_t) override {
    receives.push_back(timeout_uus);
    return RadioStatus::Ok;
  }
  void idle() override { ++idles; }
  void sleep() override {}
  void wake() override {}
  uint16_t tx_antenna_delay_ticks() const override { return 16436; }
  uint64_t now = 0;
  int transmits = 0, idles = 0;
  std::vector<uint16_t> receives;
};

class Recorder final : public Protocol {
 public:
  TimeoutUs on_frame(Radio&, const Frame& f, const RadioEvent&) override {
    frames.push_back(f.type);
    return 123;
  }
  TimeoutUs on_radio_event(Radio&, const RadioEvent& e) override {
    events.push_back(e.type);
    return 456;
  }
  TimeoutUs on_ignored_frame(Radio&) override {
    ++ignored;
    return 789;
  }
  std::vector<FrameType> frames;
  std::vector<RadioEventType> events;
  int ignored = 0;
};

RadioEvent rx(const std::vector<uint8_t>& bytes) {
  RadioEvent e;
  e.type = RadioEventType::RxGood;
  e.data = bytes.data();
  e.frame_length = static_cast<uint16_t>(bytes.size());
  return e;
}

TEST(Node, ResponderByDefaultAndRoleSwitches) {
  Node n(5);
  EXPECT_EQ(n.id(), 5);
  EXPECT_EQ(n.role(), Role::Responder);
  n.set_role(Role::Initiator);
  EXPECT_EQ(n.role(), Role::Initiator);
  n.set_role(Role::Responder);
  EXPECT_EQ(n.role(), Role::Responder);
}

TEST(Node, DispatchesByTypeAndFiltersDestination) {
  Node n(5);
  FakeRadio radio;
  Recorder user, ranging;
  ASSERT_TRUE(n.attach(FrameType::UserMessage, &user));
  ASSERT_TRUE(n.attach(FrameType::RangeInit, &ranging));
  const std::vector<uint8_t> msg = {0xDE, 1, 5, 0x07, 9, 0, 0};
  const std::vector<uint8_t> bcast = {0xDE, 1, 0xFF, 0x02, 0, 0, 0, 0};
  const std::vector<uint8_t> other = {0xDE, 1, 6, 0x07, 9, 0, 0};
  EXPECT_EQ(n.on_event(radio, rx(msg)), 123u);
  EXPECT_EQ(n.on_event(radio, rx(bcast)), 123u);
  EXPECT_EQ(n.on_event(radio, rx(other)), kNoTimeout);
  ASSERT_EQ(user.frames.size(), 1u);
  ASSERT_EQ(ranging.frames.size(), 1u);
  EXPECT_EQ(n.counters().not_for_us, 1u);
  EXPECT_EQ(n.counters().dispatched, 2u);
  // The ignored frame put the listening node back in RX without a timeout.
  ASSERT_EQ(radio.receives.size(), 1u);
  EXPECT_EQ(radio.receives[0], 0);
}

TEST(Node, ForeignAndUnknownFramesAreCountedPerReason) {
  Node n(5);
  FakeRadio radio;
  const std::vector<uint8_t> foreign = {0x41, 1, 5, 0x07, 0, 0};
  const std::vector<uint8_t> unknown = {0xDE, 1, 5, 0x99, 0, 0};
  const std::vector<uint8_t> runt = {0xDE, 1, 5};
  n.on_event(radio, rx(foreign));
  n.on_event(radio, rx(unknown));
  n.on_event(radio, rx(runt));
  const std::vector<uint8_t> unhandled = {0xDE, 1, 5, 0x07, 0, 0};
  n.on_event(radio, rx(unhandled));
  EXPECT_EQ(n.counters().decode_errors[static_cast<int>(DecodeStatus::BadControlByte)], 1u);
  EXPECT_EQ(n.counters().decode_errors[static_cast<int>(DecodeStatus::UnknownType)], 1u);
  EXPECT_EQ(n.counters().decode_errors[static_cast<int>(DecodeStatus::TooShort)], 1u);
  EXPECT_EQ(n.counters().no_handler, 1u);
  EXPECT_EQ(radio.receives.size(), 4u);
}

TEST(Node, OwnerGetsRadioEventsAndIgnoredFrames) {
  Node n(5);
  FakeRadio radio;
  Recorder a, b;
  n.attach(FrameType::Response, &a);
  n.attach(FrameType::UserMessage, &b);
  ASSERT_TRUE(n.acquire(&a));
  EXPECT_FALSE(n.acquire(&b));
  RadioEvent done;
  done.type = RadioEventType::TxDone;
  EXPECT_EQ(n.on_event(radio, done), 456u);
  // A user message while `a` owns the node is not b's to take: a re-arms its receiver.
  const std::vector<uint8_t> msg = {0xDE, 1, 5, 0x07, 0, 0};
  EXPECT_EQ(n.on_event(radio, rx(msg)), 789u);
  EXPECT_TRUE(b.frames.empty());
  EXPECT_EQ(a.ignored, 1);
  n.release(&b);  // not the owner: no effect
  EXPECT_EQ(n.owner(), &a);
  n.release(&a);
  EXPECT_EQ(n.owner(), nullptr);
}

TEST(Node, NotListeningLeavesTheRadioIdle) {
  Node n(5);
  FakeRadio radio;
  n.set_listening(false);
  RadioEvent t;
  t.type = RadioEventType::RxTimeout;
  n.on_event(radio, t);
  EXPECT_TRUE(radio.receives.empty());
  EXPECT_EQ(radio.idles, 1);
  EXPECT_FALSE(n.attach(static_cast<FrameType>(0x42), nullptr));
}

}  // namespace
}  // namespace landloc::uwb
