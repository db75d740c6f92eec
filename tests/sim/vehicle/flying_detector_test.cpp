// SPDX-License-Identifier: MIT
#include "sim/vehicle/flying_detector.hpp"

#include <gtest/gtest.h>

namespace landloc::sim {
namespace {

// supervisor.c's rule: not flying before any motor ran above idle; flying from the first step one
// does, and for 2 s after the last such step.
TEST(SimFlyingDetector, FlyingFromTheFirstThrustUntilTwoSecondsAfterTheLast) {
  FlyingDetector d;
  const MotorRpm off = {0, 0, 0, 0}, one = {0, 0, 1200, 0};
  double t = 0;
  for (; t < 1.0; t += 0.01) EXPECT_FALSE(d.update(off, t)) << t;
  EXPECT_TRUE(d.update(one, t));  // a single motor over idle is enough
  const double last = t;
  for (t += 0.01; t < last + 1.99; t += 0.01) EXPECT_TRUE(d.update(off, t)) << t - last;
  EXPECT_FALSE(d.update(off, last + 2.0));
  EXPECT_FALSE(d.update(off, last + 5.0));
  EXPECT_TRUE(d.update(one, last + 5.01));
}

TEST(SimFlyingDetector, AnIdleCommandIsNotFlying) {
  FlyingDetectorParams p;
  p.idle_rpm = 4000.0;  // a brushless build's idle thrust
  FlyingDetector d(p);
  EXPECT_FALSE(d.update({4000, 4000, 4000, 4000}, 0.0));
  EXPECT_TRUE(d.update({4001, 4000, 4000, 4000}, 0.01));
}

}  // namespace
}  // namespace landloc::sim
