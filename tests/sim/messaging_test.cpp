// SPDX-License-Identifier: MIT
// send_msg, send_msg_wait_rsp and wait_msg (paper §III-B) between simulated devices.
#include <gtest/gtest.h>

#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

using uwb::MessageStatus;

TEST(Messaging, SendMsgDeliversThePayloadToTheDestinationOnly) {
  UwbTestbed bed(ideal_channel(), 31);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  UwbDevice& b = bed.add(2, {2, 0, 0});
  UwbDevice& c = bed.add(3, {0, 2, 0});
  const uint8_t hello[5] = {'h', 'e', 'l', 'l', 'o'};
  ASSERT_EQ(a.send_msg(2, hello, 5), MessageStatus::Ok);
  bed.run_for(0.002);
  ASSERT_EQ(b.messages().size(), 1u);
  EXPECT_EQ(b.messages()[0].frame.src, 1);
  ASSERT_EQ(b.messages()[0].frame.payload_length, 5);
  EXPECT_EQ(b.messages()[0].frame.payload[4], 'o');
  EXPECT_TRUE(c.messages().empty());
  EXPECT_EQ(c.node().counters().not_for_us, 1u);
  // Broadcast reaches both.
  ASSERT_EQ(a.send_msg(uwb::kBroadcastId, hello, 1), MessageStatus::Ok);
  bed.run_for(0.002);
  EXPECT_EQ(b.messages().size(), 2u);
  EXPECT_EQ(c.messages().size(), 1u);
  // After sending, the sender listens again (responder by default).
  EXPECT_TRUE(a.radio().receiving());
  uint8_t big[122] = {};
  EXPECT_EQ(a.send_msg(2, big, 122), MessageStatus::InvalidArgument);
}

TEST(Messaging, SendMsgWaitRspGetsTheReply) {
  UwbTestbed bed(ideal_channel(), 32);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  UwbDevice& b = bed.add(2, {2, 0, 0});
  b.on_received = [&](const ReceivedMessage& m) {
    const uint8_t reply[2] = {static_cast<uint8_t>(m.frame.payload[0] + 1), 0x55};
    b.send_msg(m.frame.src, reply, 2);
  };
  const uint8_t ask[1] = {41};
  ASSERT_EQ(a.send_msg_wait_rsp(2, ask, 1, 5000), MessageStatus::Ok);
  bed.run_for(0.01);
  ASSERT_EQ(a.wait_outcomes().size(), 1u);
  EXPECT_EQ(a.wait_outcomes()[0], MessageStatus::Ok);
  ASSERT_EQ(a.messages().size(), 1u);
  EXPECT_EQ(a.messages()[0].frame.payload[0], 42);
}

TEST(Messaging, WaitMsgTimesOutWithoutTraffic) {
  UwbTestbed bed(ideal_channel(), 33);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  ASSERT_EQ(a.wait_msg(2000), MessageStatus::Ok);
  EXPECT_EQ(a.wait_msg(2000), MessageStatus::Busy);
  bed.run_for(0.01);
  ASSERT_EQ(a.wait_outcomes().size(), 1u);
  EXPECT_EQ(a.wait_outcomes()[0], MessageStatus::Timeout);
  EXPECT_TRUE(a.radio().receiving());  // back to listening
}

}  // namespace
}  // namespace landloc::sim
