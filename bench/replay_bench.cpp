// SPDX-License-Identifier: MIT
// Replay throughput: seconds of real Crazyflie log replayed through core's estimator per wall
// second, on the three UTIL logs. Writes the "replay" key of bench/results.json.
//   landloc_bench_replay [--data ../shared/data] [--out bench/results.json]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "bench/results_file.hpp"
#include "eval/log_replay.hpp"
#include "io/usd_log_reader.hpp"

using namespace landloc;

int main(int argc, char** argv) {
  std::string data = "../shared/data", out = "bench/results.json";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) {
      data = argv[++i];
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--data DIR] [--out FILE]\n", argv[0]);
      return 2;
    }
  }
  const struct {
    const char* key;
    const char* log;
    const char* survey;
  } logs[] = {{"tdoa3_traj13", "util/tdoa3-flight-0425-traj13/0425-traj13", "util/surveys/anchors_0425.csv"},
              {"tdoa2_traj1", "util/tdoa2-flight-0425-traj1/0425-traj1", "util/surveys/anchors_0425.csv"},
              {"twr_log00", "util/twr-static-0607-log00/log00", "util/surveys/anchors_0607.csv"}};
  nlohmann::json j;
  for (const auto& l : logs) {
    const auto read = io::read_usd_log_file(data + "/" + l.log);
    eval::ReplayConfig cfg;
    std::string error;
    if (!read.ok() || !eval::load_anchors_csv(data + "/" + l.survey, &cfg.anchors, &error)) {
      std::fprintf(stderr, "%s: not found or unreadable (--data): NOTICE, skipped\n", l.log);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const eval::ReplayResult r = eval::replay_log(read.log, cfg);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double span = r.samples.empty() ? 0.0 : r.samples.back().t_s;
    std::printf("%-14s %6.1f s of log in %.3f s: %.0f log s per wall s (RMSE xy %.3f m)\n", l.key, span, wall,
                span / wall, r.rmse_xy_m);
    j[l.key] = {{"log_seconds", span}, {"wall_seconds", wall}, {"log_seconds_per_wall_second", span / wall},
                {"rmse_xy_m", r.rmse_xy_m}, {"rmse_3d_m", r.rmse_3d_m}};
  }
  if (j.empty()) return 0;
  if (!bench::merge_results(out, {{"replay", j}})) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
