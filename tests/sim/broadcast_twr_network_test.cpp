// SPDX-License-Identifier: MIT
// Broadcast DS-TWR on the simulated air (core/swarm/broadcast_twr/ on sim/uwb/): MDs poll all
// ADs at once, each MD's next poll closing its previous round; ranges at the true distance with
// ±20 ppm clocks and across the 40-bit wrap; the rate of one round per MD and cycle; a missing
// response costs that AD's range only; with security the sealed schedule gives the same ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/swarm/broadcast_twr/broadcast_initiator.hpp"
#include "core/swarm/broadcast_twr/broadcast_responder.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

using swarm::BroadcastInitiatorRole;
using swarm::BroadcastResponderRole;

struct RangeLog final : uwb::RangingObserver {
  std::vector<uwb::RangeResult> ranges;
  void on_range(const uwb::RangeResult& r) override { ranges.push_back(r); }
};

const std::vector<Eigen::Vector3d> kAdPositions = {{-2, 2, 0.03}, {2, -2, 0.03}, {2, 2, 0.03}, {-2, -2, 0.03}};
const double kAdPpm[4] = {20.0, -20.0, 11.0, -6.0};
constexpr uint8_t kFirstMd = 10;

struct Net {
  // `wrap_soon`: every clock starts 0.3 s before the 40-bit counter wraps (17.2 s period).
  // `sealed`: every device authenticates (the sealed schedule, sealed polls and responses).
  Net(const ChannelParams& channel, int mds, bool wrap_soon = false, uint64_t seed = 1, bool sealed = false) : bed(channel, seed) {
    swarm::BroadcastSchedule s;
    s.anchors = 4;
    s.mission_drones = static_cast<uint8_t>(mds);
    if (sealed) s = swarm::sealed_broadcast_schedule(s);
    schedule = s;
    static const uint8_t kKey[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    const auto device = [&](uint8_t id, const Eigen::Vector3d& p, double ppm) -> UwbDevice& {
      UwbDeviceConfig c;
      c.id = id;
      c.position = p;
      c.radio.crystal_ppm = ppm;
      c.radio.clock_start_ticks = wrap_soon ? uwb::kDeviceTimeModulus - uwb::seconds_to_ticks(0.3) + id * 1000003u
                                            : hash_keys(seed, {0xC10C, id}) & uwb::kDeviceTimeMask;
      UwbDevice& d = bed.add(c);
      if (sealed) d.enable_security(kKey, 1);
      return d;
    };
    for (uint8_t i = 0; i < 4; ++i) {
      UwbDevice& d = device(i, kAdPositions[i], kAdPpm[i]);
      swarm::BroadcastResponderConfig c;
      c.index = i;
      c.first_md_id = kFirstMd;
      c.schedule = s;
      ads_roles.push_back(std::make_unique<BroadcastResponderRole>(c));
      const float p[3] = {static_cast<float>(kAdPositions[i].x()), static_cast<float>(kAdPositions[i].y()), 0.03f};
      ads_roles.back()->set_position(p);
      ads_roles.back()->set_auth(d.auth());
      d.set_handler(ads_roles.back().get());
      ads.push_back(&d);
    }
    for (int j = 0; j < mds; ++j) {
      const Eigen::Vector3d p(-1.5 + 3.0 * (j % 5) / 4.0, -1.0 + 0.5 * (j / 5), 0.8);
      UwbDevice& d = device(static_cast<uint8_t>(kFirstMd + j), p, j % 2 ? 20.0 : -20.0);
      swarm::BroadcastInitiatorConfig c;
      c.index = static_cast<uint8_t>(j);
      c.first_md_id = kFirstMd;
      c.schedule = s;
      md_roles.push_back(std::make_unique<BroadcastInitiatorRole>(c));
      logs.push_back(std::make_unique<RangeLog>());
      md_roles.back()->set_observer(logs.back().get());
      md_roles.back()->set_auth(d.auth());
      d.set_handler(md_roles.back().get());
      md_pos.push_back(p);
      mds_dev.push_back(&d);
    }
  }
  void start() {
    for (size_t i = 0; i < ads.size(); ++i) ads[i]->arm_timeout(ads_roles[i]->start(ads[i]->radio()));
    for (size_t j = 0; j < mds_dev.size(); ++j) mds_dev[j]->arm_timeout(md_roles[j]->start(mds_dev[j]->radio()));
  }
  double truth(int j, uint8_t ad) const { return (md_pos[j] - kAdPositions[ad]).norm(); }

  UwbTestbed bed;
  swarm::BroadcastSchedule schedule;
  std::vector<UwbDevice*> ads, mds_dev;
  std::vector<std::unique_ptr<BroadcastResponderRole>> ads_roles;
  std::vector<std::unique_ptr<BroadcastInitiatorRole>> md_roles;
  std::vector<std::unique_ptr<RangeLog>> logs;
  std::vector<Eigen::Vector3d> md_pos;
};

TEST(BroadcastTwrNetwork, EightMdsRangeWithEveryAdAtTheTrueDistance) {
  Net net(ideal_channel(), 8);
  net.start();
  net.bed.run_for(0.2);  // one listening cycle, then in step
  std::vector<size_t> before;
  for (const auto& l : net.logs) before.push_back(l->ranges.size());
  net.bed.run_for(1.0);
  const swarm::BroadcastSchedule& s = swarm::BroadcastSchedule{};
  // 8 MDs × 1.71 ms rounds: 73.1 rounds/s, 4 ranges each (issue target ≥ 240 per MD).
  const double expected = 4.0 * 1e6 / (8.0 * s.round_us());
  for (size_t j = 0; j < net.logs.size(); ++j) {
    const auto n = static_cast<double>(net.logs[j]->ranges.size() - before[j]);
    EXPECT_GT(n, 0.97 * expected) << "MD" << j;
    for (const auto& r : net.logs[j]->ranges) {
      ASSERT_TRUE(r.has_range && r.has_peer_position);
      // Ideal channel: tick and mm rounding, ±20 ppm (DS-TWR: ToF·Δe/2 ≪ 1 mm) and the motion-free MD.
      EXPECT_NEAR(r.range_m, net.truth(static_cast<int>(j), r.peer_id), 0.01) << "MD" << j << " AD" << int(r.peer_id);
      EXPECT_NEAR(r.peer_position_m[0], kAdPositions[r.peer_id].x(), 1e-3);
    }
    EXPECT_EQ(net.md_roles[j]->counters().tx_refused, 0u) << "MD" << j;
    EXPECT_EQ(net.mds_dev[j]->radio().counters().rx_collisions, 0u) << "MD" << j;
  }
  for (const auto& a : net.ads_roles) EXPECT_EQ(a->counters().tx_refused, 0u);
  for (UwbDevice* d : net.ads) EXPECT_EQ(d->radio().counters().rx_collisions, 0u);
  // Power: the MD's receiver is on for its own round and its predecessor's poll only.
  for (UwbDevice* d : net.mds_dev) EXPECT_LT(d->radio().energy().average_power_w(net.bed.queue().now()), 0.1);
}

TEST(BroadcastTwrNetwork, RangesHoldThroughThe40BitWrap) {
  Net net(ideal_channel(), 2, /*wrap_soon=*/true);
  net.start();
  net.bed.run_for(0.8);  // every clock wraps 0.3 s in
  for (size_t j = 0; j < net.logs.size(); ++j) {
    EXPECT_GT(net.logs[j]->ranges.size(), 4u * 100u);
    for (const auto& r : net.logs[j]->ranges) EXPECT_NEAR(r.range_m, net.truth(static_cast<int>(j), r.peer_id), 0.01);
  }
  for (const auto& m : net.md_roles) EXPECT_EQ(m->counters().bad_timestamps, 0u);
}

TEST(BroadcastTwrNetwork, AMissingResponseStillGivesTheOthers) {
  Net net(ideal_channel(), 3);
  net.start();
  net.bed.run_for(0.3);
  net.ads[2]->fail();  // AD2 never answers again
  std::vector<size_t> before;
  for (const auto& l : net.logs) before.push_back(l->ranges.size());
  const uint32_t missing0 = net.md_roles[0]->counters().missing_responses;
  net.bed.run_for(0.5);
  const double rounds = 0.5e6 / (3.0 * swarm::BroadcastSchedule{}.round_us());
  for (size_t j = 0; j < net.logs.size(); ++j) {
    int per_ad[4] = {};
    for (size_t k = before[j]; k < net.logs[j]->ranges.size(); ++k) {
      const auto& r = net.logs[j]->ranges[k];
      ++per_ad[r.peer_id];
      EXPECT_NEAR(r.range_m, net.truth(static_cast<int>(j), r.peer_id), 0.01);
    }
    EXPECT_LE(per_ad[2], 1) << "MD" << j;  // at most the one returned just after it died
    for (int i : {0, 1, 3}) EXPECT_GT(per_ad[i], 0.95 * rounds) << "MD" << j << " AD" << i;
  }
  EXPECT_GT(net.md_roles[0]->counters().missing_responses - missing0, 0.95 * rounds);
}

TEST(BroadcastTwrNetwork, LossAndForeignNoiseDegradeButNeverCorrupt) {
  ChannelParams c = ideal_channel();
  c.packet_loss = 0.3;
  Net net(c, 4);
  net.start();
  net.bed.run_for(1.0);
  for (size_t j = 0; j < net.logs.size(); ++j) {
    // A range needs the poll, the response, the next poll and its response: 0.7⁴ ≈ 24 % of 4 per
    // round, 146 rounds/s; lost predecessor polls cost nothing more.
    EXPECT_GT(net.logs[j]->ranges.size(), 80u) << "MD" << j;
    for (const auto& r : net.logs[j]->ranges) EXPECT_NEAR(r.range_m, net.truth(static_cast<int>(j), r.peer_id), 0.01);
  }
}

// Security on: polls and responses sealed, the sealed schedule (+7.6 % per round): the same true
// ranges at the sealed schedule's rate, nothing rejected, nothing late.
TEST(BroadcastTwrNetwork, SealedRoundsRangeAsThePlainOnesAtTheSealedRate) {
  Net net(ideal_channel(), 8, /*wrap_soon=*/false, /*seed=*/1, /*sealed=*/true);
  net.start();
  net.bed.run_for(0.2);
  std::vector<size_t> before;
  for (const auto& l : net.logs) before.push_back(l->ranges.size());
  net.bed.run_for(1.0);
  EXPECT_EQ(net.schedule.round_us(), 1840u);
  const double expected = 4.0 * 1e6 / (8.0 * net.schedule.round_us());  // 272 per MD
  for (size_t j = 0; j < net.logs.size(); ++j) {
    const auto n = static_cast<double>(net.logs[j]->ranges.size() - before[j]);
    EXPECT_GT(n, 0.97 * expected) << "MD" << j;
    EXPECT_LT(n, 1.01 * expected) << "MD" << j;
    for (const auto& r : net.logs[j]->ranges) EXPECT_NEAR(r.range_m, net.truth(static_cast<int>(j), r.peer_id), 0.01);
    EXPECT_EQ(net.md_roles[j]->counters().frames_rejected, 0u);
    EXPECT_EQ(net.md_roles[j]->counters().tx_refused, 0u);
    EXPECT_EQ(net.mds_dev[j]->auth()->counters().total_rejected(), 0u);
    EXPECT_GT(net.mds_dev[j]->auth()->counters().sealed, 70u);  // its polls, one per 14.7-ms cycle
  }
  for (size_t i = 0; i < net.ads.size(); ++i) {
    EXPECT_EQ(net.ads_roles[i]->counters().frames_rejected, 0u);
    EXPECT_EQ(net.ads_roles[i]->counters().tx_refused, 0u);
    EXPECT_EQ(net.ads[i]->auth()->counters().total_rejected(), 0u);
  }
}

}  // namespace
}  // namespace landloc::sim
