// SPDX-License-Identifier: MIT
#include "apps/landloc/faults_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/landloc/experiment.hpp"
#include "apps/landloc/output_files.hpp"
#include "apps/landloc/parallel_runs.hpp"
#include "apps/landloc/security_report.hpp"
#include "eval/statistics.hpp"
#include "sim/fault_twin.hpp"
#include "sim/scenario.hpp"

namespace landloc::app {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "landloc: %s\n", message.c_str());
  return 2;
}

struct Case {
  std::string name;
  sim::MissionConfig faulty, clean;
};

struct Outcome {
  std::optional<RunMetrics> metrics;
  std::string error;
  sim::SecurityOutcome security;
};

nlohmann::json stat_or_null(const std::vector<double>& v) {
  const auto r = eval::mean_std(v);
  if (!r) return nullptr;
  return {{"mean", r->mean}, {"std", r->std}};
}

}  // namespace

int faults_command(const FaultsOptions& o) {
  if (o.repetitions < 1 || o.repetitions > 100) return fail("--repetitions must be within 1..100");
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(o.scenario_dir, ec)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  if (ec) return fail(o.scenario_dir + ": " + ec.message());
  if (files.empty()) return fail(o.scenario_dir + ": no scenario files (*.yaml)");
  std::sort(files.begin(), files.end());
  std::vector<sim::RangingMode> modes;  // empty: the scenario's own
  if (o.ranging_mode == "all") {
    modes = {sim::RangingMode::TdmaTwr, sim::RangingMode::BroadcastTwr, sim::RangingMode::Tdoa};
  } else if (!o.ranging_mode.empty()) {
    sim::RangingMode m{};
    if (!sim::parse_ranging_mode(o.ranging_mode, &m)) {
      return fail("--ranging-mode must be tdma-twr, broadcast-twr, tdoa or all, got '" + o.ranging_mode + "'");
    }
    modes = {m};
  }
  std::vector<Case> cases;
  for (const auto& f : files) {
    const sim::ScenarioResult s = sim::load_scenario(f.string());
    if (!s.ok) return fail(s.error);  // nothing is written
    Case c{f.stem().string(), s.config, sim::twin_of(s.config)};
    if (modes.empty()) {
      cases.push_back(c);
      continue;
    }
    for (sim::RangingMode m : modes) {
      Case cm = c;
      cm.faulty.ranging.mode = cm.clean.ranging.mode = m;
      cases.push_back(cm);
    }
  }

  // Runs: case k, repetition r, faulty (0) or clean (1).
  const size_t per_case = 2 * static_cast<size_t>(o.repetitions);
  std::vector<Outcome> out(cases.size() * per_case);
  std::mutex print;
  size_t done = 0;
  run_parallel(out.size(), o.jobs, [&](size_t k) {
    const Case& c = cases[k / per_case];
    const size_t rest = k % per_case;
    sim::MissionConfig cfg = rest % 2 == 0 ? c.faulty : c.clean;
    cfg.seed += rest / 2;
    const sim::MissionResult r = sim::run_mission(cfg);
    out[k].metrics = measure(r, &out[k].error);
    out[k].security = r.security;
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "\r[%3zu/%zu] %-26s", ++done, out.size(), c.name.c_str());
  });
  std::fprintf(stderr, "\n");

  std::printf("\n%-26s %-18s %-13s | %-13s | %-13s | %6s | %9s | %9s | %s\n", "fault", "system", "ranging", "l-RMSE clean", "l-RMSE fault",
              "ratio", "max err m", "round ms", "completed");
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<double> clean, faulty, max_err, round;
    std::vector<std::string> reasons;
    for (size_t rest = 0; rest < per_case; ++rest) {
      const Outcome& x = out[i * per_case + rest];
      if (!x.metrics) {
        reasons.push_back(x.error);
        continue;
      }
      (rest % 2 == 0 ? faulty : clean).push_back(x.metrics->l_rmse_m);
      if (rest % 2 == 0) {
        max_err.push_back(x.metrics->max_error_m);
        round.push_back(x.metrics->round_period_s);
      }
    }
    const auto c = eval::mean_std(clean), f = eval::mean_std(faulty);
    const double worst = max_err.empty() ? 0.0 : *std::max_element(max_err.begin(), max_err.end());
    const auto r = eval::mean_std(round);
    char cs[32] = "—", fs[32] = "—", ratio[16] = "—";
    if (c) std::snprintf(cs, sizeof cs, "%5.1f ± %4.1f", 100 * c->mean, 100 * c->std);
    if (f) std::snprintf(fs, sizeof fs, "%5.1f ± %4.1f", 100 * f->mean, 100 * f->std);
    if (c && f) std::snprintf(ratio, sizeof ratio, "%.2f", f->mean / c->mean);
    std::printf("%-26s %-18s %-13s | %-13s | %-13s | %6s | %9.2f | %9.1f | %zu/%d\n", cases[i].name.c_str(),
                sim::to_string(cases[i].faulty.system), sim::to_string(cases[i].faulty.ranging.mode), cs, fs, ratio, worst, r ? 1e3 * r->mean : 0.0, faulty.size(),
                o.repetitions);
    for (const auto& why : reasons) std::printf("    stopped: %s\n", why.c_str());
    // The attacker rows (issue 18): its frames, what the swarm acted on, rejections per reason.
    sim::SecurityOutcome sec;
    bool any_security = false;
    for (size_t rest = 0; rest < per_case; rest += 2) {
      const sim::SecurityOutcome& x = out[i * per_case + rest].security;
      if (!has_security_report(x)) continue;
      any_security = true;
      sec += x;
    }
    if (sec.attacker_active) std::printf("    %s\n", security_line(sec).c_str());
    rows.push_back({{"fault", cases[i].name},
                    {"system", sim::to_string(cases[i].faulty.system)},
                    {"ranging_mode", sim::to_string(cases[i].faulty.ranging.mode)},
                    {"mission_drones", cases[i].faulty.mission_drones},
                    {"twin", cases[i].faulty.faults.attacker.rate_hz > 0.0 ? "attacker-free" : "fault-free"},
                    {"repetitions", o.repetitions},
                    {"completed", faulty.size()},
                    {"l_rmse_clean_m", stat_or_null(clean)},
                    {"l_rmse_fault_m", stat_or_null(faulty)},
                    {"max_error_m", worst},
                    {"round_period_s", r ? nlohmann::json(r->mean) : nlohmann::json(nullptr)},
                    {"stopped", reasons}});
    if (any_security) rows.back()["security"] = security_json(sec);
  }
  std::string error;
  if (!make_directory(o.out_dir, &error)) return fail(error);
  if (!write_file_atomically(o.out_dir + "/faults.json", nlohmann::json{{"rows", rows}}.dump(2) + "\n", &error)) {
    return fail(error);
  }
  std::printf("wrote %s/faults.json\n", o.out_dir.c_str());
  return 0;
}

}  // namespace landloc::app
