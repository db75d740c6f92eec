// SPDX-License-Identifier: MIT
#include "apps/landloc/scale_command.hpp"

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/landloc/experiment.hpp"
#include "apps/landloc/output_files.hpp"
#include "apps/landloc/parallel_runs.hpp"
#include "eval/statistics.hpp"

namespace landloc::app {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "landloc: %s\n", message.c_str());
  return 2;
}

constexpr sim::RangingMode kAllModes[] = {sim::RangingMode::TdmaTwr, sim::RangingMode::BroadcastTwr, sim::RangingMode::Tdoa};
constexpr int kMds[] = {4, 8, 16, 32, 64, 128};
constexpr int kAnchors = 4;

struct Cell {
  RunMetrics metrics;
  double measurements_per_s_per_md = 0;
};

}  // namespace

int scale_command(const ScaleOptions& o) {
  if (o.repetitions < 1 || o.repetitions > 100) return fail("--repetitions must be within 1..100");
  if (o.circle_s < 5 || o.circle_s > 600) return fail("--circle-s must be within 5..600");
  if (o.max_mission_drones < 4 || o.max_mission_drones > 128) return fail("--max-mds must be within 4..128");
  std::vector<int> mds;
  for (int n : kMds) {
    if (n <= o.max_mission_drones) mds.push_back(n);
  }
  std::vector<sim::RangingMode> modes;
  for (sim::RangingMode m : kAllModes) {
    if (o.modes.empty() || std::find(o.modes.begin(), o.modes.end(), sim::to_string(m)) != o.modes.end()) modes.push_back(m);
  }
  for (const std::string& name : o.modes) {
    sim::RangingMode m{};
    if (!sim::parse_ranging_mode(name, &m)) return fail("--mode must be tdma-twr, broadcast-twr or tdoa, got '" + name + "'");
  }
  const size_t reps = static_cast<size_t>(o.repetitions);
  const size_t per_mode = mds.size() * reps;
  const size_t total = modes.size() * per_mode;
  std::vector<std::optional<Cell>> out(total);
  std::vector<std::string> errors(total);
  std::mutex print;
  size_t done = 0;
  // The largest missions first, so the threads finish together.
  std::vector<size_t> order(total);
  for (size_t k = 0; k < total; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return mds[(a % per_mode) / reps] > mds[(b % per_mode) / reps]; });
  run_parallel(total, o.jobs, [&](size_t i) {
    const size_t k = order[i];
    sim::MissionConfig cfg;
    cfg.system = sim::System::AutomaticLanding;
    cfg.ranging.mode = modes[k / per_mode];
    cfg.mission_drones = mds[(k % per_mode) / reps];
    cfg.seed = 1 + k % reps;
    cfg.circle_duration_s = o.circle_s;
    const sim::MissionResult r = sim::run_mission(cfg);
    std::optional<RunMetrics> m = measure(r, &errors[k]);
    if (m) {
      Cell c;
      c.metrics = *m;
      // Measurements reach an MD from when the ADs serve to the end of the mission.
      const double span = r.sim_seconds - r.serving_from_s;
      double sum = 0;
      for (const auto& md : r.mds) sum += static_cast<double>(md.ranges + md.tdoas) / span;
      c.measurements_per_s_per_md = sum / static_cast<double>(r.mds.size());
      out[k] = c;
    }
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "[%3zu/%zu] %-8s N=%3d seed %zu: %s\n", ++done, total, sim::to_string(cfg.ranging.mode),
                 cfg.mission_drones, 1 + k % reps,
                 m ? ("l-RMSE " + std::to_string(m->l_rmse_m).substr(0, 5) + " m").c_str() : errors[k].c_str());
  });

  std::printf("\nautomatic landing, %d seeds, %.0f s circle, 4 ADs\n", o.repetitions, o.circle_s);
  std::printf("%-9s %4s | %-13s | %11s | %9s | %8s | %8s\n", "mode", "MDs", "l-RMSE (cm)", "meas/s/MD", "fix (Hz)",
              "MD W", "AD W");
  nlohmann::json rows = nlohmann::json::array();
  for (size_t mi = 0; mi < modes.size(); ++mi) {
    for (size_t ni = 0; ni < mds.size(); ++ni) {
      std::vector<double> l, rate, md_w, ad_w;
      for (size_t r = 0; r < reps; ++r) {
        const size_t k = mi * per_mode + ni * reps + r;
        if (!out[k]) return fail(std::string(sim::to_string(modes[mi])) + ": " + errors[k]);
        l.push_back(out[k]->metrics.l_rmse_m);
        rate.push_back(out[k]->measurements_per_s_per_md);
        md_w.push_back(out[k]->metrics.md_power_w);
        if (out[k]->metrics.ad_power_w) ad_w.push_back(*out[k]->metrics.ad_power_w);
      }
      const auto ls = eval::mean_std(l);
      const double per_s = eval::mean_std(rate)->mean;
      // A position fix: one range to each of the M anchors, or M − 1 independent TDoAs.
      const double per_fix = modes[mi] == sim::RangingMode::Tdoa ? kAnchors - 1 : kAnchors;
      const double md_power = eval::mean_std(md_w)->mean;
      const double ad_power = ad_w.empty() ? 0.0 : eval::mean_std(ad_w)->mean;
      std::printf("%-9s %4d | %5.1f ± %4.1f | %11.1f | %9.2f | %8.3f | %8.3f\n", sim::to_string(modes[mi]), mds[ni],
                  100 * ls->mean, 100 * ls->std, per_s, per_s / per_fix, md_power, ad_power);
      rows.push_back({{"mode", sim::to_string(modes[mi])},
                      {"mission_drones", mds[ni]},
                      {"l_rmse_m", ls->mean},
                      {"l_rmse_std_m", ls->std},
                      {"measurements_per_s_per_md", per_s},
                      {"position_update_hz", per_s / per_fix},
                      {"md_uwb_power_w", md_power},
                      {"ad_uwb_power_w", ad_power},
                      {"repetitions", o.repetitions}});
    }
  }
  std::string error;
  if (!make_directory(o.out_dir, &error)) return fail(error);
  const nlohmann::json j{{"system", "automatic-landing"},
                         {"circle_s", o.circle_s},
                         {"anchors", kAnchors},
                         {"rows", rows}};
  if (!write_file_atomically(o.out_dir + "/scale.json", j.dump(2) + "\n", &error)) return fail(error);
  std::printf("wrote %s/scale.json\n", o.out_dir.c_str());
  return 0;
}

}  // namespace landloc::app
