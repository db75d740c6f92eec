// SPDX-License-Identifier: MIT
// Swarm figures: how fast the whole experiment (sim::run_mission: ADs take off, land, serve; MDs
// converge on the ground, fly the paper's 30 s circle, land) simulates on one core, for the
// paper's swarm (automatic landing, 4 ADs + 8 MDs) and for 16 … 128 MDs; and what the paper's
// TDMA schedule (3 ms slots, round = 4 × 3 ms × MDs) leaves each MD as the swarm grows: round
// period, ranges per second reaching its EKF, l-RMSE. Fixed seeds, so every figure but the
// timing is the same on every run. The l-RMSE is also given with ideal landing, where no landing
// error hides what the update rate does. Writes the "swarm" key of bench/results.json.
//   landloc_bench_swarm [--out bench/results.json] [--repeat 3] [--max-mds 128]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/results_file.hpp"
#include "core/swarm/tdma_schedule.hpp"
#include "eval/drone_trajectory.hpp"
#include "eval/localization_metrics.hpp"
#include "eval/onboard_metrics.hpp"
#include "sim/mission.hpp"

using namespace landloc;

namespace {

constexpr uint64_t kSeed = 1;

// CPU time of this thread: unlike wall time it does not count the time other processes on a
// shared machine take the core, so it is the steadier speed figure there.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct SwarmRun {
  int mission_drones = 0;
  std::string error;
  double sim_s = 0, wall_s = 0, cpu_s = 0;
  double round_period_s = 0;   // median interval between AD0's ranges at MD0
  double update_rate_hz = 0;   // ranges per second per MD reaching the EKF, over the circle window
  double l_rmse_m = NAN;       // pooled over all MDs, cruise part of the circle (as `reproduce`)
  double worst_md_l_rmse_m = NAN;
  double range_error_rms_m = NAN;  // fused range vs true MD–AD distance: the radio is the same at every size
};

