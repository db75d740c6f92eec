// SPDX-License-Identifier: MIT
// Anchor self-localization over simulated radios: acquisition on the paper's schedule, reports to
// AD0, MDS, coordinates broadcast; geometry and latency checked.
#include "core/swarm/asl/asl_role.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::swarm {
namespace {

// Take-off points of the paper (REFERENCE §1), hovering at 0.5 m.
const Eigen::Vector3d kHover[4] = {{-1, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}, {0, -1, 0.5}};

struct AslRun {
  explicit AslRun(const sim::ChannelParams& ch, uint64_t seed = 1) : bed(ch, seed) {
    for (uint8_t i = 0; i < 4; ++i) {
      sim::UwbDevice& d = bed.add(i, kHover[i], -15.0 + 9.0 * i);
      AslConfig c;
      c.index = i;
      c.hover_height_m = 0.5f;
      roles.push_back(std::make_unique<AslRole>(d.node(), d.initiator(), d.messenger(), c));
      AslRole* role = roles.back().get();
      d.set_handler(role);
      d.on_result = [role](const uwb::RangeResult& r) { role->on_range(r); };
      devs.push_back(&d);
    }
  }
  void run(double seconds) {
    for (int i = 3; i >= 0; --i) devs[i]->arm_timeout(roles[i]->begin(devs[i]->radio()));
    bed.run_for(seconds);
  }
  // Truth in the ASL gauge: AD0 at the origin, AD1 on +x, AD2 at y > 0.
  est::MdsCoordinates truth_in_gauge() const {
    est::MdsCoordinates t = est::MdsCoordinates::Zero(4, 3);
    for (int i = 0; i < 4; ++i) t.row(i) << static_cast<float>(kHover[i].x()), static_cast<float>(kHover[i].y()), 0.0f;
    est::fix_gauge(t, 2);
    return t;
  }
  sim::UwbTestbed bed;
  std::vector<sim::UwbDevice*> devs;
  std::vector<std::unique_ptr<AslRole>> roles;
};

double worst_error(const AslRun& r) {
  const est::MdsCoordinates t = r.truth_in_gauge();
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    const float* p = r.roles[i]->position();
    worst = std::max(worst, static_cast<double>(std::hypot(p[0] - t(i, 0), p[1] - t(i, 1))));
  }
  return worst;
}

TEST(AslRole, IdealChannelRecoversTheHoverGeometryAndEveryAdLearnsItsPosition) {
  AslRun r(sim::ideal_channel());
  r.run(4.0);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(r.roles[i]->done()) << "AD" << i << " phase " << int(r.roles[i]->phase());
    EXPECT_FLOAT_EQ(r.roles[i]->position()[2], 0.5f);
  }
  EXPECT_EQ(r.roles[0]->mds_status(), est::MdsStatus::Ok);
  EXPECT_LT(worst_error(r), 0.005);  // DS-TWR tick quantisation only, averaged over 100
  for (uint8_t j = 1; j < 4; ++j) EXPECT_EQ(r.roles[0]->pair_samples(j), 100);
  // The frame of the paper: AD0 origin, AD1 on +x, AD2 at y > 0.
  EXPECT_NEAR(r.roles[0]->position()[0], 0.0f, 1e-6f);
  EXPECT_GT(r.roles[1]->position()[0], 1.9f);
  EXPECT_GT(r.roles[2]->position()[1], 0.0f);
}

TEST(AslRole, DefaultChannelAndTheLatencySplit) {
  AslRun r(sim::ChannelParams{}, 7);
  r.run(4.0);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(r.roles[i]->done()) << "AD" << i;
  const double err = worst_error(r);
  RecordProperty("worst_anchor_error_m", std::to_string(err));
  // Static link biases (σ 5 cm, REFERENCE §6) and the in-flight error of hovering ADs (σ 10 cm,
  // nearly constant while they hover: sim/uwb/flight_error.hpp) do not average out. Measured 0.278 m.
  EXPECT_LT(err, 0.40);
  const AslTimings& t = r.roles[0]->timings();
  RecordProperty("own_ranging_done_s", std::to_string(t.own_ranging_done_us * 1e-6));
  RecordProperty("reports_complete_s", std::to_string(t.reports_complete_us * 1e-6));
  // AD0: 3 pairs × 100 × 4 ms after the 15 ms start burst; everything after 6 pairs' worth.
  EXPECT_NEAR(t.own_ranging_done_us * 1e-6, 1.215, 0.02);
  EXPECT_GT(t.reports_complete_us * 1e-6, 2.4);
  EXPECT_LT(t.reports_complete_us * 1e-6, 2.5);
  EXPECT_LE(t.reports_complete_us, t.coordinates_sent_us);
}

// AD0 is dead before the procedure (a crashed drone): AD1 waits one leader timeout, leads, and the
// three others self-localize in AD1's frame (AD1 origin, AD2 on +x, AD3 at y > 0).
TEST(AslRole, ASilentAd0IsReplacedByAd1AndTheOthersLocalizeInItsFrame) {
  AslRun r(sim::ideal_channel());
  r.devs[0]->fail();
  r.run(5.0);
  EXPECT_FALSE(r.roles[0]->done());
  for (int i = 1; i < 4; ++i) {
    ASSERT_TRUE(r.roles[i]->done()) << "AD" << i << " phase " << int(r.roles[i]->phase());
    EXPECT_EQ(r.roles[i]->leader_index(), 1);
    EXPECT_EQ(r.roles[i]->rank(), i - 1);
    EXPECT_EQ(r.roles[i]->participants(), 3);
  }
  est::MdsCoordinates t = est::MdsCoordinates::Zero(3, 3);
  for (int i = 1; i < 4; ++i) t.row(i - 1) << static_cast<float>(kHover[i].x()), static_cast<float>(kHover[i].y()), 0.0f;
  ASSERT_TRUE(est::fix_gauge(t, 2));
  for (int i = 1; i < 4; ++i) {
    const float* p = r.roles[i]->position();
    EXPECT_NEAR(p[0], t(i - 1, 0), 0.005) << "AD" << i;
    EXPECT_NEAR(p[1], t(i - 1, 1), 0.005) << "AD" << i;
  }
  EXPECT_NEAR(r.roles[1]->position()[0], 0.0f, 1e-6f);
  EXPECT_GT(r.roles[3]->position()[1], 0.0f);
  // The lead passes after one timeout; 3 pairs then take 300 × 4 ms in all.
  const AslTimings& tm = r.roles[1]->timings();
  EXPECT_GT(tm.coordinates_sent_us * 1e-6, 0.5 + 1.2);
  EXPECT_LT(tm.coordinates_sent_us * 1e-6, 0.5 + 1.2 + 0.2);
}

// With AD0 and AD1 both dead, AD2 would lead two ADs: no plane can be fixed, and both say so.
TEST(AslRole, TooFewLiveAdsFail) {
  AslRun r(sim::ideal_channel());
  r.devs[0]->fail();
  r.devs[1]->fail();
  r.run(3.0);
  EXPECT_EQ(r.roles[2]->phase(), AslPhase::Failed);
  EXPECT_EQ(r.roles[3]->phase(), AslPhase::Failed);
}

}  // namespace
}  // namespace landloc::swarm
