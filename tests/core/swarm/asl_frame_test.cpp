// SPDX-License-Identifier: MIT
// The ASL → flying-frame hand-over (core/swarm/asl/asl_frame): the paper's take-off layout with
// AD0 leading (identity turn), after a succession (AD1 leads: the frame turns onto AD1 → AD2),
// the EKF reset values, the serving swarm after a succession and the refused layouts.
#include "core/swarm/asl/asl_frame.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace landloc::swarm {
namespace {

AslTakeoffLayout paper_layout() {  // sim/paper_layout.hpp kAdTakeoffs
  AslTakeoffLayout l;
  l.anchors = 4;
  const float xy[4][2] = {{-1, 0}, {1, 0}, {0, 1}, {0, -1}};
  for (int i = 0; i < 4; ++i) {
    l.xy_m[i][0] = xy[i][0];
    l.xy_m[i][1] = xy[i][1];
  }
  return l;
}

// The MDS gauge of the true layout for leader L (origin at AD_L, AD_{L+1} on +x, AD_{L+2} at y > 0).
void gauge(const AslTakeoffLayout& l, int lead, int i, float out[2]) {
  const float dx = l.xy_m[lead + 1][0] - l.xy_m[lead][0], dy = l.xy_m[lead + 1][1] - l.xy_m[lead][1];
  const float n = std::sqrt(dx * dx + dy * dy), c = dx / n, s = dy / n;
  const float px = l.xy_m[i][0] - l.xy_m[lead][0], py = l.xy_m[i][1] - l.xy_m[lead][1];
  out[0] = c * px + s * py;
  out[1] = -s * px + c * py;
  // The gauge's reflection: AD_{L+2} at y > 0.
  const float qx = l.xy_m[lead + 2][0] - l.xy_m[lead][0], qy = l.xy_m[lead + 2][1] - l.xy_m[lead][1];
  if (-s * qx + c * qy < 0.0f) out[1] = -out[1];
}

TEST(AslFrameTest, WithAd0LeadingTheAslFrameIsTheLayoutShiftedOntoAd0) {
  const AslTakeoffLayout l = paper_layout();
  AslFrame f;
  ASSERT_TRUE(f.set(l, 0));
  for (int i = 0; i < 4; ++i) {
    float a[2], p[2];
    gauge(l, 0, i, a);
    f.to_flying(a, p);
    EXPECT_NEAR(p[0], l.xy_m[i][0], 1e-6f) << "AD" << i;
    EXPECT_NEAR(p[1], l.xy_m[i][1], 1e-6f) << "AD" << i;
  }
}

TEST(AslFrameTest, AfterASuccessionTheFrameTurnsOntoTheNewLeadersAxis) {
  const AslTakeoffLayout l = paper_layout();
  AslFrame f;
  ASSERT_TRUE(f.set(l, 1));
  for (int i = 1; i < 4; ++i) {
    float a[2], p[2];
    gauge(l, 1, i, a);
    f.to_flying(a, p);
    EXPECT_NEAR(p[0], l.xy_m[i][0], 1e-6f) << "AD" << i;
    EXPECT_NEAR(p[1], l.xy_m[i][1], 1e-6f) << "AD" << i;
  }
}

TEST(AslFrameTest, TheEkfResetKeepsHeightAndHeadingWithAFewCmSigma) {
  AslFrame f;
  ASSERT_TRUE(f.set(paper_layout(), 0));
  const float asl[2] = {2.0f, 0.0f};  // AD1 in the gauge
  const AslEkfReset r = f.ekf_reset(asl, 0.47f, 0.3f);
  EXPECT_FLOAT_EQ(r.position_m[0], 1.0f);
  EXPECT_FLOAT_EQ(r.position_m[1], 0.0f);
  EXPECT_FLOAT_EQ(r.position_m[2], 0.47f);
  EXPECT_FLOAT_EQ(r.yaw_rad, 0.3f);
  EXPECT_FLOAT_EQ(r.position_std_m, kAslResetStdM);
}

TEST(AslFrameTest, LayoutsThatFixNoFrameAreRefused) {
  AslTakeoffLayout l = paper_layout();
  AslFrame f;
  EXPECT_FALSE(f.set(l, 3));  // no AD4 to point +x at
  EXPECT_FALSE(f.valid());
  l.xy_m[1][0] = l.xy_m[0][0];
  l.xy_m[1][1] = l.xy_m[0][1];
  EXPECT_FALSE(f.set(l, 0));  // AD0 and AD1 put down on one spot
  l.xy_m[1][0] = NAN;
  EXPECT_FALSE(f.set(l, 0));
  l.anchors = kMaxAnchors + 1;
  EXPECT_FALSE(f.set(l, 0));
}

TEST(AslFrameTest, TheLowestLiveAdLeadsAndTheServingSwarmStartsAtIt) {
  bool alive[4] = {true, true, true, true};
  EXPECT_EQ(asl_expected_leader(alive, 4), 0);
  alive[0] = false;
  EXPECT_EQ(asl_expected_leader(alive, 4), 1);
  alive[1] = false;
  EXPECT_EQ(asl_expected_leader(alive, 4), 2);
  bool none[2] = {false, false};
  EXPECT_EQ(asl_expected_leader(none, 2), 2);
  const AslServingSlot s = asl_serving_slot(3, 1, 4, 0);
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.anchors, 3);
  EXPECT_EQ(s.first_ad_id, 1);
  const AslServingSlot t = asl_serving_slot(2, 0, 4, 5);
  EXPECT_EQ(t.index, 2);
  EXPECT_EQ(t.anchors, 4);
  EXPECT_EQ(t.first_ad_id, 5);
}

}  // namespace
}  // namespace landloc::swarm
