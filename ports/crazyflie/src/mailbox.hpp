// SPDX-License-Identifier: MIT
// A one-slot mailbox between two tasks: one task posts a whole message (a kind and N floats),
// the other takes the newest one whole, or nothing. A sequence counter guards it (odd while a
// post is under way; the reader copies, then checks the counter did not move), so the reader can
// never act on a mix of two posts: the app task's serve position, three floats, used to be
// written before an atomic flag, and the Loco deck's task (priority 3, above the app's 1) could
// take the flag of one request with the position of the next.
//
// Never blocks: a take that overlaps a post returns false and the reader tries again at its next
// event (the deck's task wakes at least every kRequestPollMs while an AD waits for a request).
// One writer task and one reader task per mailbox. The fields are relaxed atomics (32-bit,
// lock-free loads and stores on the Cortex-M4), ordered by the counter's acquire/release.
#pragma once

#include <atomic>
#include <cstdint>

namespace landloc::cf {

template <int N>
struct MailMessage {
  uint8_t kind = 0;
  float value[N] = {};
};

template <int N>
class Mailbox {
 public:
  constexpr Mailbox() = default;

  // Writer only.
  void post(const MailMessage<N>& m) {
    const uint32_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);  // odd: being written
    std::atomic_thread_fence(std::memory_order_release);
    kind_.store(m.kind, std::memory_order_relaxed);
    for (int i = 0; i < N; ++i) value_[i].store(m.value[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  // Reader only: the newest message not taken yet, whole. False when there is none, or a post
  // is under way (then it is taken at a later call).
  bool take(MailMessage<N>* out) {
    const uint32_t before = seq_.load(std::memory_order_acquire);
    if ((before & 1u) != 0 || before == taken_) return false;
    MailMessage<N> copy;
    copy.kind = kind_.load(std::memory_order_relaxed);
    for (int i = 0; i < N; ++i) copy.value[i] = value_[i].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) != before) return false;  // overwritten meanwhile
    taken_ = before;
    *out = copy;
    return true;
  }

  // Reader only: forget what was posted so far (a rebuilt stack starts without old requests).
  void discard() { taken_ = seq_.load(std::memory_order_acquire) & ~1u; }

 private:
  std::atomic<uint32_t> seq_{0};
  std::atomic<uint8_t> kind_{0};
  std::atomic<float> value_[N] = {};
  uint32_t taken_ = 0;  // the reader's: the counter of the last message taken
};

}  // namespace landloc::cf
