// SPDX-License-Identifier: MIT
// The AD ranging role on simulated radios: AD0 leads, the others follow i·slot later, each MD
// hears every AD once per round: 48 ms with 4 MDs, 96 ms with 8 (REFERENCE §1).
#include "core/swarm/anchor_drone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/swarm/swarm_messages.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::swarm {
namespace {

const Eigen::Vector3d kTargets[4] = {{-2, 2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, -2, 0}};

// Loses every MD-count broadcast at one AD (the frame arrives as an RX error, as one that failed
// its FCS), passes everything else to the role.
struct LoseMdCount final : uwb::EventHandler {
  uwb::EventHandler* inner = nullptr;
  int lost = 0;
  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& e) override {
    const bool md_count = e.type == uwb::RadioEventType::RxGood && e.frame_length > 5 &&
                          (e.data[3] & 0x7F) == static_cast<uint8_t>(uwb::FrameType::UserMessage) &&
                          e.data[4] == static_cast<uint8_t>(SwarmMessage::MdCount);
    if (!md_count) return inner->on_event(radio, e);
    ++lost;
    uwb::RadioEvent error = e;
    error.type = uwb::RadioEventType::RxError;
    error.data = nullptr;
    error.frame_length = 0;
    return inner->on_event(radio, error);
  }
};

const uint8_t kKey[16] = {0x5e, 0xc1, 0x8a, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};

struct Swarm {
  explicit Swarm(int mds, uint64_t seed = 1, bool secured = false) : bed(sim::ChannelParams{}, seed) {
    for (uint8_t i = 0; i < 4; ++i) {
      sim::UwbDevice& d = bed.add(i, kTargets[i], -12.0 + 7.0 * i);
      if (secured) d.enable_security(kKey, 1);
      AnchorDroneConfig c;
      c.index = i;
      c.mission_drones = static_cast<uint8_t>(mds);
      roles.push_back(std::make_unique<AnchorDroneRole>(d.node(), d.initiator(), d.messenger(), c));
      const float p[3] = {static_cast<float>(kTargets[i].x()), static_cast<float>(kTargets[i].y()), 0.0f};
      roles.back()->set_position(p);
      d.set_handler(roles.back().get());
      ads.push_back(&d);
    }
    for (int j = 0; j < 8; ++j) {
      const double a = j * 0.785;
      mds_.push_back(&bed.add(static_cast<uint8_t>(10 + j), {1.5 * std::cos(a), 1.5 * std::sin(a), 0.8}, 3.0 * j - 10.0));
      if (secured) mds_.back()->enable_security(kKey, 1);
    }
  }
  // Every MD-count broadcast is lost at the followers.
  void lose_md_count_at_followers() {
    for (int i = 1; i < 4; ++i) {
      losers[i].inner = roles[i].get();
      ads[i]->set_handler(&losers[i]);
    }
  }
  LoseMdCount losers[4];
  void start() {
    // Followers first (they must be listening when AD0 polls), then the leader.
    for (int i = 3; i >= 0; --i) ads[i]->arm_timeout(roles[i]->start(ads[i]->radio()));
  }
  sim::UwbTestbed bed;
  std::vector<sim::UwbDevice*> ads, mds_;
  std::vector<std::unique_ptr<AnchorDroneRole>> roles;
};

int ranges_from(const sim::UwbDevice& md, uint8_t ad) {
  int n = 0;
  for (const auto& r : md.results()) n += r.has_range && r.peer_id == ad;
  return n;
}

