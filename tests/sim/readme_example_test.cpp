// SPDX-License-Identifier: MIT
// The USL example of README.md, compiled and checked, so the README cannot drift from the API.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/uwb/uwb_testbed.hpp"

namespace {

TEST(ReadmeExample, AnchorPollsMissionDroneComputes) {
  using namespace landloc;
  // --- as in README.md ---
  sim::UwbTestbed bed;                                   // default, data-derived channel; seed 1
  sim::UwbDevice& ad = bed.add(0, {-2, 2, 0.0}, +12.0);  // id, position (m), crystal offset (ppm)
  sim::UwbDevice& md = bed.add(7, {0.5, 0.3, 0.8}, -8.0);
  const float ad_position[3] = {-2.0f, 2.0f, 0.0f};
  ad.range_with(7, uwb::TwrMethod::DoubleSided3, ad_position);  // AD polls, MD computes
  bed.run_for(0.005);
  const uwb::RangeResult& r = md.results().back();  // r.range_m, r.peer_position_m, r.status
  // ---
  ASSERT_EQ(r.status, uwb::RangeStatus::Ok);
  EXPECT_TRUE(r.has_peer_position);
  const double truth = std::sqrt(2.5 * 2.5 + 1.7 * 1.7 + 0.8 * 0.8);
  EXPECT_NEAR(r.range_m, truth, 0.4);  // default channel: noise 6 cm, link bias σ 5 cm
}

}  // namespace
