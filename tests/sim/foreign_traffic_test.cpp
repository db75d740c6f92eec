// SPDX-License-Identifier: MIT
// Ranging next to another UWB system sending 1000 foreign frames per second.
#include "sim/uwb/foreign_transmitter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

using uwb::DecodeStatus;

TEST(ForeignTraffic, RangingSurvivesAndEveryForeignFrameIsRejectedForItsReason) {
  UwbTestbed bed(ideal_channel(), 41);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  UwbDevice& b = bed.add(2, {4, 3, 0});
  ForeignTrafficConfig fc;
  fc.position = {2, 2, 1};
  fc.rate_hz = 1000.0;
  fc.kind = ForeignKind::Mixed;
  fc.target_id = uwb::kBroadcastId;
  ForeignTransmitter foreign(bed.queue(), bed.medium(), fc, bed.seed());
  foreign.start();
  int started = 0;
  for (int i = 0; i < 400; ++i) {
    started += a.range_with(2, uwb::TwrMethod::DoubleSided4).status == uwb::RangeStatus::Ok;
    bed.run_for(0.005);
  }
  foreign.stop();
  EXPECT_GT(foreign.sent(), 1500u);
  int good = 0;
  for (const auto& r : a.results()) {
    if (!r.has_range) continue;
    ++good;
    EXPECT_NEAR(r.range_m, 5.0, 0.02);
  }
  for (const auto& r : b.results()) {
    if (r.has_range) {
      EXPECT_NEAR(r.range_m, 5.0, 0.02);
    }
  }
  // Heavy load: a foreign frame every ~1.2 ms. Each of the 4 frames of an exchange survives with
  // p ≈ 0.55 (overlap with a foreign frame: rate · (180 + 180 µs) ≈ 0.36; receiver deaf while the
  // software re-arms after a foreign frame: rate · 100 µs ≈ 0.1), so ≈ 0.55^4 ≈ 9 % of exchanges
  // complete. What matters: some do, and none is wrong.
  EXPECT_GT(good, started / 25);
  RecordProperty("completed", good);
  const auto& nc = b.node().counters();
  EXPECT_GT(nc.decode_errors[static_cast<int>(DecodeStatus::BadControlByte)], 0u);
  EXPECT_GT(nc.decode_errors[static_cast<int>(DecodeStatus::UnknownType)], 0u);
  EXPECT_GT(b.responder().counters().bad_payloads + a.node().counters().no_handler, 0u);
  EXPECT_FALSE(a.initiator().busy());
}

}  // namespace
}  // namespace landloc::sim
