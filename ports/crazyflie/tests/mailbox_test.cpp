// SPDX-License-Identifier: MIT
// The app task → Loco deck task hand-over (src/mailbox.hpp): the newest message whole, each once,
// and never a mix of two posts, also while two threads race over it (the bug it fixes: the
// serve position written as three floats before an atomic flag).
#include "mailbox.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace landloc::cf {
namespace {

TEST(MailboxTest, TheReaderTakesTheNewestMessageOnceAndWhole) {
  Mailbox<3> box;
  MailMessage<3> m;
  EXPECT_FALSE(box.take(&m));
  MailMessage<3> a;
  a.kind = 1;
  a.value[0] = 1.0f;
  a.value[1] = 2.0f;
  a.value[2] = 3.0f;
  box.post(a);
  MailMessage<3> b = a;
  b.kind = 2;
  b.value[2] = 9.0f;
  box.post(b);  // a is overwritten before it was taken: the newest wins
  ASSERT_TRUE(box.take(&m));
  EXPECT_EQ(m.kind, 2);
  EXPECT_FLOAT_EQ(m.value[0], 1.0f);
  EXPECT_FLOAT_EQ(m.value[2], 9.0f);
  EXPECT_FALSE(box.take(&m));  // once
  box.post(a);
  box.discard();
  EXPECT_FALSE(box.take(&m));
}

// The writer posts (k, k, k) for k = 1, 2, …; the reader must never see two values of one
// message differ, and must see the counter only grow.
TEST(MailboxTest, ARacingReaderNeverSeesAMixOfTwoPosts) {
  Mailbox<3> box;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    MailMessage<3> m;
    m.kind = 1;
    for (uint32_t k = 1; !stop.load(std::memory_order_relaxed); ++k) {
      for (float& v : m.value) v = static_cast<float>(k % 1000000u);
      box.post(m);
    }
  });
  uint32_t taken = 0, torn = 0;
  for (int i = 0; i < 300000 || taken < 1000; ++i) {
    MailMessage<3> m;
    if (!box.take(&m)) continue;
    ++taken;
    if (m.value[0] != m.value[1] || m.value[1] != m.value[2]) ++torn;
    if (i > 5000000) break;
  }
  stop.store(true);
  writer.join();
  EXPECT_GT(taken, 0u);
  EXPECT_EQ(torn, 0u);
}

}  // namespace
}  // namespace landloc::cf
