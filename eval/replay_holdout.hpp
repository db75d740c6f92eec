// SPDX-License-Identifier: MIT
// Leave-one-log-out choice of replay settings (issue 13 item 6): a grid of candidate settings is
// scored on every log against that log's better stock profile; for each log, the candidate with
// the best mean score on the *other* logs is chosen and reported on the held-out one. A setting is
// never chosen with the log it is reported on. The selection is pure (a table in, choices out), so
// it is tested without replaying anything; apps/landloc/holdout_command runs the replays.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/log_replay.hpp"

namespace landloc::eval {

// One tunable setting: its candidate values by label, value 0 the prior default (what the replay
// runs without tuning). apply(config, k) sets value k.
struct ReplayKnob {
  std::string name;
  std::vector<std::string> labels;
  std::function<void(ReplayConfig&, size_t)> apply;
};

// The grid the holdout tunes: Huber k (TWR and TDoA), TDoA σ, TWR σ, flow σ, range-bias states,
// horizontal process noise, the stock TDoA integrator filter.
std::vector<ReplayKnob> replay_holdout_knobs();

// Every combination, knob 0 outermost, each knob's default (0) first: among candidates with equal
// scores the earliest keeps the defaults of the knobs that made no difference (a TWR σ on TDoA
// logs gives bit-identical figures), so an untrained knob stays at its prior.
std::vector<std::vector<size_t>> holdout_candidates(const std::vector<ReplayKnob>& knobs);
ReplayConfig apply_candidate(ReplayConfig base, const std::vector<ReplayKnob>& knobs, const std::vector<size_t>& candidate);

struct HoldoutFold {
  size_t held_out = 0;         // the log reported
  size_t chosen = 0;           // candidate index, chosen on the other logs only
  double training_score = 0;   // its mean score over them
  double held_out_score = 0;   // its score on the held-out log
};

// score[c][l]: candidate c on log l (lower is better; e.g. xy RMSE / the better stock profile's).
// One fold per log; needs ≥ 2 logs and the same number of logs for every candidate.
std::vector<HoldoutFold> leave_one_log_out(const std::vector<std::vector<double>>& score);

// Per knob the value most folds chose (a tie: the prior default if it is among the tied, else the
// smallest index): the defaults the holdout recommends.
std::vector<size_t> majority_choice(const std::vector<std::vector<size_t>>& candidates, const std::vector<HoldoutFold>& folds);

}  // namespace landloc::eval
