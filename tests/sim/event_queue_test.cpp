// SPDX-License-Identifier: MIT
#include "sim/event_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace landloc::sim {
namespace {

TEST(EventQueue, RunsInTimeOrderAndEqualTimesInSchedulingOrder) {
  EventQueue q;
  std::vector<int> order;
  q.schedule_at(300, [&] { order.push_back(3); });
  q.schedule_at(100, [&] { order.push_back(1); });
  q.schedule_at(200, [&] { order.push_back(20); });
  q.schedule_at(200, [&] { order.push_back(21); });
  q.schedule_at(200, [&] { order.push_back(22); });
  while (q.step()) {
  }
  EXPECT_EQ(order, (std::vector<int>{1, 20, 21, 22, 3}));
  EXPECT_EQ(q.now(), 300);
}

TEST(EventQueue, CancelAndRunUntil) {
  EventQueue q;
  int ran = 0;
  const EventId a = q.schedule_at(10, [&] { ++ran; });
  q.schedule_at(20, [&] { ran += 10; });
  q.schedule_at(50, [&] { ran += 100; });
  q.cancel(a);
  q.cancel(a);        // twice is harmless
  q.cancel(kNoEvent);
  EXPECT_FALSE(q.pending(a));
  q.run_until(30);
  EXPECT_EQ(ran, 10);
  EXPECT_EQ(q.now(), 30);
  EXPECT_EQ(q.size(), 1u);
  q.run_until(60);
  EXPECT_EQ(ran, 110);
}

TEST(EventQueue, EventsMayScheduleEventsAndThePastClampsToNow) {
  EventQueue q;
  std::vector<SimTime> at;
  q.schedule_at(from_seconds(1.0), [&] {
    at.push_back(q.now());
    q.schedule_in(5, [&] { at.push_back(q.now()); });
    q.schedule_at(0, [&] { at.push_back(q.now()); });  // in the past: runs now
  });
  while (q.step()) {
  }
  ASSERT_EQ(at.size(), 3u);
  EXPECT_EQ(at[0], kPicosecondsPerSecond);
  EXPECT_EQ(at[1], kPicosecondsPerSecond);
  EXPECT_EQ(at[2], kPicosecondsPerSecond + 5);
}

}  // namespace
}  // namespace landloc::sim
