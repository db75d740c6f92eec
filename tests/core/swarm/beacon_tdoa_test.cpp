// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_tdoa.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "core/swarm/beacon/beacon_ranging.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace landloc::swarm {
namespace {

struct Clock {
  double ppm = 0.0;
  uint64_t start = 0;
  uint64_t ticks(double t_s) const {
    return uwb::wrap40(start + static_cast<uint64_t>(std::llround(t_s * uwb::kTickRateHz * (1.0 + ppm * 1e-6))));
  }
};

double tof_s(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() / uwb::kSpeedOfLightAirMps; }

// Four ADs at the paper's landing points beaconing every 10 ms in 0.5 ms slots, one listening MD.
struct World {
  std::vector<Eigen::Vector3d> ad_pos = {{-2, 2, 0.03}, {2, -2, 0.03}, {2, 2, 0.03}, {-2, -2, 0.03}};
  std::vector<Clock> ad_clock = {{20, uwb::kDeviceTimeModulus - 40000000000ull}, {-20, 17}, {13, 123456789012ull}, {-7, 9}};
  std::vector<BeaconRanger> rangers;
  std::vector<uint8_t> seq = std::vector<uint8_t>(4, 0);
  Clock md_clock{-20.0, uwb::kDeviceTimeModulus - 20000000000ull};  // wraps ≈ 0.3 s in
  double noise_m = 0.0;
  std::mt19937_64 rng{3};
  World() {
    for (uint8_t i = 0; i < 4; ++i) rangers.emplace_back(BeaconRangerConfig{i});
  }
  uint64_t noisy(uint64_t t) {
    if (noise_m <= 0.0) return t;
    std::normal_distribution<double> n(0.0, noise_m / uwb::kSpeedOfLightAirMps * uwb::kTickRateHz);
    return uwb::add40(t, std::llround(n(rng)));
  }
  // AD i beacons at true time t; every other AD and the MD (at md) hear it.
  void beacon(int i, double t, const Eigen::Vector3d& md, BeaconTdoa& tdoa, std::vector<est::TdoaMeasurement>& out,
              bool md_hears = true) {
    Beacon b;
    const float p[3] = {static_cast<float>(ad_pos[i].x()), static_cast<float>(ad_pos[i].y()), static_cast<float>(ad_pos[i].z())};
    uwb::position_to_mm(p, b.position_mm);
    rangers[i].prepare(seq[i]++, ad_clock[i].ticks(t), &b);
    for (int j = 0; j < 4; ++j) {
      if (j != i) rangers[j].on_beacon(static_cast<uint8_t>(i), b, noisy(ad_clock[j].ticks(t + tof_s(ad_pos[i], ad_pos[j]))), nullptr);
    }
    est::TdoaMeasurement m;
    if (md_hears && tdoa.on_beacon(static_cast<uint8_t>(i), b, noisy(md_clock.ticks(t + tof_s(ad_pos[i], md))), &m)) out.push_back(m);
  }
  double true_diff(const est::TdoaMeasurement& m, const Eigen::Vector3d& md) const {
    return (md - ad_pos[m.id1]).norm() - (md - ad_pos[m.id0]).norm();
  }
};

TEST(BeaconTdoa, EqualsTheTrueDistanceDifferenceWith20ppmClocksThroughTheWrap) {
  World w;
  BeaconTdoa tdoa(BeaconTdoaConfig{});
  std::vector<est::TdoaMeasurement> out;
  const Eigen::Vector3d md(0.7, -1.1, 0.8);
  for (int k = 0; k < 60; ++k) {
    for (int i = 0; i < 4; ++i) w.beacon(i, k * 10e-3 + i * 0.5e-3, md, tdoa, out);
  }
  // From the second cycle each beacon gives one TDoA (the first needs the ratio and the entries).
  EXPECT_GE(out.size(), 4u * 58u);
  bool pairs[4][4] = {};
  for (const auto& m : out) {
    // Anchor positions travel as mm: ≤ 0.9 mm of error per coordinate, plus tick rounding.
    EXPECT_NEAR(m.distance_diff_m, w.true_diff(m, md), 0.01) << int(m.id0) << "→" << int(m.id1);
    EXPECT_NEAR(m.anchor1_m[0], w.ad_pos[m.id1].x(), 1e-3);
    pairs[m.id0][m.id1] = true;
  }
  // The reference rotates: every AD is used against more than one other.
  for (int b = 0; b < 4; ++b) {
    int refs = 0;
    for (int a = 0; a < 4; ++a) refs += pairs[a][b];
    EXPECT_GE(refs, 2) << "AD" << b;
  }
  float ppm = 0.0f;
  ASSERT_TRUE(tdoa.clock_ratio_ppm(1, &ppm));
  EXPECT_NEAR(ppm, 0.0f, 0.05f);  // AD1 and the MD both run 20 ppm slow
  ASSERT_TRUE(tdoa.clock_ratio_ppm(0, &ppm));
  EXPECT_NEAR(ppm, ((1.0 - 20e-6) / (1.0 + 20e-6) - 1.0) * 1e6, 0.05);
}

TEST(BeaconTdoa, NoiseIsThatOfThreeTimestamps) {
  World w;
  w.noise_m = 0.10;
  BeaconTdoa tdoa(BeaconTdoaConfig{});
  std::vector<est::TdoaMeasurement> out;
  const Eigen::Vector3d md(-0.4, 1.3, 0.8);
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < 4; ++i) w.beacon(i, k * 10e-3 + i * 0.5e-3, md, tdoa, out);
  }
  double sum = 0.0, sq = 0.0;
  for (const auto& m : out) {
    const double e = m.distance_diff_m - w.true_diff(m, md);
    sum += e;
    sq += e * e;
  }
  const double n = static_cast<double>(out.size());
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  // Rx_M(b), Rx_M(a), Rx_B(a): √3 · 10 cm ≈ 17 cm, plus what the smoothed clock ratio adds.
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_GT(sd, 0.14);
  EXPECT_LT(sd, 0.25);
}

TEST(BeaconTdoa, AMissedBeaconGivesFewerTdoasNeverWrongOnes) {
  World w;
  BeaconTdoa tdoa(BeaconTdoaConfig{});
  std::vector<est::TdoaMeasurement> out;
  const Eigen::Vector3d md(0.2, 0.2, 0.5);
  for (int k = 0; k < 40; ++k) {
    for (int i = 0; i < 4; ++i) {
      const bool hears = !((k % 7 == 3 && i == 2) || (k >= 20 && k < 23 && i == 0));
      w.beacon(i, k * 10e-3 + i * 0.5e-3, md, tdoa, out, hears);
    }
  }
  EXPECT_GT(out.size(), 120u);
  for (const auto& m : out) EXPECT_NEAR(m.distance_diff_m, w.true_diff(m, md), 0.01);
  EXPECT_GT(tdoa.counters().no_reference, 0u);
}

TEST(BeaconTdoa, BeaconsOfOtherIdsAreIgnored) {
  BeaconTdoa tdoa(BeaconTdoaConfig{});
  Beacon b;
  est::TdoaMeasurement m;
  EXPECT_FALSE(tdoa.on_beacon(4, b, 1000, &m));  // ids 0..3 only
  EXPECT_FALSE(tdoa.on_beacon(200, b, 1000, &m));
  EXPECT_EQ(tdoa.counters().beacons, 0u);
}

}  // namespace
}  // namespace landloc::swarm