SwarmRun run(int mds, sim::System system = sim::System::AutomaticLanding) {
  sim::MissionConfig c;
  c.system = system;
  c.mission_drones = mds;
  c.seed = kSeed;
  SwarmRun s;
  s.mission_drones = mds;
  const double cpu0 = thread_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  const sim::MissionResult r = sim::run_mission(c);
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.cpu_s = thread_cpu_s() - cpu0;
  s.sim_s = r.sim_seconds;
  if (!r.error.empty()) {
    s.error = r.error;
    return s;
  }
  const eval::TimeWindow w{r.circle_from_s, r.circle_to_s};
  const auto period = eval::round_period_s(r.mds[0].ranges_from_ad0_s);
  s.round_period_s = period ? *period : 0.0;
  double sq = 0, samples = 0, worst = 0, range_sq = 0;
  size_t in_window = 0, ranges = 0;
  for (const auto& md : r.mds) {
    const auto l = eval::localization_rmse(eval::trajectory_of(md.log), w);
    if (!l) {
      s.error = "l-RMSE: " + l.error();
    } else {
      sq += l->rmse_3d_m * l->rmse_3d_m * static_cast<double>(l->samples);
      samples += static_cast<double>(l->samples);
      worst = std::max(worst, l->rmse_3d_m);
    }
    for (const auto& x : md.range_log) {
      const double truth = (x.truth_m - r.ads[x.anchor_id].landed).norm();
      range_sq += (static_cast<double>(x.range_m) - truth) * (static_cast<double>(x.range_m) - truth);
      ++ranges;
      if (x.t_s >= w.begin_s && x.t_s <= w.end_s) ++in_window;
    }
  }
  s.update_rate_hz = static_cast<double>(in_window) / ((w.end_s - w.begin_s) * mds);
  if (ranges) s.range_error_rms_m = std::sqrt(range_sq / static_cast<double>(ranges));
  if (s.error.empty()) {
    s.l_rmse_m = std::sqrt(sq / samples);
    s.worst_md_l_rmse_m = worst;
  }
  return s;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

int main(int argc, char** argv) {
  std::string out = "bench/results.json";
  int repeat = 3, max_mds = 128;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
      if (repeat < 1 || repeat > 100) {
        std::fprintf(stderr, "--repeat must be 1..100\n");
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--max-mds") && i + 1 < argc) {
      max_mds = std::atoi(argv[++i]);
      if (max_mds < 8 || max_mds > swarm::kMaxMissionDrones) {
        std::fprintf(stderr, "--max-mds must be 8..%d\n", swarm::kMaxMissionDrones);
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE] [--repeat N] [--max-mds N]\n", argv[0]);
      return 2;
    }
  }

  // The paper's swarm, timed `repeat` times (identical runs: same seed); the fastest is the
  // machine's speed, the others lost time to whatever else ran.
  // On a shared machine the wall time and the CPU time of a run are disturbed differently, so the
  // least of each is taken on its own (the CPU figure is the steadier one there).
  SwarmRun paper;
  double paper_min_cpu_s = 0;
  for (int k = 0; k < repeat; ++k) {
    const SwarmRun r = run(8);
    if (k == 0 || r.wall_s < paper.wall_s) paper = r;
    if (k == 0 || r.cpu_s < paper_min_cpu_s) paper_min_cpu_s = r.cpu_s;
  }
  paper.cpu_s = paper_min_cpu_s;
  if (!paper.error.empty()) {
    std::fprintf(stderr, "paper swarm: %s\n", paper.error.c_str());
    return 1;
  }

  std::vector<SwarmRun> runs;
  for (const int n : {4, 8, 16, 32, 64, 128}) {
    if (n > max_mds) break;
    runs.push_back(n == 8 ? paper : run(n));
  }

  std::vector<double> ideal_l_rmse;
  for (const auto& r : runs) ideal_l_rmse.push_back(r.mission_drones <= 64 ? run(r.mission_drones, sim::System::IdealLanding).l_rmse_m : NAN);

  std::printf("automatic landing, 4 ADs, seed %llu, 30 s circle, one thread\n", static_cast<unsigned long long>(kSeed));
  std::printf("%5s %9s %9s %9s %8s %8s %11s %10s %10s %10s %10s\n", "MDs", "sim (s)", "wall (s)", "x real", "x (cpu)",
              "round ms", "ranges/s/MD", "l-RMSE cm", "worst cm", "range cm", "ideal cm");
  nlohmann::json realtime, realtime_cpu, scaling = nlohmann::json::array();
  realtime["paper_swarm"] = paper.sim_s / paper.wall_s;
  realtime_cpu["paper_swarm"] = paper.sim_s / paper.cpu_s;
  for (size_t k = 0; k < runs.size(); ++k) {
    const SwarmRun& r = runs[k];
    const double x = r.sim_s / r.wall_s, xc = r.sim_s / r.cpu_s;
    // The ideal-landing twin is not flown above 64 MDs (it would double the bench's longest run): "—", not nan.
    char ideal[16] = "—";
    if (std::isfinite(ideal_l_rmse[k])) std::snprintf(ideal, sizeof ideal, "%.1f", ideal_l_rmse[k] * 1e2);
    const int ideal_width = std::isfinite(ideal_l_rmse[k]) ? 10 : 12;  // "—" is 3 bytes, 1 column
    std::printf("%5d %9.1f %9.2f %9.1f %8.1f %8.1f %11.1f %10.1f %10.1f %10.1f %*s%s%s\n", r.mission_drones, r.sim_s,
                r.wall_s, x, xc, r.round_period_s * 1e3, r.update_rate_hz, r.l_rmse_m * 1e2, r.worst_md_l_rmse_m * 1e2,
                r.range_error_rms_m * 1e2, ideal_width, ideal, r.error.empty() ? "" : "  ", r.error.c_str());
    if (r.mission_drones >= 16) {
      realtime["md_" + std::to_string(r.mission_drones)] = x;
      realtime_cpu["md_" + std::to_string(r.mission_drones)] = xc;
    }
    if (r.mission_drones <= 64) {
      nlohmann::json row = {{"mission_drones", r.mission_drones},
                            {"round_period_s", r.round_period_s},
                            {"schedule_round_period_s", swarm::TdmaSchedule{4, static_cast<uint8_t>(r.mission_drones), 3000}
                                                            .round_period_us() * 1e-6},
                            {"update_rate_hz", r.update_rate_hz},
                            {"rounds_per_s", r.round_period_s > 0 ? 1.0 / r.round_period_s : 0.0},
                            {"l_rmse_m", number_or_null(r.l_rmse_m)},
                            {"worst_md_l_rmse_m", number_or_null(r.worst_md_l_rmse_m)},
                            {"l_rmse_ideal_landing_m", number_or_null(ideal_l_rmse[k])},
                            {"range_error_rms_m", number_or_null(r.range_error_rms_m)},
                            {"realtime_factor", x},
                            {"realtime_factor_cpu", xc},
                            {"sim_seconds", r.sim_s},
                            {"wall_seconds", r.wall_s}};
      if (!r.error.empty()) row["error"] = r.error;
      scaling.push_back(row);
    }
  }
  nlohmann::json j;
  j["swarm"] = {{"realtime_factor", realtime},
                {"realtime_factor_cpu", realtime_cpu},
                {"md_scaling", scaling},
                {"info",
                 {{"system", "automatic-landing, 4 ADs, seed 1, whole mission (30 s circle), one thread"},
                  {"l_rmse_ideal_landing_m", "the same mission with ideal landing (no landing error)"},
                  {"range_error_rms_m", "fused ranges vs the true MD-AD distance (noise, static link bias, in-flight error)"},
                  {"realtime_factor", "simulated seconds per wall second; paper_swarm is the fastest of --repeat runs"},
                  {"realtime_factor_cpu", "simulated seconds per second of this thread's CPU time; paper_swarm is the least CPU time of --repeat runs"}}}};
  // The top-level keys too: {"paper_swarm", "md_16", …, "md_128"} (wall) and its CPU twin.
  j["realtime_factor"] = realtime;
  j["realtime_factor_cpu"] = realtime_cpu;
  if (!bench::merge_results(out, j)) return 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
