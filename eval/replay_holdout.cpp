// SPDX-License-Identifier: MIT
#include "eval/replay_holdout.hpp"

#include <limits>
#include <map>

namespace landloc::eval {

std::vector<ReplayKnob> replay_holdout_knobs() {
  std::vector<ReplayKnob> k;
  // Huber k for TWR and TDoA alike (one robust rule for both; 0: plain gated fusion).
  k.push_back({"huber_k", {"1.0", "off", "1.5", "2.5"}, [](ReplayConfig& c, size_t v) {
                 const float values[] = {1.0f, 0.0f, 1.5f, 2.5f};
                 c.estimator.tdoa_huber_k = values[v];
                 c.estimator.range_huber_k = values[v];
               }});
  // TDoA σ: the logs' robust σ 0.30 m (data/README §7), the stock 0.15 m, and either side.
  k.push_back({"tdoa_std_m", {"0.30", "0.15", "0.20", "0.45"}, [](ReplayConfig& c, size_t v) {
                 const float values[] = {0.30f, 0.15f, 0.20f, 0.45f};
                 c.tdoa_std_m = values[v];
               }});
  // TWR σ: the stock 0.25 m and the simulator's 0.13 m-like 0.12 m.
  k.push_back({"range_std_m", {"0.25", "0.12"}, [](ReplayConfig& c, size_t v) { c.range_std_m = v == 0 ? 0.25f : 0.12f; }});
  // Flow σ: the measured 0.135 (eval/flow_residuals) and the stock 0.2.
  k.push_back({"flow_std_px", {"0.135", "0.2"}, [](ReplayConfig& c, size_t v) { c.flow_std_px = v == 0 ? 0.135f : 0.2f; }});
  // Per-anchor range-bias states (BiasStateConfig: σ 0.1 m, walk 0.001 m/√s, prior 0 after the
  // TWR offset correction).
  k.push_back({"range_bias", {"off", "on"}, [](ReplayConfig& c, size_t v) { c.estimator.bias.range = v == 1; }});
  // Process noise on the horizontal acceleration (EkfNoise, the stock 0.5 m/s²): how fast the
  // filter lets slowly varying TDoA errors through.
  k.push_back({"accel_xy_mps2", {"0.5", "0.25", "1.0"}, [](ReplayConfig& c, size_t v) {
                 const float values[] = {0.5f, 0.25f, 1.0f};
                 c.estimator.noise.accel_xy_mps2 = values[v];
               }});
  // The stock TDoA integrator outlier filter in front of the gate (tdoa_outlier_filter.hpp).
  k.push_back({"tdoa_integrator", {"off", "on"}, [](ReplayConfig& c, size_t v) { c.estimator.tdoa_outlier_integrator = v == 1; }});
  return k;
}

std::vector<std::vector<size_t>> holdout_candidates(const std::vector<ReplayKnob>& knobs) {
  std::vector<std::vector<size_t>> out = {{}};
  for (const ReplayKnob& k : knobs) {
    std::vector<std::vector<size_t>> next;
    for (const auto& prefix : out) {
      for (size_t v = 0; v < k.labels.size(); ++v) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    out = std::move(next);
  }
  return out;
}

ReplayConfig apply_candidate(ReplayConfig base, const std::vector<ReplayKnob>& knobs, const std::vector<size_t>& candidate) {
  for (size_t i = 0; i < knobs.size() && i < candidate.size(); ++i) knobs[i].apply(base, candidate[i]);
  return base;
}

std::vector<HoldoutFold> leave_one_log_out(const std::vector<std::vector<double>>& score) {
  std::vector<HoldoutFold> folds;
  if (score.empty() || score.front().size() < 2) return folds;
  const size_t logs = score.front().size();
  for (size_t h = 0; h < logs; ++h) {
    HoldoutFold f;
    f.held_out = h;
    f.training_score = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < score.size(); ++c) {
      if (score[c].size() != logs) return {};
      double sum = 0.0;
      for (size_t l = 0; l < logs; ++l) {
        if (l != h) sum += score[c][l];  // the held-out log never enters its own choice
      }
      const double mean = sum / static_cast<double>(logs - 1);
      if (mean < f.training_score) {  // strict: the earliest of equal candidates stays
        f.training_score = mean;
        f.chosen = c;
      }
    }
    f.held_out_score = score[f.chosen][h];
    folds.push_back(f);
  }
  return folds;
}

std::vector<size_t> majority_choice(const std::vector<std::vector<size_t>>& candidates, const std::vector<HoldoutFold>& folds) {
  if (candidates.empty()) return {};
  std::vector<size_t> out(candidates.front().size(), 0);
  for (size_t k = 0; k < out.size(); ++k) {
    std::map<size_t, int> votes;
    for (const HoldoutFold& f : folds) ++votes[candidates[f.chosen][k]];
    int best = -1;
    for (const auto& [value, n] : votes) {  // ascending value: on a tie the smaller index (0: the prior) wins
      if (n > best) {
        best = n;
        out[k] = value;
      }
    }
  }
  return out;
}

}  // namespace landloc::eval
