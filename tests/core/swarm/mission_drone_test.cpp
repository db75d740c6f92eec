// SPDX-License-Identifier: MIT
#include "core/swarm/mission_drone.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include "core/estimation/ekf/estimator.hpp"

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


// Issue 15, item 4: positions that carry a version (a survey that keeps running while the ADs
// serve). A new version moves the position handed to the estimator at anchor_slew_mps, timed by
// the MD's device time between that anchor's ranges; an unversioned one is taken as it is.
namespace versioned {

uwb::RangeResult at(uint8_t id, const float p[3], uint64_t rx_ticks, bool versioned, uint8_t version, float range = 3.0f) {
  uwb::RangeResult r = from_anchor(id, range);
  for (int a = 0; a < 3; ++a) r.peer_position_m[a] = p[a];
  r.last_rx_ticks = rx_ticks;
  r.has_peer_version = versioned;
  r.peer_version = version;
  return r;
}

constexpr uint64_t kTicksPerSecond = 63'897'600'000ull;  // 499.2 MHz × 128 (DW1000 device time)

TEST(MissionDrone, ANewVersionSlewsTheAnchorPositionAndAnUnversionedOneIsTakenAsItIs) {
  Sink sink;
  MissionDroneConfig c{0, 4, 0.1f, 50.0f};
  c.anchor_slew_mps = 0.02f;
  MissionDroneRole md(c, &sink);
  const float a[3] = {-2.0f, 2.0f, 0.0f}, b[3] = {-1.9f, 2.0f, 0.0f};  // the new version: 10 cm along x
  uint64_t t = (1ull << 40) - kTicksPerSecond / 10;                     // the device clock wraps on the way
  md.on_range(at(1, a, t, true, 7));
  uint8_t v = 0;
  ASSERT_TRUE(md.anchor_version(1, &v));
  EXPECT_EQ(v, 7);
  float handed[3], last_x = a[0];
  for (int k = 1; k <= 150; ++k) {  // one range every 48 ms (paper §V-C round, 4 MDs), 7.2 s
    t = (t + kTicksPerSecond * 48 / 1000) & ((1ull << 40) - 1);
    md.on_range(at(1, b, t, true, 8));
    ASSERT_TRUE(md.anchor_position(1, handed));
    EXPECT_LE(handed[0] - last_x, 0.02f * 0.048f + 1e-5f) << k;  // never faster than the slew
    EXPECT_GE(handed[0], last_x) << k;
    last_x = handed[0];
    EXPECT_FLOAT_EQ(sink.got.back().anchor_m[0], handed[0]);  // what the estimator gets
    if (k == 50) {
      EXPECT_NEAR(handed[0], -2.0f + 0.02f * 50 * 0.048f, 1e-4f);  // 4.8 cm of the 10 after 2.4 s
    }
  }
  EXPECT_FLOAT_EQ(handed[0], b[0]);  // arrived (5 s at 2 cm/s) and stays
  EXPECT_EQ(md.counters().new_versions, 1u);
  float announced[3];
  ASSERT_TRUE(md.announced_position(1, announced));
  EXPECT_FLOAT_EQ(announced[0], b[0]);
  // Unversioned polls (the paper's systems): whatever they carry is used at once.
  md.on_range(at(2, a, t, false, 0));
  md.on_range(at(2, b, t + 1000, false, 0));
  ASSERT_TRUE(md.anchor_position(2, handed));
  EXPECT_FLOAT_EQ(handed[0], b[0]);
  EXPECT_FALSE(md.anchor_version(2, &v));
}

// The MD's estimate (hovering, core's EKF) when every anchor's announced position moves by a new
// version: the frame shifted by 30 cm and turned by 2° (a large correction; the serving survey's
// own updates move by about a millimetre, README "Self-surveying"). The ranges are what they
// were, so the consistent estimate moves the same way. With the slew it re-anchors without a
// step of more than 2 cm (issue 15, item 4) and arrives; taken at once, the same update steps.
struct Reanchor {
  float max_step_m = 0.0f;
  float final_error_m = 0.0f;  // from where the new frame puts the MD
};

Reanchor reanchor(float slew_mps) {
  const Eigen::Vector3f anchors[4] = {{-2, 2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, -2, 0}};  // the paper's landing layout
  const float yaw = 2.0f * 3.14159265f / 180.0f;
  const Eigen::Matrix3f R = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Eigen::Vector3f shift(0.24f, -0.18f, 0.0f), truth(0.7f, -0.4f, 0.8f);
  est::Estimator e;
  e.reset_known(truth, 0.0f, 0.01f);
  e.set_flying(true);  // hovering: the flying model's process noise, the gain an MD has in the air
  struct ToEkf final : AnchorRangeSink {
    est::Estimator* e = nullptr;
    uint32_t t_us = 0;
    void on_anchor_range(const est::RangeMeasurement& m) override { e->add_range(m, t_us); }
  } sink;
  sink.e = &e;
  MissionDroneConfig c{0, 4, 0.1f, 50.0f};
  c.anchor_slew_mps = slew_mps;
  MissionDroneRole md(c, &sink);
  est::ImuSample rest;
  rest.accel_mps2[2] = est::kGravityMps2;
  uint32_t rng = 12345;
  const auto noise = [&rng] {  // ±1 cm uniform, deterministic
    rng = rng * 1664525u + 1013904223u;
    return (static_cast<float>(rng >> 8) / 16777216.0f - 0.5f) * 0.02f;
  };
  Reanchor out;
  Eigen::Vector3f last = truth;
  for (uint32_t k = 0; k < 40000; ++k) {  // 40 s of 1 kHz IMU, a range every 12 ms (4 anchors per 48 ms)
    const uint32_t t = k * 1000;
    e.add_imu(rest, t);
    if (k % 12 == 0) {
      const int i = static_cast<int>(k / 12 % 4);
      const bool updated = k >= 10000;  // version 2 from 10 s on
      const Eigen::Vector3f announced = updated ? Eigen::Vector3f(R * anchors[i] + shift) : anchors[i];
      const float p[3] = {announced.x(), announced.y(), announced.z()};
      sink.t_us = t;
      md.on_range(at(static_cast<uint8_t>(i), p, static_cast<uint64_t>(k) * (kTicksPerSecond / 1000), true,
                     updated ? 2 : 1, (truth - anchors[i]).norm() + noise()));
    }
    const Eigen::Vector3f now = e.state().position;
    if (k > 10000) out.max_step_m = std::max(out.max_step_m, (now - last).head<2>().norm());
    last = now;
  }
  out.final_error_m = (e.state().position - (R * truth + shift)).head<2>().norm();
  return out;
}

TEST(MissionDrone, ANewVersionMovesTheEstimateWithoutAStepOfMoreThan2cm) {
  const Reanchor slewed = reanchor(0.02f);
  EXPECT_LE(slewed.max_step_m, 0.02f);
  EXPECT_LT(slewed.final_error_m, 0.02f);  // re-anchored onto the new frame
  const Reanchor at_once = reanchor(1e3f);
  EXPECT_GT(at_once.max_step_m, 0.02f);  // what the bound is there for
  std::printf("max step: slewed %.4f m, at once %.4f m; final error %.4f / %.4f m\n", slewed.max_step_m, at_once.max_step_m,
              slewed.final_error_m, at_once.final_error_m);
}

}  // namespace versioned

}  // namespace
}  // namespace landloc::swarm
