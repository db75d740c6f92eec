// SPDX-License-Identifier: MIT
#include "sim/uwb/channel_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace landloc::sim {
namespace {

const Eigen::Vector3d kA(0, 0, 0), kB(3, 4, 0);  // 5 m apart

TEST(ChannelModel, LineOfSightTimeOfFlight) {
  ChannelParams p;
  p.rx_noise_sigma_m = p.link_bias_sigma_m = p.nlos_probability = p.packet_loss = 0.0;
  ChannelModel ch(p, 1);
  const ChannelSample s = ch.sample(1, 2, kA, kB, 0);
  ASSERT_TRUE(s.delivered);
  EXPECT_NEAR(s.propagation_s * 299702547.0, 5.0, 1e-12);
  EXPECT_LT(s.rx_power_dbm, -88.0f);
}

TEST(ChannelModel, StaticLinkBiasIsSymmetricSeededAndSpreadAsConfigured) {
  ChannelParams p;
  ChannelModel a(p, 5), b(p, 5), c(p, 6);
  EXPECT_EQ(a.link_bias_m(1, 2), a.link_bias_m(2, 1));
  EXPECT_EQ(a.link_bias_m(1, 2), b.link_bias_m(1, 2));
  EXPECT_NE(a.link_bias_m(1, 2), c.link_bias_m(1, 2));
  double s = 0, s2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double x = a.link_bias_m(static_cast<uint32_t>(i), 100000);
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, p.link_bias_mean_m, 0.004);
  EXPECT_NEAR(std::sqrt(s2 / n - (s / n) * (s / n)), p.link_bias_sigma_m, 0.004);
}

TEST(ChannelModel, NoiseLossAndNlosRates) {
  ChannelParams p;
  p.link_bias_sigma_m = 0.0;
  p.nlos_probability = 0.1;
  p.nlos_excess_mean_m = 0.3;
  p.packet_loss = 0.2;
  ChannelModel ch(p, 3);
  int delivered = 0, nlos = 0;
  double s = 0, s2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const ChannelSample smp = ch.sample(1, 2, kA, kB, from_seconds(i * 0.001));
    if (!smp.delivered) continue;
    ++delivered;
    if (smp.nlos) {
      ++nlos;
      EXPECT_LT(smp.first_path_power_dbm, smp.rx_power_dbm);
      continue;
    }
    s += smp.error_m;
    s2 += smp.error_m * smp.error_m;
  }
  const int los = delivered - nlos;
  EXPECT_NEAR(static_cast<double>(delivered) / n, 0.8, 0.01);
  EXPECT_NEAR(static_cast<double>(nlos) / delivered, 0.1, 0.01);
  EXPECT_NEAR(s / los, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(s2 / los), p.rx_noise_sigma_m, 0.003);
}

TEST(ChannelModel, NlosDelaysArePositive) {
  ChannelParams p;
  p.rx_noise_sigma_m = p.link_bias_sigma_m = p.packet_loss = 0.0;
  p.nlos_probability = 1.0;
  ChannelModel ch(p, 4);
  for (int i = 0; i < 1000; ++i) {
    const ChannelSample s = ch.sample(1, 2, kA, kB, from_seconds(i * 0.01));
    EXPECT_GT(s.error_m, 0.0);
  }
}

TEST(ChannelModel, NothingBeyondMaximumRange) {
  ChannelParams p;
  p.max_range_m = 4.0;
  ChannelModel ch(p, 1);
  EXPECT_FALSE(ch.sample(1, 2, kA, kB, 0).delivered);
}

}  // namespace
}  // namespace landloc::sim
