// SPDX-License-Identifier: MIT
#include "core/swarm/mission_drone.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace landloc::swarm {
namespace {

struct Sink final : AnchorRangeSink {
  void on_anchor_range(const est::RangeMeasurement& m) override { got.push_back(m); }
  std::vector<est::RangeMeasurement> got;
};

uwb::RangeResult from_anchor(uint8_t id, float range, bool with_position = true) {
  uwb::RangeResult r;
  r.status = uwb::RangeStatus::Ok;
  r.has_range = true;
  r.range_m = range;
  r.peer_id = id;
  r.has_peer_position = with_position;
  r.peer_position_m[0] = -2.0f;
  r.peer_position_m[1] = 2.0f;
  r.peer_position_m[2] = 0.02f;
  return r;
}

TEST(MissionDrone, RangesWithAnchorPositionsGoToTheEstimator) {
  Sink sink;
  MissionDroneRole md({0, 4, 0.1f, 50.0f}, &sink);
  md.on_range(from_anchor(2, 3.5f));
  ASSERT_EQ(sink.got.size(), 1u);
  EXPECT_FLOAT_EQ(sink.got[0].distance_m, 3.5f);
  EXPECT_FLOAT_EQ(sink.got[0].anchor_m[0], -2.0f);
  EXPECT_FLOAT_EQ(sink.got[0].std_m, 0.1f);
  EXPECT_EQ(sink.got[0].anchor_id, 2);
  float p[3];
  ASSERT_TRUE(md.anchor_position(2, p));  // learned over the air
  EXPECT_FLOAT_EQ(p[1], 2.0f);
  EXPECT_FALSE(md.anchor_position(1, p));
  EXPECT_EQ(md.ranges_from(2), 1u);
}

TEST(MissionDrone, AFrameFromAnUnknownAnchorIdIsIgnored) {
  Sink sink;
  MissionDroneRole md({0, 4, 0.1f, 50.0f}, &sink);
  md.on_range(from_anchor(4, 3.0f));   // ids 0..3 are this swarm's ADs
  md.on_range(from_anchor(77, 3.0f));
  EXPECT_TRUE(sink.got.empty());
  EXPECT_EQ(md.counters().unknown_anchor, 2u);
}

TEST(MissionDrone, FailuresPollsWithoutPositionAndImplausibleRangesAreDropped) {
  Sink sink;
  MissionDroneRole md({0, 4, 0.1f, 50.0f}, &sink);
  uwb::RangeResult failed = from_anchor(1, 2.0f);
  failed.status = uwb::RangeStatus::RxTimeout;
  failed.has_range = false;
  md.on_range(failed);
  md.on_range(from_anchor(1, 2.0f, false));
  md.on_range(from_anchor(1, 500.0f));
  uwb::RangeResult mine = from_anchor(1, 2.0f);
  mine.local_is_initiator = true;
  md.on_range(mine);
  EXPECT_TRUE(sink.got.empty());
  EXPECT_EQ(md.counters().failed_exchanges, 1u);
  EXPECT_EQ(md.counters().without_position, 1u);
  EXPECT_EQ(md.counters().implausible, 1u);
}

}  // namespace
}  // namespace landloc::swarm
