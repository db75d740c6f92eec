// SPDX-License-Identifier: MIT
// The flying state read from a log's ToF height (eval/log_flying_state), checked on the
// simulator's uSD logs, whose supervisor state (sys.isFlying) is known.
#include "eval/log_flying_state.hpp"

#include <gtest/gtest.h>

#include "eval/log_replay.hpp"
#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"
#include "sim/mission.hpp"

namespace landloc {
namespace {

std::vector<eval::FlyingChange> logged_flying(const io::UsdLog& log) {
  std::vector<eval::FlyingChange> out;
  const io::EventLog* f = log.find("supervisor");
  if (f == nullptr) return out;
  for (size_t i = 0; i < f->size(); ++i) out.push_back({f->timestamps_us()[i], (*f->column("sys.isFlying"))[i] != 0.0});
  return out;
}

TEST(LogFlyingState, AgreesWithTheSupervisorOnSimulatedLogs) {
  sim::MissionConfig c;
  c.system = sim::System::IdealLanding;
  c.mission_drones = 2;
  c.circle_duration_s = 8.0;
  c.record_md_sensors = true;
  c.stock_flying_switch = true;
  const sim::MissionResult m = sim::run_mission(c);
  ASSERT_TRUE(m.error.empty()) << m.error;
  for (size_t k = 0; k < m.mds.size(); ++k) {
    const sim::MdOutcome& md = m.mds[k];
    std::vector<uint8_t> bytes;
    ASSERT_FALSE(io::encode_usd_log(io::usd_log_of(md.sensors, md.range_log), bytes));
    const io::ReadResult read = io::read_usd_log(bytes);
    ASSERT_TRUE(read.ok()) << read.error.message;
    const auto truth = logged_flying(read.log);
    ASSERT_GE(truth.size(), 2u);
    const io::EventLog* tof = read.log.find("estTOF");
    ASSERT_NE(tof, nullptr);
    const auto detected = eval::flying_from_tof(*tof);
    ASSERT_GE(detected.size(), 2u);
    EXPECT_FALSE(detected.front().flying);
    EXPECT_TRUE(detected[1].flying);
    const uint64_t t0 = tof->timestamps_us().front(), t1 = tof->timestamps_us().back();
    const double agreement = eval::flying_agreement(detected, truth, t0, t1);
    ::testing::Test::RecordProperty("agreement_md" + std::to_string(k), std::to_string(agreement));
    // What the ToF cannot see: the motors spinning up before lift-off.
    EXPECT_GT(agreement, 0.95);
    // The take-off switch comes within 1 s of the supervisor's (after it: the floor carries the drone).
    const auto first_flying = [](const std::vector<eval::FlyingChange>& s) {
      for (const auto& x : s) if (x.flying) return x.t_us;
      return uint64_t{0};
    };
    const int64_t lag_us = static_cast<int64_t>(first_flying(detected)) - static_cast<int64_t>(first_flying(truth));
    ::testing::Test::RecordProperty("takeoff_lag_s_md" + std::to_string(k), std::to_string(static_cast<double>(lag_us) * 1e-6));
    EXPECT_GE(lag_us, -100000);
    EXPECT_LT(lag_us, 1000000);
  }
}

TEST(LogFlyingState, AgreementArithmetic) {
  const std::vector<eval::FlyingChange> a = {{0, false}, {100, true}, {300, false}};
  const std::vector<eval::FlyingChange> b = {{0, false}, {150, true}, {300, false}};
  EXPECT_DOUBLE_EQ(eval::flying_agreement(a, b, 0, 400), 350.0 / 400.0);
  EXPECT_DOUBLE_EQ(eval::flying_agreement(a, a, 0, 400), 1.0);
  EXPECT_EQ(eval::flying_agreement(a, {}, 0, 400), 0.0);
}

}  // namespace
}  // namespace landloc