TEST(AnchorDrone, FourMdsHearEveryAdOncePerFortyEightMilliseconds) {
  Swarm s(4);
  std::vector<double> ad0_times;
  s.mds_[0]->on_result = [&](const uwb::RangeResult& r) {
    if (r.has_range && r.peer_id == 0) ad0_times.push_back(sim::to_seconds(s.bed.queue().now()));
  };
  s.start();
  s.bed.run_for(4.8);  // 100 rounds
  for (int j = 0; j < 4; ++j) {
    for (uint8_t i = 0; i < 4; ++i) {
      EXPECT_GE(ranges_from(*s.mds_[j], i), 90) << "MD" << j << " from AD" << int(i);
      EXPECT_LE(ranges_from(*s.mds_[j], i), 101) << "MD" << j << " from AD" << int(i);
    }
    EXPECT_EQ(ranges_from(*s.mds_[4 + j], 0), 0);  // MDs 4..7 are not in the schedule
  }
  ASSERT_GT(ad0_times.size(), 50u);
  const double period = (ad0_times.back() - ad0_times.front()) / static_cast<double>(ad0_times.size() - 1);
  EXPECT_NEAR(period, 0.048, 0.003);
  for (int i = 1; i < 4; ++i) EXPECT_GT(s.roles[i]->counters().leader_polls_heard, 90u);
  // Positions come with the ranges: the MD learns them over the air.
  const auto& r = s.mds_[1]->results().back();
  ASSERT_TRUE(r.has_peer_position);
  EXPECT_FLOAT_EQ(r.peer_position_m[0], static_cast<float>(kTargets[r.peer_id].x()));
}

TEST(AnchorDrone, EightMdsAfterABroadcastGiveANinetySixMillisecondRound) {
  Swarm s(4);
  s.start();
  s.bed.run_for(0.5);
  s.roles[0]->announce_mission_drones(8);
  s.bed.run_for(0.5);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(s.roles[i]->mission_drones(), 8) << "AD" << i;
  for (auto* md : s.mds_) md->clear_records();
  std::vector<double> t;
  s.mds_[7]->on_result = [&](const uwb::RangeResult& r) {
    if (r.has_range && r.peer_id == 2) t.push_back(sim::to_seconds(s.bed.queue().now()));
  };
  s.bed.run_for(4.8);  // 50 rounds
  for (int j = 0; j < 8; ++j) {
    for (uint8_t i = 0; i < 4; ++i) EXPECT_GE(ranges_from(*s.mds_[j], i), 45) << "MD" << j << " AD" << int(i);
  }
  ASSERT_GT(t.size(), 30u);
  EXPECT_NEAR((t.back() - t.front()) / static_cast<double>(t.size() - 1), 0.096, 0.005);
}

// Issue 18: AD0 announces a new MD count once. A follower that loses that frame learns the count
// from AD0's polls (MD j ≥ N: N > j; MD 0 one cycle after MD k: N = k + 1), with and without
// frame authentication (the polls are then sealed), up and down, and every MD is served.
class AnchorDroneMdCount : public ::testing::TestWithParam<bool> {};

TEST_P(AnchorDroneMdCount, AFollowerThatLosesTheBroadcastLearnsTheCountFromAd0sPolls) {
  Swarm s(4, 3, /*secured=*/GetParam());
  s.lose_md_count_at_followers();
  s.start();
  s.bed.run_for(0.5);
  s.roles[0]->announce_mission_drones(8);
  s.bed.run_for(0.5);
  for (int i = 1; i < 4; ++i) {
    EXPECT_GE(s.losers[i].lost, 1) << "AD" << i << ": the broadcast was not sent or not lost";
    EXPECT_EQ(s.roles[i]->counters().md_count_broadcasts_heard, 0u);
    EXPECT_EQ(s.roles[i]->mission_drones(), 8) << "AD" << i;
    EXPECT_GE(s.roles[i]->counters().md_count_from_polls, 1u);
  }
  // The followers now cycle through 8 MDs also on the cycles they miss AD0: with AD0 dead they
  // keep serving all eight.
  s.ads[0]->fail();
  s.bed.run_for(0.5);
  for (auto* md : s.mds_) md->clear_records();
  s.bed.run_for(4.8);  // 50 rounds of 8 MDs
  for (int j = 0; j < 8; ++j) {
    for (uint8_t i = 1; i < 4; ++i) EXPECT_GE(ranges_from(*s.mds_[j], i), 45) << "MD" << j << " AD" << int(i);
  }
  if (GetParam()) {
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s.ads[i]->auth()->counters().total_rejected(), 0u) << "AD" << i;
  }
}

