// SPDX-License-Identifier: MIT
// PairAccumulator (issue 15): long per-pair averages, an outlier gated out, the σ handed to the
// survey, pairs with too few samples left unmeasured.
#include <cmath>

#include <gtest/gtest.h>

#include "core/estimation/mds/pair_accumulator.hpp"

namespace landloc::est {
namespace {

TEST(PairAccumulator, AveragesBothDirectionsAndGatesAnOutlier) {
  PairAccumulatorConfig c;
  c.anchors = 3;
  c.bias_prior_std_m = 0.02f;
  PairAccumulator p(c);
  for (int k = 0; k < 100; ++k) {
    const float d = 2.0f + ((k % 2) != 0 ? 0.05f : -0.05f);  // mean 2.0, sample std ≈ 0.05
    EXPECT_TRUE(k % 2 != 0 ? p.add(0, 1, d) : p.add(1, 0, d));
  }
  EXPECT_FALSE(p.add(0, 1, 3.0f));  // 1 m off a settled mean: an NLOS outlier
  EXPECT_EQ(p.dropped(), 1u);
  EXPECT_EQ(p.count(1, 0), 100u);
  for (int k = 0; k < 5; ++k) p.add(0, 2, 1.0f);  // below min_samples (10)
  PairSurvey s;
  p.to_survey(s);
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.distance_m[0][1], 2.0f, 1e-4f);
  EXPECT_FLOAT_EQ(s.distance_m[1][0], s.distance_m[0][1]);
  // √(0.05² / 100 + 0.02²) = 0.0206
  EXPECT_NEAR(s.std_m[0][1], std::sqrt(0.05f * 0.05f * 100.0f / 99.0f / 100.0f + 0.0004f), 1e-4f);
  EXPECT_EQ(s.std_m[0][2], 0.0f);  // not measured
  EXPECT_EQ(s.std_m[1][2], 0.0f);
  EXPECT_EQ(p.min_count(), 0u);    // pair 1-2 has none
  const bool among[3] = {true, true, false};
  EXPECT_EQ(p.min_count(among), 100u);
}

TEST(PairAccumulator, RefusesBadInput) {
  PairAccumulatorConfig c;
  c.anchors = 4;
  PairAccumulator p(c);
  EXPECT_FALSE(p.add(0, 0, 1.0f));
  EXPECT_FALSE(p.add(-1, 2, 1.0f));
  EXPECT_FALSE(p.add(1, 4, 1.0f));
  EXPECT_FALSE(p.add(1, 2, std::nanf("")));
  EXPECT_FALSE(p.add(1, 2, INFINITY));
  EXPECT_EQ(p.count(1, 2), 0u);
  p.add(1, 2, 1.0f);
  p.clear();
  EXPECT_EQ(p.count(1, 2), 0u);
}

}  // namespace
}  // namespace landloc::est
