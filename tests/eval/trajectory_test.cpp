// SPDX-License-Identifier: MIT
#include "eval/trajectory.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "tests/eval/synthetic_trajectories.hpp"

namespace landloc::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Trajectory still(double duration_s = 1.0) {
  const testing::PositionAt zero = [](double) { return Eigen::Vector3d::Zero(); };
  return testing::sample(zero, zero, zero, duration_s);
}

TEST(EvalTrajectory, WindowIsClosedAndSelectsTheSamplesInside) {
  const Trajectory tr = still(1.0);  // t = 0, 0.01, …, 1.00
  const auto all = select_window(tr, TimeWindow::whole(), {});
  ASSERT_TRUE(all) << all.error();
  EXPECT_EQ(all->begin, 0u);
  EXPECT_EQ(all->end, 101u);
  const auto part = select_window(tr, {0.2, 0.5}, {Field::Truth});
  ASSERT_TRUE(part) << part.error();
  EXPECT_EQ(part->begin, 20u);
  EXPECT_EQ(part->end, 51u);  // 0.50 included
  const auto single = select_window(tr, {0.305, 0.315}, {});
  ASSERT_TRUE(single);
  EXPECT_EQ(single->size(), 1u);
  EXPECT_EQ(single->begin, 31u);
}

TEST(EvalTrajectory, RejectsMismatchedLengthsAndEmptyTrajectory) {
  Trajectory tr = still();
  tr.setpoint_m.pop_back();
  const auto r = select_window(tr, TimeWindow::whole(), {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("mismatched lengths"), std::string::npos);
  EXPECT_FALSE(select_window(Trajectory{}, TimeWindow::whole(), {}));
  tr = still();
  tr.t_s.push_back(2.0);
  EXPECT_FALSE(select_window(tr, TimeWindow::whole(), {}));
}

TEST(EvalTrajectory, RejectsBadTime) {
  Trajectory tr = still();
  tr.t_s[5] = tr.t_s[4];
  EXPECT_NE(select_window(tr, TimeWindow::whole(), {}).error().find("strictly increasing"),
            std::string::npos);
  tr = still();
  tr.t_s[3] = kNaN;
  EXPECT_NE(select_window(tr, TimeWindow::whole(), {}).error().find("non-finite time"),
            std::string::npos);
}

TEST(EvalTrajectory, RejectsBadAndEmptyWindows) {
  const Trajectory tr = still(1.0);
  EXPECT_FALSE(select_window(tr, {kNaN, 1.0}, {}));
  EXPECT_FALSE(select_window(tr, {0.0, kNaN}, {}));
  EXPECT_FALSE(select_window(tr, {0.6, 0.4}, {}));
  const auto empty = select_window(tr, {2.0, 3.0}, {});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().find("empty window"), std::string::npos);
  EXPECT_FALSE(select_window(tr, {0.301, 0.309}, {}));  // between two samples
}

TEST(EvalTrajectory, NonFiniteSamplesRejectedOnlyInsideTheWindowAndOnlyForUsedFields) {
  Trajectory tr = still(1.0);
  tr.estimate_m[10].x() = kNaN;  // t = 0.1
  const auto inside = select_window(tr, {0.0, 0.5}, {Field::Estimate});
  ASSERT_FALSE(inside);
  EXPECT_NE(inside.error().find("non-finite estimate at sample 10"), std::string::npos);
  EXPECT_TRUE(select_window(tr, {0.2, 1.0}, {Field::Estimate}));                // before the window
  EXPECT_TRUE(select_window(tr, {0.0, 0.5}, {Field::Truth, Field::Setpoint}));  // field unused
  tr.setpoint_m[20].z() = std::numeric_limits<double>::infinity();
  EXPECT_NE(select_window(tr, {0.2, 1.0}, {Field::Setpoint}).error().find("setpoint"),
            std::string::npos);
  tr.truth_m[30].y() = kNaN;
  EXPECT_NE(select_window(tr, {0.25, 1.0}, {Field::Truth}).error().find("truth"),
            std::string::npos);
}

TEST(EvalTrajectory, FailedResultHasMessageAndThrowsOnValueAccess) {
  const auto r = select_window(Trajectory{}, TimeWindow::whole(), {});
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(r.error().empty());
  EXPECT_THROW((void)r.value(), std::bad_optional_access);
}

}  // namespace
}  // namespace landloc::eval
