// SPDX-License-Identifier: MIT
// Leave-one-log-out selection (eval/replay_holdout): a log never takes part in the choice that is
// reported on it; ties keep the prior defaults; the recommended defaults are the folds' majority.
#include "eval/replay_holdout.hpp"

#include <gtest/gtest.h>

namespace landloc::eval {
namespace {

TEST(ReplayHoldout, TheHeldOutLogNeverChoosesItsOwnSetting) {
  // Candidate 2 is by far the best on log 2 only; candidate 1 is best on logs 0 and 1.
  const std::vector<std::vector<double>> score = {
      {1.0, 1.0, 1.0},
      {0.7, 0.7, 1.5},
      {1.2, 1.2, 0.1},
  };
  const auto folds = leave_one_log_out(score);
  ASSERT_EQ(folds.size(), 3u);
  EXPECT_EQ(folds[2].held_out, 2u);
  EXPECT_EQ(folds[2].chosen, 1u);  // chosen on logs 0, 1: the held-out log's 0.1 does not count
  EXPECT_DOUBLE_EQ(folds[2].held_out_score, 1.5);
  EXPECT_DOUBLE_EQ(folds[2].training_score, 0.7);
  EXPECT_EQ(folds[0].chosen, 2u);  // logs 1, 2: (1.2 + 0.1) / 2 = 0.65 < 0.7 + … and < 1.0
  EXPECT_EQ(folds[1].chosen, 2u);
  // A changed score on the held-out log alone changes nothing in its own fold.
  std::vector<std::vector<double>> other = score;
  other[1][2] = 0.01;
  EXPECT_EQ(leave_one_log_out(other)[2].chosen, folds[2].chosen);
}

TEST(ReplayHoldout, TiesKeepTheEarliestCandidateAndMismatchedTablesAreRefused) {
  EXPECT_EQ(leave_one_log_out({{1.0, 1.0}, {1.0, 1.0}})[0].chosen, 0u);
  EXPECT_TRUE(leave_one_log_out({{1.0, 1.0}, {1.0}}).empty());
  EXPECT_TRUE(leave_one_log_out({{1.0}}).empty());  // one log: nothing to hold out against
}

TEST(ReplayHoldout, CandidatesEnumerateEveryCombinationDefaultsFirst) {
  const auto knobs = replay_holdout_knobs();
  const auto c = holdout_candidates(knobs);
  size_t n = 1;
  for (const auto& k : knobs) n *= k.labels.size();
  ASSERT_EQ(c.size(), n);
  EXPECT_EQ(c.front(), std::vector<size_t>(knobs.size(), 0));
  // Value 0 of every knob is what the replay runs by default.
  const ReplayConfig base;
  const ReplayConfig d = apply_candidate(base, knobs, c.front());
  EXPECT_EQ(d.tdoa_std_m, base.tdoa_std_m);
  EXPECT_EQ(d.range_std_m, base.range_std_m);
  EXPECT_EQ(d.flow_std_px, base.flow_std_px);
  EXPECT_EQ(d.estimator.tdoa_huber_k, base.estimator.tdoa_huber_k);
  EXPECT_EQ(d.estimator.range_huber_k, base.estimator.range_huber_k);
  EXPECT_EQ(d.estimator.noise.accel_xy_mps2, base.estimator.noise.accel_xy_mps2);
  EXPECT_EQ(d.estimator.bias.range, base.estimator.bias.range);
  EXPECT_EQ(d.estimator.tdoa_outlier_integrator, base.estimator.tdoa_outlier_integrator);
}

TEST(ReplayHoldout, MajorityPerKnobWithTheDefaultWinningTies) {
  const std::vector<std::vector<size_t>> candidates = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<HoldoutFold> folds(3);
  folds[0].chosen = 1;  // {1, 0}
  folds[1].chosen = 2;  // {1, 1}
  folds[2].chosen = 3;  // {0, 1}
  EXPECT_EQ(majority_choice(candidates, folds), (std::vector<size_t>{1, 1}));
  folds.pop_back();  // {1, 0}, {1, 1}: knob 1 tied 1–1, the default wins
  EXPECT_EQ(majority_choice(candidates, folds), (std::vector<size_t>{1, 0}));
}

}  // namespace
}  // namespace landloc::eval