TEST_P(AnchorDroneMdCount, AFollowerThatLosesTheBroadcastOfAFallingCountFollowsIt) {
  Swarm s(8, 5, /*secured=*/GetParam());
  s.lose_md_count_at_followers();
  s.start();
  s.bed.run_for(1.0);
  s.roles[0]->announce_mission_drones(3);
  s.bed.run_for(1.0);
  for (int i = 1; i < 4; ++i) {
    EXPECT_GE(s.losers[i].lost, 1) << "AD" << i;
    EXPECT_EQ(s.roles[i]->mission_drones(), 3) << "AD" << i;
  }
  s.ads[0]->fail();
  s.bed.run_for(0.5);
  for (auto* md : s.mds_) md->clear_records();
  s.bed.run_for(3.6);  // 100 rounds of 3 MDs
  for (int j = 0; j < 3; ++j) {
    for (uint8_t i = 1; i < 4; ++i) EXPECT_GE(ranges_from(*s.mds_[j], i), 90) << "MD" << j << " AD" << int(i);
  }
  for (int j = 3; j < 8; ++j) EXPECT_EQ(ranges_from(*s.mds_[j], 1), 0) << "MD" << j << " is out of the schedule";
}

INSTANTIATE_TEST_SUITE_P(SecurityOffOn, AnchorDroneMdCount, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Secured" : "Plain"; });

TEST(AnchorDrone, AFollowerThatMissesAd0KeepsItsSlotAndAdsSleepBetweenSlots) {
  Swarm s(4);
  s.start();
  s.bed.run_for(2.0);
  for (int i = 1; i < 4; ++i) {
    const auto& c = s.roles[i]->counters();
    EXPECT_GT(c.polls_started, 35u);
    // With 1 % frame loss some AD0 polls go unheard; the follower polls on its prediction.
    // (± 1: a poll heard at the very end of the run is still pending.)
    EXPECT_NEAR(c.polls_started, c.leader_polls_heard + c.lower_polls_heard + c.leader_polls_missed, 1.0);
  }
  // Receivers off between slots: every AD spends most of its time idle, not in RX (357 mW).
  const sim::SimTime now = s.bed.queue().now();
  for (int i = 0; i < 4; ++i) {
    const double rx = s.ads[i]->radio().energy().seconds_in(sim::RadioPowerState::Rx, now);
    EXPECT_LT(rx / sim::to_seconds(now), 0.35) << "AD" << i;
  }
  // An MD listens all the time, except while it transmits and while its software re-arms the
  // receiver after each of the ~1000 frames per second it hears (DW1000 stops RX after a frame).
  EXPECT_GT(s.mds_[0]->radio().energy().seconds_in(sim::RadioPowerState::Rx, now) / sim::to_seconds(now), 0.75);
}

// AD0 dies after landing. The followers keep serving: AD2 and AD3 take their timing from AD1's
// polls, so their crystals (−5, +2, +9 ppm here) cannot walk them into each other's slots; five
// minutes later every MD still hears AD1…AD3 at the full 48 ms round (free-running, they do not).
TEST(AnchorDrone, AfterAd0DiesTheFollowersStayInStepAndKeepServing) {
  Swarm s(4);
  s.start();
  s.bed.run_for(1.0);
  s.ads[0]->fail();
  s.bed.run_for(300.0);
  for (auto* md : s.mds_) md->clear_records();
  s.bed.run_for(9.6);  // 200 rounds
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(ranges_from(*s.mds_[j], 0), 0);
    for (uint8_t i = 1; i < 4; ++i) EXPECT_GE(ranges_from(*s.mds_[j], i), 185) << "MD" << j << " from AD" << int(i);
  }
  EXPECT_EQ(s.roles[1]->counters().lower_polls_heard, 0u);  // nobody below AD1 is left
  for (int i = 2; i < 4; ++i) EXPECT_GT(s.roles[i]->counters().lower_polls_heard, 2000u) << "AD" << i;
}

}  // namespace
}  // namespace landloc::swarm
