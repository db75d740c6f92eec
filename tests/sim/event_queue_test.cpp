// SPDX-License-Identifier: MIT
#include "sim/event_queue.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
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

// Actions keep small captures inline and large ones on the heap; either way a capture is
// destroyed exactly once: after its event ran, when cancelled, or with the queue.
TEST(EventQueue, ActionsOwnTheirCapturesInlineOrOnTheHeap) {
  auto token = std::make_shared<int>(7);
  std::array<char, 300> big{};
  big[299] = 3;
  int sum = 0;
  {
    EventQueue q;
    q.schedule_at(1, [token, &sum] { sum += *token; });                  // inline
    q.schedule_at(2, [token, big, &sum] { sum += big[299] + *token; });  // larger than kInline: heap
    const EventId cancelled = q.schedule_at(3, [token, big, &sum] { sum += 1000; });
    q.schedule_at(4, [p = std::make_unique<int>(5), &sum] { sum += *p; });  // move-only
    q.schedule_at(9, [token] {});                                        // never runs: the queue dies first
    EXPECT_EQ(token.use_count(), 5);
    q.cancel(cancelled);
    EXPECT_EQ(token.use_count(), 4);
    q.run_until(5);
    EXPECT_EQ(sum, 7 + 10 + 5);
    EXPECT_EQ(token.use_count(), 2);
    EXPECT_EQ(q.size(), 1u);
  }
  EXPECT_EQ(token.use_count(), 1);
}

TEST(EventQueue, SlotsAreReusedWithoutConfusingOldIds) {
  EventQueue q;
  int ran = 0;
  const EventId a = q.schedule_at(10, [&] { ran += 1; });
  q.cancel(a);
  const EventId b = q.schedule_at(10, [&] { ran += 10; });  // may take a's slot
  EXPECT_NE(a, b);
  EXPECT_FALSE(q.pending(a));
  EXPECT_TRUE(q.pending(b));
  q.cancel(a);  // a stale id must not cancel b
  q.run_until(20);
  EXPECT_EQ(ran, 10);
  EXPECT_FALSE(q.pending(b));
}

}  // namespace
}  // namespace landloc::sim
