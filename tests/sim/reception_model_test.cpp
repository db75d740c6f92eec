// SPDX-License-Identifier: MIT
#include "sim/uwb/reception_model.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace landloc::sim {
namespace {

// A 20-byte frame (≈ 187 µs, REFERENCE.md §3) reaching the antenna at `start_us` with `power_dbm`.
std::shared_ptr<const Arrival> frame_at(double start_us, float power_dbm = -80.0f, bool aborted = false) {
  auto tx = std::make_shared<Transmission>();
  tx->frame_length = 20;
  tx->aborted = aborted;
  auto a = std::make_shared<Arrival>();
  a->tx = tx;
  const FrameTiming t = frame_timing(PhyConfig{}, 20);
  a->start = from_seconds(start_us * 1e-6);
  a->rmarker = a->start + t.preamble_and_sfd;
  a->end = a->start + t.total();
  a->channel.rx_power_dbm = power_dbm;
  return a;
}

TEST(ReceptionModel, AFrameAloneIsReceivedWhenTheReceiverWasOnInTime) {
  ReceptionModel m;
  const auto a = frame_at(100.0);
  EXPECT_EQ(m.on_arrival_start(a, true, 0), ArrivalStart::Acquired);
  EXPECT_TRUE(m.locked());
  EXPECT_EQ(m.on_arrival_end(a), ArrivalEnd::Good);
  EXPECT_FALSE(m.locked());
  EXPECT_EQ(m.on_antenna(), 0u);
}

TEST(ReceptionModel, AcquisitionNeedsTheReceiverOnWithinTheAcquisitionWindow) {
  // 64 preamble symbols of 1017.63 ns (PRF 64): ≈ 65.1 µs after the frame's start.
  const ReceptionConfig cfg;
  const SimTime window = cfg.acquisition_symbols * preamble_symbol(cfg.phy);
  EXPECT_NEAR(to_seconds(window), 65.13e-6, 0.05e-6);
  {
    ReceptionModel m(cfg);
    const auto a = frame_at(100.0);
    EXPECT_EQ(m.on_arrival_start(a, true, a->start + window), ArrivalStart::Acquired);
  }
  {
    ReceptionModel m(cfg);
    const auto a = frame_at(100.0);
    EXPECT_EQ(m.on_arrival_start(a, true, a->start + window + 1), ArrivalStart::Missed);
    EXPECT_EQ(m.on_arrival_end(a), ArrivalEnd::NotLocked);
  }
  {
    ReceptionModel m(cfg);
    EXPECT_EQ(m.on_arrival_start(frame_at(100.0), false, 0), ArrivalStart::Missed);
  }
}

TEST(ReceptionModel, AnOverlapLosesTheLockedFrameAndTheLaterOneIsNeverAcquired) {
  ReceptionModel m;
  const auto first = frame_at(100.0), second = frame_at(150.0);
  EXPECT_EQ(m.on_arrival_start(first, true, 0), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_start(second, true, 0), ArrivalStart::Interferer);
  EXPECT_EQ(m.on_arrival_end(first), ArrivalEnd::Collided);
  EXPECT_EQ(m.on_arrival_end(second), ArrivalEnd::NotLocked);
}

TEST(ReceptionModel, AFrameStillOnTheAirWhenTheLockBeginsSpoilsIt) {
  ReceptionModel m;
  const auto early = frame_at(0.0), late = frame_at(120.0);
  // The receiver comes on at 100 µs: too late for `early`, in time for `late`, which `early` overlaps.
  EXPECT_EQ(m.on_arrival_start(early, false, 0), ArrivalStart::Missed);
  EXPECT_EQ(m.on_arrival_start(late, true, from_seconds(100e-6)), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_end(early), ArrivalEnd::NotLocked);
  EXPECT_EQ(m.on_arrival_end(late), ArrivalEnd::Collided);
}

TEST(ReceptionModel, FramesThatDoNotOverlapAreBothReceived) {
  ReceptionModel m;
  const auto a = frame_at(0.0), b = frame_at(200.0);  // a ends at ≈ 187 µs
  ASSERT_LT(a->end, b->start);
  EXPECT_EQ(m.on_arrival_start(a, true, 0), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_end(a), ArrivalEnd::Good);
  EXPECT_EQ(m.on_arrival_start(b, true, 0), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_end(b), ArrivalEnd::Good);
}

TEST(ReceptionModel, AnAbortedFrameIsTruncated) {
  ReceptionModel m;
  const auto a = frame_at(0.0, -80.0f, true);
  EXPECT_EQ(m.on_arrival_start(a, true, 0), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_end(a), ArrivalEnd::Truncated);
}

TEST(ReceptionModel, DroppingTheLockForgetsTheFrameButNotTheAntenna) {
  ReceptionModel m;
  const auto a = frame_at(0.0), b = frame_at(20.0);
  EXPECT_EQ(m.on_arrival_start(a, true, 0), ArrivalStart::Acquired);
  m.drop_lock();  // the software turned the receiver off and on again
  EXPECT_FALSE(m.locked());
  EXPECT_EQ(m.on_arrival_start(b, true, from_seconds(10e-6)), ArrivalStart::Acquired);
  EXPECT_EQ(m.on_arrival_end(a), ArrivalEnd::NotLocked);
  EXPECT_EQ(m.on_arrival_end(b), ArrivalEnd::Collided);  // a was still on the air
}

// Preamble capture, the case this model states: by default (infinite margin) a frame 20 dB
// stronger than its interferer is lost all the same; with a finite margin the locked frame
// survives an interferer that much weaker, and a later, stronger frame is still never captured.
TEST(ReceptionModel, PreambleCaptureKeepsTheLockedFrameOnlyWhenEnabledAndStrongEnough) {
  {
    ReceptionModel m;
    const auto strong = frame_at(0.0, -60.0f), weak = frame_at(50.0, -80.0f);
    m.on_arrival_start(strong, true, 0);
    m.on_arrival_start(weak, true, 0);
    EXPECT_EQ(m.on_arrival_end(strong), ArrivalEnd::Collided);
  }
  ReceptionConfig cfg;
  cfg.capture_margin_db = 10.0;
  {
    ReceptionModel m(cfg);
    const auto strong = frame_at(0.0, -60.0f), weak = frame_at(50.0, -80.0f);
    EXPECT_EQ(m.on_arrival_start(strong, true, 0), ArrivalStart::Acquired);
    EXPECT_EQ(m.on_arrival_start(weak, true, 0), ArrivalStart::Interferer);
    EXPECT_EQ(m.on_arrival_end(strong), ArrivalEnd::Good);
    EXPECT_EQ(m.on_arrival_end(weak), ArrivalEnd::NotLocked);
  }
  {
    // Two interferers of −68 dBm sum to −65 dBm: 5 dB below the locked frame, under the margin.
    ReceptionModel m(cfg);
    const auto locked = frame_at(0.0, -60.0f), i1 = frame_at(30.0, -68.0f), i2 = frame_at(60.0, -68.0f);
    m.on_arrival_start(locked, true, 0);
    m.on_arrival_start(i1, true, 0);
    m.on_arrival_start(i2, true, 0);
    EXPECT_EQ(m.on_arrival_end(locked), ArrivalEnd::Collided);
  }
  {
    // The weak frame came first: the receiver stays on it and the strong one is not captured.
    ReceptionModel m(cfg);
    const auto weak = frame_at(0.0, -80.0f), strong = frame_at(50.0, -60.0f);
    EXPECT_EQ(m.on_arrival_start(weak, true, 0), ArrivalStart::Acquired);
    EXPECT_EQ(m.on_arrival_start(strong, true, 0), ArrivalStart::Interferer);
    EXPECT_EQ(m.on_arrival_end(weak), ArrivalEnd::Collided);
    EXPECT_EQ(m.on_arrival_end(strong), ArrivalEnd::NotLocked);
  }
}

}  // namespace
}  // namespace landloc::sim
