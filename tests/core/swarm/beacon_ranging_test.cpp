// SPDX-License-Identifier: MIT
#include "core/swarm/beacon/beacon_ranging.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/uwb/device_time.hpp"

namespace landloc::swarm {
namespace {

// A DW1000 clock: 40-bit ticks of a crystal `ppm` off, starting at `start`.
struct Clock {
  double ppm = 0.0;
  uint64_t start = 0;
  uint64_t ticks(double t_s) const {
    const double n = t_s * uwb::kTickRateHz * (1.0 + ppm * 1e-6);
    return uwb::wrap40(start + static_cast<uint64_t>(std::llround(n)));
  }
};

struct Ad {
  Ad(uint8_t id_, Clock clock_) : id(id_), clock(clock_), ranger(BeaconRangerConfig{id_}) {}
  uint8_t id;
  Clock clock;
  BeaconRanger ranger;
  uint8_t seq = 0;
  std::vector<BeaconRange> ranges;
};

// Two ADs `distance_m` apart exchanging beacons; `noise_m` is the σ of each RX timestamp.
struct Pair {
  Pair(double distance_m, Clock ca, Clock cb, double noise_m = 0.0)
      : a(0, ca), b(1, cb), tof_s(distance_m / uwb::kSpeedOfLightAirMps), noise_ticks(noise_m / uwb::kSpeedOfLightAirMps * uwb::kTickRateHz) {}
  Ad a, b;
  double tof_s;
  double noise_ticks;
  std::mt19937_64 rng{7};

  uint64_t rx_at(const Ad& to, double t_s) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double noise = noise_ticks > 0.0 ? noise_ticks * n(rng) : 0.0;
    return uwb::add40(to.clock.ticks(t_s), static_cast<int64_t>(std::llround(noise)));
  }
  // `from` beacons at true time t; `to` hears it unless `lost`.
  void beacon(Ad& from, Ad& to, double t_s, bool lost = false) {
    Beacon bc;
    from.ranger.prepare(from.seq++, from.clock.ticks(t_s), &bc);
    if (lost) return;
    BeaconRange r;
    if (to.ranger.on_beacon(from.id, bc, rx_at(to, t_s + tof_s), &r)) to.ranges.push_back(r);
  }
  // One 10 ms cycle: A in slot 0, B 0.5 ms later.
  void cycle(int k, bool lose_a = false, bool lose_b = false) {
    beacon(a, b, k * 10e-3, lose_a);
    beacon(b, a, k * 10e-3 + 0.5e-3, lose_b);
  }
};

constexpr double kDistance = 5.431;
// Both clocks cross the 40-bit wrap ≈ 0.3 s into the run.
const uint64_t kNearWrap = uwb::kDeviceTimeModulus - static_cast<uint64_t>(0.3 * uwb::kTickRateHz);

TEST(BeaconRanging, ThreeConsecutiveBeaconsGiveBothAdsTheTrueDistanceWith20ppmClocksThroughTheWrap) {
  for (const auto& ppm : {std::pair{20.0, -20.0}, std::pair{20.0, 20.0}, std::pair{-20.0, -20.0}}) {
    Pair p(kDistance, Clock{ppm.first, kNearWrap}, Clock{ppm.second, kNearWrap + 123456789});
    for (int k = 0; k < 60; ++k) p.cycle(k);
    // B closes (a_k, b_k, a_k+1) from the second cycle on, A (b_k, a_k+1, b_k+1) likewise.
    EXPECT_EQ(p.b.ranges.size(), 59u);
    EXPECT_EQ(p.a.ranges.size(), 59u);
    for (const Ad* ad : {&p.a, &p.b}) {
      for (const BeaconRange& r : ad->ranges) {
        // ±0.5 tick rounding of four timestamps: a few mm; the clock error itself is < 1 µm.
        EXPECT_NEAR(r.distance_m, kDistance, 0.005) << "ppm " << ppm.first << "/" << ppm.second;
        EXPECT_EQ(r.peer_id, ad == &p.a ? 1 : 0);
      }
    }
  }
}

TEST(BeaconRanging, NoiseIsThatOfDsTwr) {
  // σ = 10 cm per timestamp: ToF ≈ (2·n_b1 + n_a1 + n_a2)/4 in B's range, σ ≈ 0.61 · 10 cm.
  Pair p(kDistance, Clock{12.0, kNearWrap}, Clock{-17.0, 99}, 0.10);
  for (int k = 0; k < 400; ++k) p.cycle(k);
  double sum = 0.0, sq = 0.0;
  for (const BeaconRange& r : p.b.ranges) {
    sum += r.distance_m - kDistance;
    sq += (r.distance_m - kDistance) * (r.distance_m - kDistance);
  }
  const double n = static_cast<double>(p.b.ranges.size());
  ASSERT_GT(n, 390.0);
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.015);
  EXPECT_GT(sd, 0.045);
  EXPECT_LT(sd, 0.075);
}

