// SPDX-License-Identifier: MIT
#include "core/uwb/ranging/ds_twr.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/uwb/ranging/ss_twr.hpp"

namespace landloc::uwb {
namespace {

// Intervals of an exchange with true ToF `tof` (ticks of true time) and reply delays d1, d2,
// seen by clocks running at (1 + ea) and (1 + eb).
struct Exchange {
  uint32_t ra, db, rb, da;
};
Exchange make(double tof, double d1, double d2, double ea, double eb) {
  return {static_cast<uint32_t>(std::llround((2 * tof + d1) * (1 + ea))), static_cast<uint32_t>(std::llround(d1 * (1 + eb))),
          static_cast<uint32_t>(std::llround((2 * tof + d2) * (1 + eb))), static_cast<uint32_t>(std::llround(d2 * (1 + ea)))};
}

TEST(DsTwr, AsymmetricFormulaCancelsClockOffsets) {
  const double d = 850.0 * 65536;  // 850 uus
  for (double tof : {213.0, 1066.0, 2132.0}) {  // 1, 5, 10 m
    const Exchange x = make(tof, d, 1.3 * d, 20e-6, -20e-6);
    float est = 0;
    ASSERT_TRUE(ds_twr_tof_ticks(x.ra, x.db, x.rb, x.da, &est));
    EXPECT_NEAR(est, tof, 1.0);  // < 1 tick = 4.7 mm
  }
}

TEST(DsTwr, ExactOnLargeIntervals) {
  // 60 ms reply delays: the plain products would overflow 64 bits; the expansion does not.
  const double d = 60e-3 * 63.8976e9;
  const Exchange x = make(500.0, d, d, 5e-6, 3e-6);
  float est = 0;
  ASSERT_TRUE(ds_twr_tof_ticks(x.ra, x.db, x.rb, x.da, &est));
  EXPECT_NEAR(est, 500.0 * (1 + 4e-6), 1.0);
}

TEST(DsTwr, RejectsIntervalsOfDifferentExchanges) {
  float est = 0;
  EXPECT_FALSE(ds_twr_tof_ticks(4000000000u, 1000u, 1000u, 1000u, &est));
  EXPECT_FALSE(ds_twr_ratio_tof_ticks(1000u, 4000000000u, 1000u, 1000u, &est));
  EXPECT_FALSE(ds_twr_ratio_tof_ticks(1000u, 1000u, 1000u, 0u, &est));
  EXPECT_FALSE(ds_twr_tof_ticks(0, 0, 0, 0, &est));
}

TEST(DsTwr, RatioFormMatchesAsymmetricOnTheSameGeometry) {
  // Responder sends twice, 1.5 ms apart: Ra2/Db2 is the pure clock ratio.
  const double tof = 700.0, d = 312e-6 * 63.8976e9, d2 = 1.5e-3 * 63.8976e9, ea = 10e-6, eb = -7e-6;
  const auto ra = static_cast<uint32_t>(std::llround((2 * tof + d) * (1 + ea)));
  const auto db = static_cast<uint32_t>(std::llround(d * (1 + eb)));
  const auto ra2 = static_cast<uint32_t>(std::llround(d2 * (1 + ea)));
  const auto db2 = static_cast<uint32_t>(std::llround(d2 * (1 + eb)));
  float est = 0;
  ASSERT_TRUE(ds_twr_ratio_tof_ticks(ra, db, ra2, db2, &est));
  EXPECT_NEAR(est, tof * (1 + ea), 0.5);
}

TEST(SsTwr, ClockErrorBiasAndItsCorrection) {
  const double tof = 1066.0, d = 850.0 * 65536, ea = -20e-6, eb = 20e-6;
  const auto ra = static_cast<uint32_t>(std::llround((2 * tof + d) * (1 + ea)));
  const auto db = static_cast<uint32_t>(std::llround(d * (1 + eb)));
  float raw = 0, corrected = 0;
  ASSERT_TRUE(ss_twr_tof_ticks(ra, db, 0.0f, &raw));
  // Predicted error ½·T_reply·(e_A − e_B).
  EXPECT_NEAR(raw - tof, 0.5 * d * (ea - eb), 0.02 * std::abs(0.5 * d * (ea - eb)));
  const float offset_ppm = static_cast<float>(((1 + eb) / (1 + ea) - 1) * 1e6);
  ASSERT_TRUE(ss_twr_tof_ticks(ra, db, offset_ppm, &corrected));
  EXPECT_NEAR(corrected, tof * (1 + ea), 2.0);
}

}  // namespace
}  // namespace landloc::uwb
