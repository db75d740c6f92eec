// SPDX-License-Identifier: MIT
// Whole TWR exchanges between simulated devices: core's initiator and responder state machines
// over SimRadio, with crystal offsets, collisions, late replies and seeded channel noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/uwb/device_time.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

using uwb::RangeResult;
using uwb::RangeStatus;
using uwb::TwrMethod;

std::vector<RangeResult> with_range(const std::vector<RangeResult>& rs) {
  std::vector<RangeResult> out;
  for (const auto& r : rs) {
    if (r.has_range) out.push_back(r);
  }
  return out;
}

// One exchange after another, 5 ms apart; returns the ranges the side that gets them reported.
std::vector<float> range_repeatedly(UwbTestbed& bed, UwbDevice& a, UwbDevice& b, TwrMethod m, int n) {
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(a.range_with(b.id(), m).status, RangeStatus::Ok);
    bed.run_for(0.005);
  }
  std::vector<float> out;
  UwbDevice& holder = m == TwrMethod::SingleSided ? a : b;
  for (const auto& r : with_range(holder.results())) out.push_back(r.range_m);
  return out;
}

double mean(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

TEST(TwrExchange, DsTwrBiasBelow1cmFrom1To10mWithPlusMinus20ppm) {
  for (int d = 1; d <= 10; ++d) {
    for (TwrMethod m : {TwrMethod::DoubleSided3, TwrMethod::DoubleSided4}) {
      UwbTestbed bed(ideal_channel(), 11);
      UwbDevice& a = bed.add(1, {0, 0, 0.8}, +20.0);
      UwbDevice& b = bed.add(2, {static_cast<double>(d), 0, 0.8}, -20.0);
      const auto ranges = range_repeatedly(bed, a, b, m, 20);
      ASSERT_EQ(ranges.size(), 20u) << d << " m";
      EXPECT_LT(std::abs(mean(ranges) - d), 0.01) << d << " m, method " << int(m);
    }
  }
}

TEST(TwrExchange, DsTwrBiasBelow1cmUnderDefaultNoise) {
  ChannelParams p;  // the data-derived defaults ...
  p.link_bias_sigma_m = 0.0;  // ... without the static per-link bias, which is a bias by design
  p.nlos_probability = 0.0;   // and without the (positive) NLOS outliers
  UwbTestbed bed(p, 12);
  UwbDevice& a = bed.add(1, {0, 0, 0}, +20.0);
  UwbDevice& b = bed.add(2, {5, 0, 0}, -20.0);
  const auto ranges = range_repeatedly(bed, a, b, TwrMethod::DoubleSided3, 1000);
  ASSERT_GT(ranges.size(), 950u);  // 1 % loss per frame
  EXPECT_LT(std::abs(mean(ranges) - 5.0), 0.01);
  double s2 = 0;
  for (float r : ranges) s2 += (r - 5.0) * (r - 5.0);
  // σ_range = 0.61 · σ_rx = 0.060 m (ChannelParams), within sampling error.
  EXPECT_NEAR(std::sqrt(s2 / static_cast<double>(ranges.size())), 0.060, 0.005);
}

TEST(TwrExchange, UncorrectedSsTwrShowsHalfReplyTimesClockError) {
  const double ea = -20e-6, eb = +20e-6;
  uwb::TwrConfig twr;
  twr.ss_clock_correction = false;
  for (double d : {1.0, 5.0, 10.0}) {
    UwbTestbed bed(ideal_channel(), 13);
    UwbDeviceConfig ca, cb;
    ca.id = 1;
    ca.radio.crystal_ppm = ea * 1e6;
    ca.twr = twr;
    cb.id = 2;
    cb.radio.crystal_ppm = eb * 1e6;
    cb.position = {d, 0, 0};
    cb.twr = twr;
    UwbDevice& a = bed.add(ca);
    UwbDevice& b = bed.add(cb);
    const auto ranges = range_repeatedly(bed, a, b, TwrMethod::SingleSided, 10);
    ASSERT_EQ(ranges.size(), 10u);
    // REFERENCE.md §3: ToF error ≈ ½·T_reply·(e_A − e_B), T_reply = 850 uus.
    const double t_reply = 850.0 * 65536 / uwb::kTickRateHz;
    const double predicted = 0.5 * t_reply * (ea - eb) * uwb::kSpeedOfLightAirMps;  // ≈ −5.2 m
    const double error = mean(ranges) - d;
    EXPECT_NEAR(error, predicted, 0.1 * std::abs(predicted)) << d << " m";
    EXPECT_LT(error, -4.0);
  }
}

TEST(TwrExchange, CorrectedSsTwrRemovesTheClockError) {
  UwbTestbed bed(ideal_channel(), 14);
  UwbDevice& a = bed.add(1, {0, 0, 0}, -20.0);
  UwbDevice& b = bed.add(2, {4, 0, 0}, +20.0);
  const auto ranges = range_repeatedly(bed, a, b, TwrMethod::SingleSided, 50);
  ASSERT_EQ(ranges.size(), 50u);
  EXPECT_LT(std::abs(mean(ranges) - 4.0), 0.02);
}

TEST(TwrExchange, FourWayGivesBothSidesTheSameRangeAndThreeWayOnlyTheResponder) {
  UwbTestbed bed(ChannelParams{}, 15);
  UwbDevice& a = bed.add(1, {0, 0, 0}, 7.0);
  UwbDevice& b = bed.add(2, {3, 4, 0}, -11.0);
  ASSERT_EQ(a.range_with(2, TwrMethod::DoubleSided4).status, RangeStatus::Ok);
  bed.run_for(0.01);
  ASSERT_EQ(a.results().size(), 1u);
  ASSERT_EQ(b.results().size(), 1u);
  const RangeResult& ri = a.results()[0];
  const RangeResult& rr = b.results()[0];
  ASSERT_EQ(ri.status, RangeStatus::Ok);
  ASSERT_EQ(rr.status, RangeStatus::Ok);
  ASSERT_TRUE(ri.has_range && rr.has_range);
  EXPECT_EQ(ri.range_m, rr.range_m);  // bit for bit: the result frame carries the float
  EXPECT_TRUE(ri.local_is_initiator);
  EXPECT_FALSE(rr.local_is_initiator);
  EXPECT_EQ(rr.peer_id, 1);
  EXPECT_NEAR(ri.range_m, 5.0, 0.5);

  a.clear_records();
  b.clear_records();
  ASSERT_EQ(a.range_with(2, TwrMethod::DoubleSided3).status, RangeStatus::Ok);
  bed.run_for(0.01);
  ASSERT_EQ(a.results().size(), 1u);
  EXPECT_EQ(a.results()[0].status, RangeStatus::Ok);
  EXPECT_FALSE(a.results()[0].has_range);
  ASSERT_EQ(b.results().size(), 1u);
  EXPECT_TRUE(b.results()[0].has_range);
}

TEST(TwrExchange, PollCarriesTheInitiatorPosition) {
  UwbTestbed bed(ideal_channel(), 16);
  UwbDevice& a = bed.add(1, {-2, 2, 0.02});
  UwbDevice& b = bed.add(2, {1, 0, 0.8});
  const float pos[3] = {-2.0f, 2.0f, 0.02f};
  ASSERT_EQ(a.range_with(2, TwrMethod::DoubleSided3, pos).status, RangeStatus::Ok);
  bed.run_for(0.01);
  ASSERT_EQ(b.results().size(), 1u);
  const RangeResult& r = b.results()[0];
  ASSERT_TRUE(r.has_peer_position);
  EXPECT_FLOAT_EQ(r.peer_position_m[0], -2.0f);
  EXPECT_FLOAT_EQ(r.peer_position_m[1], 2.0f);
  EXPECT_FLOAT_EQ(r.peer_position_m[2], 0.02f);
  EXPECT_NEAR(r.range_m, std::sqrt(9.0 + 4.0 + 0.78 * 0.78), 0.01);
}

TEST(TwrExchange, TwoInitiatorsAtOnceCollideAndReportFailureNeverABogusRange) {
  UwbTestbed bed(ideal_channel(), 17);
  UwbDevice& a = bed.add(1, {0, 0, 0}, 5.0);
  UwbDevice& b = bed.add(2, {4, 0, 0}, -5.0);
  UwbDevice& c = bed.add(3, {0, 3, 0}, 12.0);
  // Exactly together: the polls overlap at b, nothing can be measured.
  a.range_with(2, TwrMethod::DoubleSided4);
  c.range_with(2, TwrMethod::DoubleSided4);
  bed.run_for(0.02);
  ASSERT_EQ(a.results().size(), 1u);
  ASSERT_EQ(c.results().size(), 1u);
  EXPECT_NE(a.results()[0].status, RangeStatus::Ok);
  EXPECT_NE(c.results()[0].status, RangeStatus::Ok);
  EXPECT_FALSE(a.results()[0].has_range);
  EXPECT_FALSE(c.results()[0].has_range);
  EXPECT_TRUE(with_range(b.results()).empty());
  EXPECT_GE(b.radio().counters().rx_collisions, 1u);

  // Then with every offset between 0 and 3 ms: some exchanges survive, none may be wrong.
  Rng offsets(99);
  int good = 0, failed = 0;
  for (int i = 0; i < 200; ++i) {
    a.clear_records();
    c.clear_records();
    b.clear_records();
    a.range_with(2, TwrMethod::DoubleSided4);
    bed.queue().schedule_in(from_seconds(offsets.uniform(0.0, 3e-3)), [&] { c.range_with(2, TwrMethod::DoubleSided4); });
    bed.run_for(0.02);
    for (const UwbDevice* dev : {&a, &c}) {
      for (const auto& r : dev->results()) {
        if (r.has_range) {
          ++good;
          const double truth = dev == &a ? 4.0 : 5.0;
          EXPECT_NEAR(r.range_m, truth, 0.02) << "bogus range in trial " << i;
        } else {
          ++failed;
        }
      }
    }
  }
  EXPECT_GT(good, 0);
  EXPECT_GT(failed, 0);
}

TEST(TwrExchange, AReplyScheduledTooLateIsReportedOnBothSides) {
  UwbTestbed bed(ideal_channel(), 18);
  UwbDeviceConfig cb;
  cb.id = 2;
  cb.position = {3, 0, 0};
  cb.twr.reply_delay_uus = 100;  // shorter than preamble (138 µs) + software latency
  UwbDevice& a = bed.add(1, {0, 0, 0});
  UwbDevice& b = bed.add(cb);
  ASSERT_EQ(a.range_with(2, TwrMethod::DoubleSided3).status, RangeStatus::Ok);
  bed.run_for(0.02);
  ASSERT_EQ(b.results().size(), 1u);
  EXPECT_EQ(b.results()[0].status, RangeStatus::TxLate);
  EXPECT_FALSE(b.results()[0].has_range);
  ASSERT_EQ(a.results().size(), 1u);
  EXPECT_EQ(a.results()[0].status, RangeStatus::RxTimeout);
  EXPECT_GE(b.radio().counters().tx_late, 1u);
  // Both are back to listening: the next exchange with a sane responder works.
  EXPECT_FALSE(a.initiator().busy());
  EXPECT_FALSE(b.responder().busy());
  EXPECT_EQ(a.node().role(), uwb::Role::Responder);
}

TEST(TwrExchange, BusyInitiatorRefusesASecondStart) {
  UwbTestbed bed(ideal_channel(), 19);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  bed.add(2, {2, 0, 0});
  EXPECT_EQ(a.range_with(2, TwrMethod::DoubleSided3).status, RangeStatus::Ok);
  EXPECT_EQ(a.node().role(), uwb::Role::Initiator);
  EXPECT_EQ(a.range_with(2, TwrMethod::DoubleSided3).status, RangeStatus::Busy);
  const float far[3] = {100.0f, 0.0f, 0.0f};
  bed.run_for(0.01);
  EXPECT_EQ(a.range_with(2, TwrMethod::DoubleSided3, far).status, RangeStatus::InvalidArgument);
  EXPECT_EQ(a.range_with(2, TwrMethod::DoubleSided3).status, RangeStatus::Ok);
}

TEST(TwrExchange, NoResponderMeansTimeout) {
  UwbTestbed bed(ideal_channel(), 20);
  UwbDevice& a = bed.add(1, {0, 0, 0});
  a.range_with(9, TwrMethod::SingleSided);
  bed.run_for(0.02);
  ASSERT_EQ(a.results().size(), 1u);
  EXPECT_EQ(a.results()[0].status, RangeStatus::RxTimeout);
}

TEST(TwrExchange, AntennaDelayErrorBiasesTheRange) {
  UwbTestbed bed(ideal_channel(), 21);
  UwbDeviceConfig cb;
  cb.id = 2;
  cb.position = {5, 0, 0};
  cb.radio.true_tx_antenna_delay_ticks = 16436 + 60;  // hardware 60 ticks slower than programmed
  cb.radio.true_rx_antenna_delay_ticks = 16436 + 60;
  UwbDevice& a = bed.add(1, {0, 0, 0});
  UwbDevice& b = bed.add(cb);
  const auto ranges = range_repeatedly(bed, a, b, TwrMethod::DoubleSided3, 10);
  ASSERT_EQ(ranges.size(), 10u);
  EXPECT_NEAR(mean(ranges) - 5.0, 60 * uwb::kMetresPerTickF, 0.005);  // +0.28 m
}

std::vector<uint32_t> range_bits(uint64_t seed) {
  UwbTestbed bed(ChannelParams{}, seed);
  UwbDevice& a = bed.add(1, {0, 0, 0}, 3.0);
  UwbDevice& b = bed.add(2, {2, 3, 1}, -8.0);
  UwbDevice& c = bed.add(3, {-1, 2, 0}, 1.0);
  std::vector<uint32_t> bits;
  for (int i = 0; i < 100; ++i) {
    a.range_with(i % 2 ? 2 : 3, TwrMethod::DoubleSided4);
    bed.run_for(0.004);
  }
  for (const auto* d : {&a, &b, &c}) {
    for (const auto& r : d->results()) {
      uint32_t u = 0;
      std::memcpy(&u, &r.range_m, 4);
      bits.push_back(u);
      bits.push_back(static_cast<uint32_t>(r.status));
    }
  }
  return bits;
}

TEST(TwrExchange, SameSeedSameRangesBitForBitDifferentSeedDifferentNoise) {
  const auto first = range_bits(42);
  EXPECT_GT(first.size(), 300u);
  EXPECT_EQ(first, range_bits(42));
  EXPECT_NE(first, range_bits(43));
}

TEST(TwrExchange, EachMethodFitsThePaper3msSlot) {
  for (TwrMethod m : {TwrMethod::SingleSided, TwrMethod::DoubleSided3, TwrMethod::DoubleSided4}) {
    UwbTestbed bed(ideal_channel(), 22);
    UwbDevice& a = bed.add(1, {0, 0, 0});
    UwbDevice& b = bed.add(2, {3, 0, 0});
    SimTime end = 0;
    UwbDevice& last = m == TwrMethod::DoubleSided3 ? b : a;  // the side that finishes last
    last.on_result = [&](const RangeResult&) { end = bed.queue().now(); };
    const SimTime start = bed.queue().now();
    a.range_with(2, m);
    bed.run_for(0.01);
    ASSERT_GT(end, start);
    EXPECT_LT(to_seconds(end - start), 3e-3) << "method " << int(m);
  }
}

}  // namespace
}  // namespace landloc::sim