TEST(BeaconRanging, ALostBeaconCostsRangesButNeverGivesAWrongOne) {
  Pair p(kDistance, Clock{20.0, kNearWrap}, Clock{-20.0, 5});
  for (int k = 0; k < 40; ++k) {
    const bool lose_a = k == 10 || k == 20 || k == 21;  // A's beacon lost at B (twice in a row once)
    const bool lose_b = k == 15 || (k >= 30 && k <= 32);  // B's lost at A, three in a row
    p.cycle(k, lose_a, lose_b);
  }
  for (const Ad* ad : {&p.a, &p.b}) {
    for (const BeaconRange& r : ad->ranges) EXPECT_NEAR(r.distance_m, kDistance, 0.005);
  }
  // B loses a final when A's beacon is lost (3) and an exchange when its own response was lost
  // at A (4 losses: A's next beacon names an older b, which B still holds, so B still ranges).
  EXPECT_EQ(p.b.ranges.size(), 39u - 3u);
  EXPECT_GE(p.a.ranges.size(), 39u - 4u - 3u);
  // The exchanges spanning a loss are longer; they are still true exchanges.
  uint32_t longest = 0;
  for (const BeaconRange& r : p.b.ranges) longest = std::max(longest, r.exchange_ticks);
  EXPECT_GT(longest, static_cast<uint32_t>(25e-3 * uwb::kTickRateHz));
}

TEST(BeaconRanging, ALateBeaconStillGivesTheTrueDistance) {
  Pair p(kDistance, Clock{20.0, kNearWrap}, Clock{-20.0, 5});
  for (int k = 0; k < 30; ++k) {
    // A's beacon of cycle 10 is 3 ms late, that of cycle 20 comes after B's (9.9 ms late).
    const double late = k == 10 ? 3e-3 : (k == 20 ? 9.9e-3 : 0.0);
    if (k == 20) p.beacon(p.b, p.a, k * 10e-3 + 0.5e-3);  // B's beacon comes first this cycle
    p.beacon(p.a, p.b, k * 10e-3 + late);
    if (k != 20) p.beacon(p.b, p.a, k * 10e-3 + 0.5e-3);
  }
  for (const Ad* ad : {&p.a, &p.b}) {
    ASSERT_GE(ad->ranges.size(), 26u);
    for (const BeaconRange& r : ad->ranges) EXPECT_NEAR(r.distance_m, kDistance, 0.005);
  }
}

TEST(BeaconRanging, AStaleOrInconsistentEntryIsRejected) {
  Pair p(kDistance, Clock{0.0, 1000}, Clock{0.0, 2000});
  for (int k = 0; k < 5; ++k) p.cycle(k);
  const size_t before = p.b.ranges.size();
  // A beacon from A naming B's last beacon with an RX time before the poll it answers.
  Beacon forged;
  p.a.ranger.prepare(p.a.seq++, p.a.clock.ticks(50e-3), &forged);
  ASSERT_EQ(forged.entry_count, 1u);
  forged.entries[0].rx_timestamp = uwb::add40(forged.entries[0].rx_timestamp, -static_cast<int64_t>(20e-3 * uwb::kTickRateHz));
  BeaconRange r;
  EXPECT_FALSE(p.b.ranger.on_beacon(0, forged, p.b.clock.ticks(50e-3 + p.tof_s), &r));
  EXPECT_EQ(p.b.ranges.size(), before);
  EXPECT_EQ(p.b.ranger.counters().rejected, 1u);
  // A beacon naming a sequence number B never sent (or has forgotten) closes nothing.
  forged.entries[0].peer_seq = static_cast<uint8_t>(forged.entries[0].peer_seq + 100);
  EXPECT_FALSE(p.b.ranger.on_beacon(0, forged, p.b.clock.ticks(50e-3 + p.tof_s), &r));
  EXPECT_GE(p.b.ranger.counters().no_triple, 2u);
}

TEST(BeaconRanging, SequenceNumbersWrapAndAPauseLongerThanTheIntervalLimitGivesNoRange) {
  Pair p(kDistance, Clock{20.0, kNearWrap}, Clock{-20.0, 5});
  for (int k = 0; k < 300; ++k) p.cycle(k);  // seq wraps after 256
  EXPECT_EQ(p.b.ranges.size(), 299u);
  // B falls silent for 100 ms (> 2^32 ticks ≈ 67 ms): A stops naming it, B's old exchange expires.
  const size_t a_before = p.a.ranges.size(), b_before = p.b.ranges.size();
  for (int k = 300; k < 310; ++k) p.beacon(p.a, p.b, k * 10e-3);
  for (int k = 310; k < 320; ++k) p.cycle(k);
  for (const Ad* ad : {&p.a, &p.b}) {
    for (const BeaconRange& r : ad->ranges) EXPECT_NEAR(r.distance_m, kDistance, 0.005);
  }
  EXPECT_GE(p.b.ranges.size(), b_before + 9u);
  EXPECT_GE(p.a.ranges.size(), a_before + 8u);
}

}  // namespace
}  // namespace landloc::swarm
