// SPDX-License-Identifier: MIT
#include "apps/landloc/rates_command.hpp"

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

struct Variant {
  const char* name;
  const char* what;
  double white_scale;      // × the per-reception timestamp noise (σ_range 0.060 m calibrated)
  bool flight_error;       // the slow in-flight error (σ 0.10 m, 0.45 m correlation) on or off
};

constexpr Variant kVariants[] = {
    {"calibrated", "the default channel (data/README §7, sim/uwb/flight_error.hpp)", 1.0, true},
    {"white x3", "DS-TWR noise σ 0.18 m instead of 0.06 m", 3.0, true},
    {"white x6", "DS-TWR noise σ 0.37 m", 6.0, true},
    {"no in-flight error", "the slow in-flight error removed", 1.0, false},
};
constexpr int kMds[] = {4, 8, 16};

}  // namespace

int rates_command(const RatesOptions& o) {
  if (o.repetitions < 1 || o.repetitions > 100) return fail("--repetitions must be within 1..100");
  constexpr size_t kVariantCount = sizeof kVariants / sizeof kVariants[0];
  constexpr size_t kMdCount = sizeof kMds / sizeof kMds[0];
  const size_t reps = static_cast<size_t>(o.repetitions);
  const size_t total = kVariantCount * kMdCount * reps;
  std::vector<std::optional<RunMetrics>> out(total);
  std::vector<std::string> errors(total);
  std::mutex print;
  size_t done = 0;
  run_parallel(total, o.jobs, [&](size_t k) {
    const Variant& v = kVariants[k / (kMdCount * reps)];
    sim::MissionConfig cfg;
    cfg.system = sim::System::IdealLanding;
    cfg.mission_drones = kMds[(k / reps) % kMdCount];
    cfg.seed = 1 + k % reps;
    cfg.channel.rx_noise_sigma_m *= v.white_scale;
    if (!v.flight_error) cfg.channel.flight.sigma_m = 0.0;
    out[k] = measure(sim::run_mission(cfg), &errors[k]);
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "\r[%3zu/%zu] %-20s", ++done, total, v.name);
  });
  std::fprintf(stderr, "\n");

  std::printf("\nideal landing, %d seeds; l-RMSE in cm (mean ± std over seeds); the paper: 15.3 → 19.7 (× 1.29)\n",
              o.repetitions);
  std::printf("%-20s | %-12s | %-12s | %-12s | %7s | %8s\n", "channel", "4 MDs", "8 MDs", "16 MDs", "8 / 4", "16 / 4");
  nlohmann::json rows = nlohmann::json::array();
  for (size_t vi = 0; vi < kVariantCount; ++vi) {
    std::vector<double> mean(kMdCount, 0.0);
    nlohmann::json cells = nlohmann::json::array();
    std::string line;
    for (size_t ni = 0; ni < kMdCount; ++ni) {
      std::vector<double> l, rate;
      for (size_t r = 0; r < reps; ++r) {
        const size_t k = (vi * kMdCount + ni) * reps + r;
        if (!out[k]) return fail(std::string(kVariants[vi].name) + ": " + errors[k]);
        l.push_back(out[k]->l_rmse_m);
        rate.push_back(out[k]->round_period_s);
      }
      const auto s = eval::mean_std(l);
      const auto p = eval::mean_std(rate);
      mean[ni] = s->mean;
      char cell[32];
      std::snprintf(cell, sizeof cell, "%5.1f ± %4.1f", 100 * s->mean, 100 * s->std);
      line += std::string(" | ") + cell;
      cells.push_back({{"mission_drones", kMds[ni]},
                       {"l_rmse_m", {{"mean", s->mean}, {"std", s->std}}},
                       {"round_period_s", p->mean},
                       {"ranges_per_anchor_hz", 1.0 / p->mean}});
    }
    std::printf("%-20s%s | %7.2f | %8.2f\n", kVariants[vi].name, line.c_str(), mean[1] / mean[0], mean[2] / mean[0]);
    rows.push_back({{"channel", kVariants[vi].name},
                    {"what", kVariants[vi].what},
                    {"rx_noise_sigma_m", sim::ChannelParams{}.rx_noise_sigma_m * kVariants[vi].white_scale},
                    {"flight_error", kVariants[vi].flight_error},
                    {"cells", cells},
                    {"ratio_8_to_4", mean[1] / mean[0]},
                    {"ratio_16_to_4", mean[2] / mean[0]}});
  }
  std::string error;
  if (!make_directory(o.out_dir, &error)) return fail(error);
  const nlohmann::json j{{"system", "ideal-landing"},
                         {"repetitions", o.repetitions},
                         {"paper_ratio_8_to_4", {{"ideal-landing", 19.7 / 15.3}, {"automatic-landing", 24.2 / 20.0},
                                                 {"self-localizing", 36.4 / 27.8}}},
                         {"rows", rows}};
  if (!write_file_atomically(o.out_dir + "/rates.json", j.dump(2) + "\n", &error)) return fail(error);
  std::printf("wrote %s/rates.json\n", o.out_dir.c_str());
  return 0;
}

}  // namespace landloc::app
