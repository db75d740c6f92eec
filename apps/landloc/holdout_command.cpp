// SPDX-License-Identifier: MIT
#include "apps/landloc/holdout_command.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/landloc/output_files.hpp"
#include "apps/landloc/parallel_runs.hpp"
#include "eval/replay_holdout.hpp"
#include "io/usd_log_reader.hpp"

namespace landloc::app {
namespace {

struct SharedLog {
  const char* name;
  const char* path;    // under data/util
  const char* survey;  // data/README §3: the survey of the log's day
};
const SharedLog kLogs[] = {
    {"0425-traj13 (TDoA3)", "tdoa3-flight-0425-traj13/0425-traj13", "anchors_0425.csv"},
    {"0425-traj1 (TDoA2)", "tdoa2-flight-0425-traj1/0425-traj1", "anchors_0425.csv"},
    {"log00 (TWR, static)", "twr-static-0607-log00/log00", "anchors_0607.csv"},
};
constexpr size_t kLogCount = sizeof(kLogs) / sizeof(kLogs[0]);

int fail(const std::string& m) {
  std::fprintf(stderr, "landloc holdout: %s\n", m.c_str());
  return 2;
}

}  // namespace

int holdout_command(const HoldoutOptions& o) {
  std::vector<io::UsdLog> logs(kLogCount);
  std::vector<eval::ReplayConfig> base(kLogCount);
  for (size_t l = 0; l < kLogCount; ++l) {
    const std::string path = o.data_dir + "/util/" + kLogs[l].path;
    auto read = io::read_usd_log_file(path);
    if (!read.ok()) return fail(path + ": " + read.error.message);
    logs[l] = std::move(read.log);
    std::string error;
    if (!eval::load_anchors_csv(o.data_dir + "/util/surveys/" + kLogs[l].survey, &base[l].anchors, &error)) return fail(error);
  }
  const std::vector<eval::ReplayKnob> knobs = eval::replay_holdout_knobs();
  const std::vector<std::vector<size_t>> candidates = eval::holdout_candidates(knobs);
  // Runs: the two stock profiles, then every candidate, on every log.
  const size_t profiles = 2, runs = (profiles + candidates.size()) * kLogCount;
  std::vector<double> xy(runs, 0.0), z(runs, 0.0);
  std::vector<std::string> errors(runs);
  run_parallel(runs, o.jobs, [&](size_t k) {
    const size_t row = k / kLogCount, l = k % kLogCount;
    eval::ReplayConfig c = base[l];
    if (row < profiles) {
      c.use_profile(row == 0 ? est::EstimatorProfile::CrazyflieStock : est::EstimatorProfile::CrazyflieGeneralPurpose);
    } else {
      c = eval::apply_candidate(c, knobs, candidates[row - profiles]);
    }
    const eval::ReplayResult r = eval::replay_log(logs[l], c);
    errors[k] = r.error;
    xy[k] = r.rmse_xy_m;
    z[k] = r.rmse_z_m;
  });
  for (size_t k = 0; k < runs; ++k) {
    if (!errors[k].empty()) return fail(std::string(kLogs[k % kLogCount].name) + ": " + errors[k]);
  }
  const auto at = [&](const std::vector<double>& v, size_t row, size_t l) { return v[row * kLogCount + l]; };
  std::vector<double> best_stock(kLogCount);
  for (size_t l = 0; l < kLogCount; ++l) best_stock[l] = std::min(at(xy, 0, l), at(xy, 1, l));
  std::vector<std::vector<double>> score(candidates.size(), std::vector<double>(kLogCount));
  for (size_t c = 0; c < candidates.size(); ++c) {
    for (size_t l = 0; l < kLogCount; ++l) score[c][l] = at(xy, profiles + c, l) / best_stock[l];
  }
  const std::vector<eval::HoldoutFold> folds = eval::leave_one_log_out(score);
  const std::vector<size_t> recommended = eval::majority_choice(candidates, folds);
  const size_t recommended_index =
      static_cast<size_t>(std::find(candidates.begin(), candidates.end(), recommended) - candidates.begin());
  const auto describe = [&](const std::vector<size_t>& c) {
    nlohmann::json j;
    for (size_t i = 0; i < knobs.size(); ++i) j[knobs[i].name] = knobs[i].labels[c[i]];
    return j;
  };
  const auto text = [&](const std::vector<size_t>& c) {
    std::string s;
    for (size_t i = 0; i < knobs.size(); ++i) s += (i ? " " : "") + knobs[i].name + "=" + knobs[i].labels[c[i]];
    return s;
  };
  nlohmann::json out;
  out["logs"] = nlohmann::json::array();
  std::printf("%-21s | %-8s %-8s | %-9s %-6s | %-8s %-6s | chosen on the other two logs\n", "held-out log", "stock",
              "general", "held-out", "ratio", "default", "ratio");
  for (const eval::HoldoutFold& f : folds) {
    const size_t l = f.held_out;
    const double held = at(xy, profiles + f.chosen, l), def = at(xy, profiles + 0, l);
    std::printf("%-21s | %8.3f %8.3f | %9.3f %5.2fx | %8.3f %5.2fx | %s\n", kLogs[l].name, at(xy, 0, l), at(xy, 1, l), held,
                held / best_stock[l], def, def / best_stock[l], text(candidates[f.chosen]).c_str());
    out["logs"].push_back({{"log", kLogs[l].name},
                           {"stock_xy_m", at(xy, 0, l)},
                           {"general_purpose_xy_m", at(xy, 1, l)},
                           {"held_out_xy_m", held},
                           {"held_out_z_m", at(z, profiles + f.chosen, l)},
                           {"held_out_ratio", held / best_stock[l]},
                           {"chosen_on_the_other_logs", describe(candidates[f.chosen])},
                           {"training_score", f.training_score},
                           {"defaults_xy_m", def},
                           {"defaults_ratio", def / best_stock[l]},
                           {"recommended_xy_m", at(xy, profiles + recommended_index, l)},
                           {"recommended_ratio", at(xy, profiles + recommended_index, l) / best_stock[l]}});
  }
  std::printf("recommended defaults (the value most folds chose, per setting): %s%s\n", text(recommended).c_str(),
              recommended_index == 0 ? " (= today's defaults)" : "");
  out["recommended_defaults"] = describe(recommended);
  out["recommended_is_default"] = recommended_index == 0;
  out["score"] = "xy RMSE / the better stock profile's xy RMSE on that log; a fold's choice minimises its mean over the other logs";
  out["candidates"] = nlohmann::json::array();
  for (size_t c = 0; c < candidates.size(); ++c) {
    nlohmann::json row = describe(candidates[c]);
    for (size_t l = 0; l < kLogCount; ++l) row["xy_m"].push_back(at(xy, profiles + c, l));
    out["candidates"].push_back(row);
  }
  std::string error;
  if (!make_directory(o.out_dir, &error) ||
      !write_file_atomically(o.out_dir + "/holdout.json", out.dump(2) + "\n", &error)) {
    return fail(error);
  }
  std::printf("wrote %s/holdout.json\n", o.out_dir.c_str());
  return 0;
}

}  // namespace landloc::app
