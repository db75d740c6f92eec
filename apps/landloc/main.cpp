// SPDX-License-Identifier: MIT
// landloc: the paper's experiments in simulation.
//   landloc run SCENARIO.yaml --out DIR      one mission: summary.json, md<j>.csv, ranges.csv
//   landloc reproduce --out DIR [--profile P] the paper's matrix, table, results.json, figures
//   landloc faults DIR --out OUT             fault scenarios against their twins (fault-free; attacker-free)
//   landloc rates --out OUT                  what the MDs' update rate costs, under channel variants
//   landloc view DIR                         DIR/view.html: a 3D viewer of a run or replay output
//   landloc sweep GRID.yaml --out DIR        a study grid's cells (sharded, resumable); merge → table
//   landloc scale --out OUT                  ranging modes × 4 … 128 MDs (issue 14): scale.json
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <map>
#include <cmath>
#include <sstream>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "apps/landloc/experiment.hpp"
#include "apps/landloc/faults_command.hpp"
#include "apps/landloc/holdout_command.hpp"
#include "apps/landloc/rates_command.hpp"
#include "apps/landloc/sweep_command.hpp"
#include "apps/landloc/merge_command.hpp"
#include "apps/landloc/scale_command.hpp"
#include "apps/landloc/parallel_runs.hpp"
#include "apps/landloc/output_files.hpp"
#include "apps/landloc/view/view_command.hpp"
#include "eval/log_replay.hpp"
#include "eval/range_residuals.hpp"
#include "io/sim_log/sim_usd_log.hpp"
#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"
#include "sim/scenario.hpp"

using namespace landloc;

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "landloc: %s\n", message.c_str());
  return 2;
}

int run_command(const std::string& scenario_path, const std::string& out_dir, bool usd_logs) {
  const sim::ScenarioResult s = sim::load_scenario(scenario_path);
  if (!s.ok) return fail(s.error);  // nothing is written
  sim::MissionConfig config = s.config;
  config.record_md_sensors = usd_logs;
  const sim::MissionResult r = sim::run_mission(config);
  std::string error;
  const auto m = app::measure(r, &error);
  if (!m) return fail("mission failed: " + error);
  if (!app::make_directory(out_dir, &error)) return fail(error);
  bool ok = app::write_file_atomically(out_dir + "/summary.json", app::summary_json(r, *m).dump(2) + "\n", &error);
  for (size_t j = 0; ok && j < r.mds.size(); ++j) {
    ok = app::write_file_atomically(out_dir + "/md" + std::to_string(j) + ".csv", app::trajectory_csv(r.mds[j]), &error);
  }
  ok = ok && app::write_file_atomically(out_dir + "/ranges.csv", app::ranges_csv(r), &error);
  if (!ok) return fail(error);
  for (size_t j = 0; usd_logs && j < r.mds.size(); ++j) {
    // The MD's sensors as a Crazyflie uSD log; its anchors (as announced over the air) beside it.
    const std::string base = out_dir + "/md" + std::to_string(j);
    if (const io::Error e = io::write_usd_log_file(io::usd_log_of(r.mds[j].sensors, r.mds[j].range_log), base + ".usdlog")) {
      return fail(base + ".usdlog: " + e.message);
    }
    std::map<int, Eigen::Vector3f> anchors;
    for (const auto& x : r.mds[j].range_log) anchors[x.anchor_id] = x.anchor_m;
    std::ostringstream csv;
    csv.precision(9);
    csv << "id,x,y,z\n";
    for (const auto& [id, p] : anchors) csv << id << ',' << p.x() << ',' << p.y() << ',' << p.z() << '\n';
    if (!app::write_file_atomically(base + "_anchors.csv", csv.str(), &error)) return fail(error);
  }
  std::printf("%s, %d MDs: l-RMSE %.3f m, c-RMSE %.3f m, round %.1f ms -> %s\n", sim::to_string(r.system),
              static_cast<int>(r.mds.size()), m->l_rmse_m, m->c_rmse_m, m->round_period_s * 1e3, out_dir.c_str());
  return 0;
}

// Per anchor the log used: the estimator's status (PX4-style: innovation RMS, mean normalised
// innovation², largest test ratio, fused / rejected), the bias the mocap gives (eval/range_residuals:
// TWR, the median residual of the logged range; TDoA, per-anchor values from the pair medians with
// their mean removed) and, with --range-bias, the estimated one on the same footing.
nlohmann::json per_anchor_json(const io::UsdLog& log, const eval::ReplayConfig& cfg, const eval::ReplayResult& r) {
  eval::ResidualSeries series = eval::range_residuals(log, cfg.anchors, cfg.tag_offset_m, cfg.airborne_min_z_m);
  if (series.error.empty() && series.samples.empty()) {  // never airborne (a static log): every sample
    series = eval::range_residuals(log, cfg.anchors, cfg.tag_offset_m, -1e9);
  }
  const std::map<int, double> mocap = series.error.empty() ? eval::anchor_biases_from_mocap(series) : std::map<int, double>{};
  double estimated_mean = 0.0;
  if (r.mode == "tdoa" && !r.range_bias_m.empty()) {
    for (const auto& [id, b] : r.range_bias_m) estimated_mean += b / static_cast<double>(r.range_bias_m.size());
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [id, a] : r.anchor_status) {
    nlohmann::json row = {{"fused", a.fused_count},
                          {"rejected", a.rejected_count},
                          {"innovation_rms_m", a.innovation_rms_m()},
                          {"mean_normalised_innovation_sq", a.mean_normalised_sq()},
                          {"max_test_ratio", a.max_test_ratio}};
    const auto f = r.fused_innovation_rms_m.find(id);
    row["fused_innovation_rms_m"] = f != r.fused_innovation_rms_m.end() ? nlohmann::json(f->second) : nlohmann::json();
    const auto m = mocap.find(id);
    row["mocap_bias_m"] = m != mocap.end() ? nlohmann::json(m->second) : nlohmann::json();
    const auto e = r.range_bias_m.find(id);
    row["estimated_bias_m"] = e != r.range_bias_m.end() ? nlohmann::json(e->second - estimated_mean) : nlohmann::json();
    out[std::to_string(id)] = row;
  }
  return out;
}

struct ReplayFeatures {
  bool accel_bias = false;  // estimated accelerometer bias state
  bool range_bias = false;  // estimated per-anchor range bias states
  bool full_accel = false;  // full-accelerometer motion model instead of the thrust-axis one
  bool drop_unknown_anchors = false;  // replay without the measurements to anchors the CSV lacks
  bool tof_from_tag = false;  // --tof-lever-arm: kept for old command lines (it is the default)
  bool no_tof_lever_arm = false;  // take each ToF reading as the tag's height, as the firmware does
  double tof_below_origin_m = 0.0;  // the ToF's origin below the body origin (part of the lever arm)
  std::optional<double> twr_offset_m;  // unset: the profile's (landloc: kLpsTwrOffsetM, stock: 0)
  std::string profile = "landloc";  // est::EstimatorProfile by name
  bool flying_from_tof = false;  // the flying state from the ToF height (logs without sys.isFlying)
  bool keep_partial = false;  // a log cut short: replay the intact prefix with a warning
  double range_bias_prior_m = 0.0;  // prior mean of every range bias, after the --twr-offset correction
  double range_bias_std_m = est::BiasStateConfig{}.range_std_m;
  double range_bias_walk = est::BiasStateConfig{}.range_random_walk;
};

int replay_command(const std::string& log_path, const std::string& anchors_path, const std::string& tag_offset,
                   bool init_from_truth, const ReplayFeatures& features, const std::string& out_dir, bool figures) {
  eval::ReplayConfig cfg;
  est::EstimatorProfile profile = est::EstimatorProfile::Landloc;
  if (!est::parse_estimator_profile(features.profile.c_str(), &profile)) {
    return fail("--profile: unknown profile '" + features.profile +
                "' (landloc, crazyflie-stock, crazyflie-general-purpose)");
  }
  cfg.use_profile(profile);
  cfg.estimator.bias.accel = features.accel_bias;
  cfg.estimator.bias.range = features.range_bias;
  cfg.estimator.bias.range_prior_m = static_cast<float>(features.range_bias_prior_m);
  cfg.estimator.bias.range_std_m = static_cast<float>(features.range_bias_std_m);
  cfg.estimator.bias.range_random_walk = static_cast<float>(features.range_bias_walk);
  if (features.full_accel) cfg.use_full_accelerometer();
  if (features.flying_from_tof) cfg.flying = eval::ReplayConfig::Flying::FromTof;
  if (features.tof_from_tag) cfg.tof_from_tag = true;
  if (features.no_tof_lever_arm) cfg.tof_from_tag = false;
  cfg.tof_below_origin_m = features.tof_below_origin_m;
  if (features.twr_offset_m) cfg.twr_offset_m = static_cast<float>(*features.twr_offset_m);
  cfg.drop_unknown_anchors = features.drop_unknown_anchors;
  std::string error;
  if (!eval::load_anchors_csv(anchors_path, &cfg.anchors, &error)) return fail(error);
  if (!tag_offset.empty()) {
    double x = 0, y = 0, z = 0;
    char tail = 0;
    if (std::sscanf(tag_offset.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3 || !std::isfinite(x + y + z)) {
      return fail("--tag-offset: expected x,y,z in metres, got '" + tag_offset + "'");
    }
    cfg.tag_offset_m = {x, y, z};
  }
  cfg.init_from_truth = init_from_truth;
  io::ReadOptions read_options;
  read_options.keep_partial = features.keep_partial;
  const auto read = io::read_usd_log_file(log_path, read_options);
  if (!read.ok() && (!features.keep_partial || read.log.record_count() == 0)) {
    return fail(log_path + ": " + read.error.message +
                (features.keep_partial ? " (nothing intact to replay)" : " (--keep-partial replays the intact prefix)"));
  }
  if (!read.ok()) {
    std::fprintf(stderr, "landloc: WARNING: %s: %s; replaying the %zu intact records before it\n", log_path.c_str(),
                 read.error.message.c_str(), read.log.record_count());
  }
  const eval::ReplayResult r = eval::replay_log(read.log, cfg);
  if (!r.error.empty()) return fail(log_path + ": " + r.error);
  nlohmann::json j;
  j["log"] = log_path;
  j["mode"] = r.mode;
  j["profile"] = est::to_string(cfg.profile);
  if (!read.ok()) {  // --keep-partial on a damaged log: where it was cut and what was kept
    j["truncated"] = {{"error", read.error.message}, {"records_kept", read.log.record_count()}};
  } else {
    j["truncated"] = nullptr;
  }
  j["init_from_truth"] = init_from_truth;
  j["features"] = {{"accel_bias", features.accel_bias},
                   {"range_bias", features.range_bias},
                   {"range_bias_prior_m", features.range_bias ? nlohmann::json(features.range_bias_prior_m) : nlohmann::json()},
                   {"range_bias_std_m", features.range_bias ? nlohmann::json(features.range_bias_std_m) : nlohmann::json()},
                   {"range_bias_walk_m_per_sqrt_s", features.range_bias ? nlohmann::json(features.range_bias_walk) : nlohmann::json()},
                   {"tof_from_tag", cfg.tof_from_tag},
                   {"tof_below_origin_m", cfg.tof_below_origin_m},
                   {"twr_offset_m", r.mode == "twr" ? nlohmann::json(cfg.twr_offset_m) : nlohmann::json()},
                   {"motion_model", cfg.flying == eval::ReplayConfig::Flying::Never || !cfg.estimator.use_flying_model ? "full_accelerometer"
                                  : r.flying_from_log                           ? "the log's flying state"
                                  : cfg.flying == eval::ReplayConfig::Flying::FromTof ? "flying state from the ToF height"
                                                                                : "thrust_axis"}};
  if (features.accel_bias) {
    j["estimated_bias"]["accel_mps2"] = {r.accel_bias_mps2.x(), r.accel_bias_mps2.y(), r.accel_bias_mps2.z()};
  }
  if (cfg.flying == eval::ReplayConfig::Flying::FromTof) {
    // The changes the ToF height gave, [log time s, flying].
    j["flying_from_tof"] = nlohmann::json::array();
    const uint64_t t0 = read.log.record_count() > 0 && !r.flying_from_tof.empty() ? r.flying_from_tof.front().t_us : 0;
    for (const auto& c : r.flying_from_tof) j["flying_from_tof"].push_back({static_cast<double>(c.t_us - t0) * 1e-6, c.flying});
  }
  for (const auto& [id, b] : r.range_bias_m) j["estimated_bias"]["range_m"][std::to_string(id)] = b;
  j["per_anchor"] = per_anchor_json(read.log, cfg, r);
  for (const auto& [id, p] : cfg.anchors) j["anchors_m"][std::to_string(id)] = {p.x(), p.y(), p.z()};  // for `view`
  if (r.evaluated > 0) {
    j["rmse_m"] = {{"3d", r.rmse_3d_m}, {"xy", r.rmse_xy_m}, {"z", r.rmse_z_m}};
  } else {
    j["rmse_m"] = nullptr;  // no estPose in the log: nothing to compare with
  }
  j["samples"] = r.evaluated;
  if (features.drop_unknown_anchors) {
    j["unknown_anchors"] = {{"ids", r.unknown_anchor_ids}, {"measurements_dropped", r.dropped_unknown_anchor}};
  }
  const char* names[] = {"range", "flow", "tof", "tdoa", "at_rest"};
  for (int s = 0; s < est::kSourceCount; ++s) {
    j["rejected"][names[s]] = r.rejected[s];
    j["fused"][names[s]] = r.fused[s];
  }
  std::ostringstream csv;
  csv.precision(6);
  csv << std::fixed << "t,truth_x,truth_y,truth_z,est_x,est_y,est_z,sp_x,sp_y,sp_z\n";
  for (const auto& smp : r.samples) {
    csv << smp.t_s << ',' << smp.truth.x() << ',' << smp.truth.y() << ',' << smp.truth.z() << ',' << smp.estimate.x()
        << ',' << smp.estimate.y() << ',' << smp.estimate.z() << ",,,\n";
  }
  if (!app::make_directory(out_dir, &error) ||
      !app::write_file_atomically(out_dir + "/summary.json", j.dump(2) + "\n", &error) ||
      !app::write_file_atomically(out_dir + "/replay.csv", csv.str(), &error)) {
    return fail(error);
  }
  std::printf("%s (%s): %zu samples, RMSE 3d %.3f m, xy %.3f m, z %.3f m -> %s\n", log_path.c_str(), r.mode.c_str(),
              r.evaluated, r.rmse_3d_m, r.rmse_xy_m, r.rmse_z_m, out_dir.c_str());
  if (figures) {
    const std::string cmd = "/usr/bin/python3 " + std::string(LANDLOC_SOURCE_DIR) + "/tools/plot_trajectory.py " + out_dir +
                            "/replay.csv " + out_dir + "/replay.png --title \"replay: estimate vs mocap\"";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "landloc: NOTICE: figure not drawn (needs matplotlib)\n");
  }
  return 0;
}

struct PaperValue {
  sim::System system;
  int n;
  double l_rmse_cm;
};
// REFERENCE.md §1 (paper Fig. 5A); LPS measured with 8 MDs only.
constexpr PaperValue kPaper[] = {{sim::System::IdealLanding, 4, 15.3},     {sim::System::IdealLanding, 8, 19.7},
                                 {sim::System::AutomaticLanding, 4, 20.0}, {sim::System::AutomaticLanding, 8, 24.2},
                                 {sim::System::SelfLocalizing, 4, 27.8},   {sim::System::SelfLocalizing, 8, 36.4},
                                 {sim::System::Lps, 8, 10.3}};

const char* paper_cell(sim::System s, int n) {
  static thread_local char buf[16];
  for (const auto& p : kPaper) {
    if (p.system == s && p.n == n) {
      std::snprintf(buf, sizeof buf, "%.1f", p.l_rmse_cm);
      return buf;
    }
  }
  return "—";
}

int reproduce_command(const std::string& out_dir, int repetitions, double circle_s, int jobs, bool figures,
                      bool stock_flying_switch, const std::vector<std::string>& only_systems, const std::string& profile_name) {
  if (repetitions < 1 || repetitions > 100) return fail("--repetitions must be within 1..100");
  est::EstimatorProfile profile = est::EstimatorProfile::Landloc;
  if (!est::parse_estimator_profile(profile_name.c_str(), &profile)) {
    return fail("--profile: unknown profile '" + profile_name +
                "' (landloc, crazyflie-stock, crazyflie-general-purpose)");
  }
  if (circle_s < 5 || circle_s > 600) return fail("--circle-s must be within 5..600");
  // Self-surveying (issue 15) last: the paper's four systems' rows stay as they were.
  const sim::System systems[] = {sim::System::IdealLanding, sim::System::AutomaticLanding, sim::System::SelfLocalizing,
                                 sim::System::Lps, sim::System::SelfSurveying};
  for (const auto& name : only_systems) {
    sim::System s;
    if (!sim::parse_system(name, &s)) return fail("--systems: unknown system '" + name + "'");
  }
  // Under another profile than landloc's the default is the paper's four systems: self-surveying
  // (not the paper's) needs landloc's zero-velocity update, its waiting ADs standing with the motors
  // off (on crazyflie-stock, 20 seeds: landing error 3.0 m, one seed's survey fails); `--systems
  // self-surveying` still runs it.
  const auto selected = [&](sim::System s) {
    if (only_systems.empty()) return s != sim::System::SelfSurveying || profile == est::EstimatorProfile::Landloc;
    return std::find(only_systems.begin(), only_systems.end(), sim::to_string(s)) != only_systems.end();
  };
  const int counts[] = {4, 8};
  struct Job {
    sim::System system;
    int n;
    int rep;
  };
  std::vector<Job> work;
  for (auto s : systems) {
    if (!selected(s)) continue;
    for (int n : counts) {
      for (int r = 0; r < repetitions; ++r) work.push_back({s, n, r});
    }
  }
  std::vector<std::optional<app::RunMetrics>> metrics(work.size());
  std::vector<std::string> errors(work.size());
  std::atomic<size_t> done{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<sim::MdOutcome> figure_md;  // Fig. 6A: an automatic-landing MD, first repetition
  app::run_parallel(work.size(), jobs, [&](size_t k) {
    sim::MissionConfig c;
    c.system = work[k].system;
    c.mission_drones = work[k].n;
    c.seed = 1 + static_cast<uint64_t>(work[k].rep);  // the same seeds for every system
    c.circle_duration_s = circle_s;
    c.stock_flying_switch = stock_flying_switch;
    c.md_estimator = c.ad_estimator = profile;  // every drone on the one profile
    const sim::MissionResult r = sim::run_mission(c);
    metrics[k] = app::measure(r, &errors[k]);
    const size_t d = ++done;
    std::lock_guard<std::mutex> lock(print);
    if (work[k].system == sim::System::AutomaticLanding && work[k].n == 4 && work[k].rep == 0 && !r.mds.empty()) {
      figure_md = r.mds[0];  // the circle only, as in the paper's Fig. 6A
      std::erase_if(figure_md->log, [&](const sim::DroneSample& x) { return x.t_s < r.circle_from_s || x.t_s > r.circle_to_s; });
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r[%2zu/%zu] %-17s N=%d rep %d: %s   (%.0f s)", d, work.size(), sim::to_string(work[k].system),
                 work[k].n, work[k].rep + 1,
                 metrics[k] ? ("l-RMSE " + std::to_string(metrics[k]->l_rmse_m).substr(0, 5) + " m").c_str()
                            : ("FAILED: " + errors[k]).c_str(),
                 el);
  });
  std::fprintf(stderr, "\n");

  nlohmann::json rows = nlohmann::json::array();
  if (profile != est::EstimatorProfile::Landloc) std::printf("\nevery drone on the estimator profile %s\n", est::to_string(profile));
  std::printf("\n%-18s %3s | %-16s %6s | %-14s | %-14s | %-12s | %-9s | %-8s\n", "system", "MDs", "l-RMSE (cm)", "paper",
              "c-RMSE (cm)", "landing (cm)", "shift (cm)", "round(ms)", "MD UWB W");
  size_t k = 0;
  int failures = 0;
  for (auto s : systems) {
    if (!selected(s)) continue;
    for (int n : counts) {
      std::vector<app::RunMetrics> runs;
      for (int r = 0; r < repetitions; ++r, ++k) {
        if (metrics[k]) {
          runs.push_back(*metrics[k]);
        } else {
          ++failures;
          std::fprintf(stderr, "%s N=%d rep %d failed: %s\n", sim::to_string(s), n, r + 1, errors[k].c_str());
        }
      }
      if (runs.empty()) continue;
      nlohmann::json row = app::aggregate(s, n, runs);
      row["estimator_profile"] = est::to_string(profile);
      rows.push_back(row);
      const auto cm = [](const nlohmann::json& v) {
        char b[32];
        if (v.is_null()) return std::string("—");
        std::snprintf(b, sizeof b, "%5.1f ± %4.1f", 100 * v["mean"].get<double>(), 100 * v["std"].get<double>());
        return std::string(b);
      };
      std::printf("%-18s %3d | %-16s %6s | %-14s | %-14s | %-12s | %9.1f | %8.3f\n", sim::to_string(s), n,
                  cm(row["l_rmse_m"]).c_str(), paper_cell(s, n), cm(row["c_rmse_m"]).c_str(),
                  cm(row["landing_error_m"]).c_str(), cm(row["shift_m"]).c_str(),
                  1e3 * row["round_period_s"].get<double>(), row["md_uwb_power_w"]["mean"].get<double>());
    }
  }
  std::printf("paper: landing error automatic 24.2 cm, self-localizing 38.2 cm; c-RMSE 9.4–9.7 cm (4 MDs), 11–12.1 cm "
              "(8 MDs); round 48 / 96 ms; MD UWB 342 mW (8 MDs); ASL 5.7 s\n");
  std::string error;
  if (!app::make_directory(out_dir, &error)) return fail(error);
  const nlohmann::json results = {
      {"rows", rows}, {"stock_flying_switch", stock_flying_switch}, {"estimator_profile", est::to_string(profile)}};
  if (!app::write_file_atomically(out_dir + "/results.json", results.dump(2) + "\n", &error)) return fail(error);
  if (figure_md &&
      !app::write_file_atomically(out_dir + "/trajectory_automatic_md0.csv", app::trajectory_csv(*figure_md), &error)) {
    return fail(error);
  }
  std::printf("wrote %s/results.json\n", out_dir.c_str());
  if (figures) {
    const std::string tools = std::string(LANDLOC_SOURCE_DIR) + "/tools";
    const std::string cmd1 = "/usr/bin/python3 " + tools + "/plot_results.py " + out_dir + "/results.json " + out_dir;
    const std::string cmd2 = "/usr/bin/python3 " + tools + "/plot_trajectory.py " + out_dir +
                             "/trajectory_automatic_md0.csv " + out_dir + "/fig6a_trajectory.png";
    if (std::system(cmd1.c_str()) != 0 || std::system(cmd2.c_str()) != 0) {
      std::fprintf(stderr, "landloc: NOTICE: figures not drawn (needs /usr/bin/python3 with matplotlib: scripts/setup.sh)\n");
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"landloc: infrastructure-free UWB localization of a nano-drone swarm, in simulation"};
  app.require_subcommand(1);
  std::string scenario, out = "out";
  auto* run = app.add_subcommand("run", "run one scenario (YAML) and write its outputs");
  run->add_option("scenario", scenario, "scenario file (YAML)")->required();
  run->add_option("--out", out, "output directory")->required();
  bool usd_logs = false;
  run->add_flag("--usd-logs", usd_logs, "also write each MD's sensor streams as a Crazyflie uSD log");
  int repetitions = 5, jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double circle_s = 30.0;
  bool no_figures = false;
  auto* rep = app.add_subcommand("reproduce", "the paper's matrix: 3 systems + LPS (+ self-surveying), 4 and 8 MDs, repetitions");
  rep->add_option("--out", out, "output directory")->required();
  rep->add_option("--repetitions", repetitions, "repetitions per cell (paper: 5)");
  rep->add_option("--circle-s", circle_s, "circle duration, s (paper: 30)");
  rep->add_option("--jobs", jobs, "missions run in parallel");
  rep->add_flag("--no-figures", no_figures, "skip the matplotlib figures");
  std::vector<std::string> only_systems;
  rep->add_option("--systems", only_systems, "run only these systems (default: all, the paper's four and self-surveying)")
      ->delimiter(',');
  bool flying_switch = false;
  rep->add_flag("--stock-flying-switch", flying_switch,
                "every drone's EKF switches motion model on a supervisor-like flying detector, as the stock Crazyflie");
  std::string reproduce_profile = "landloc";
  rep->add_option("--profile", reproduce_profile,
                  "every drone's estimator profile: landloc (default), crazyflie-stock, crazyflie-general-purpose");
  std::string log_path, anchors_path, tag_offset;
  bool init_from_truth = false;
  auto* replay = app.add_subcommand("replay", "run core's EKF offline over a Crazyflie uSD log");
  replay->add_option("log", log_path, "uSD event log")->required();
  replay->add_option("--anchors", anchors_path, "anchor positions, CSV id,x,y,z (m)")->required();
  replay->add_option("--tag-offset", tag_offset, "tag antenna in the body frame, x,y,z (m)");
  replay->add_flag("--init-from-truth", init_from_truth, "start the EKF at the first mocap pose");
  ReplayFeatures features;
  replay->add_option("--profile", features.profile,
                     "estimator profile: landloc (default), crazyflie-stock, crazyflie-general-purpose");
  replay->add_flag("--accel-bias", features.accel_bias, "estimate an accelerometer bias (z only with the thrust-axis model)");
  replay->add_flag("--range-bias", features.range_bias, "estimate a range bias per anchor (TWR: +b, TDoA: +b1 - b0)");
  replay->add_option("--range-bias-prior", features.range_bias_prior_m,
                     "prior mean of each range bias after the --twr-offset correction, m (default 0)");
  replay->add_option("--range-bias-std", features.range_bias_std_m, "prior sigma of each range bias, m");
  replay->add_option("--range-bias-walk", features.range_bias_walk, "random walk of each range bias, m per sqrt(s)");
  replay->add_flag("--tof-lever-arm", features.tof_from_tag,
                   "add the tag antenna's height above the body origin (--tag-offset z) to each ToF reading (the default)");
  replay->add_flag("--no-tof-lever-arm", features.no_tof_lever_arm,
                   "take each ToF reading as the tag antenna's height (the stock firmware's way)");
  replay->add_option("--tof-below-origin", features.tof_below_origin_m,
                     "the ToF's origin below the body origin, m, added to the lever arm (default 0; the UTIL flights' "
                     "mocap gives 0.032)");
  replay->add_option("--twr-offset", features.twr_offset_m,
                     "TWR range offset, m, removed from every logged distance (default -0.26: the LPS TWR offset of "
                     "the static-LOS anchor pairs; stock profiles 0)");
  replay->add_flag("--keep-partial", features.keep_partial,
                   "a log cut short or damaged: replay the records before the damage, with a warning (summary.json: truncated)");
  replay->add_flag("--flying-from-tof", features.flying_from_tof,
                   "switch the motion model on a flying state read from the ToF height (for logs without one)");
  replay->add_flag("--full-accel", features.full_accel, "full-accelerometer motion model instead of the thrust-axis one");
  replay->add_flag("--drop-unknown-anchors", features.drop_unknown_anchors,
                   "replay without the measurements to anchor ids the anchors file lacks (default: name them, exit 2)");
  replay->add_option("--out", out, "output directory")->required();
  replay->add_flag("--no-figures", no_figures, "skip the figure");
  app::FaultsOptions faults;
  faults.jobs = jobs;
  auto* fc = app.add_subcommand("faults", "fault scenarios (a directory of YAML) against their twins (fault-free; for an attacker, attacker-free)");
  fc->add_option("dir", faults.scenario_dir, "directory of fault scenarios (e.g. scenarios/faults)")->required();
  fc->add_option("--out", faults.out_dir, "output directory (faults.json)")->required();
  fc->add_option("--repetitions", faults.repetitions, "seeds per scenario (the file's seed, +1, …)");
  fc->add_option("--jobs", faults.jobs, "missions run in parallel");
  fc->add_option("--ranging-mode", faults.ranging_mode,
                 "run every scenario in this ranging mode (tdma-twr, broadcast-twr, tdoa) or in each (all)");
  app::RatesOptions rates;
  rates.jobs = jobs;
  auto* rc = app.add_subcommand("rates", "what the MDs' update rate costs (ideal landing, 4/8/16 MDs, channel variants)");
  rc->add_option("--out", rates.out_dir, "output directory (rates.json)")->required();
  rc->add_option("--repetitions", rates.repetitions, "seeds per cell (1, 2, …)");
  rc->add_option("--jobs", rates.jobs, "missions run in parallel");
  app::HoldoutOptions holdout;
  holdout.jobs = jobs;
  holdout.data_dir = std::string(LANDLOC_SOURCE_DIR) + "/../shared/data";
  auto* hc = app.add_subcommand("holdout", "leave-one-log-out choice of replay settings over the shared UTIL logs, "
                                           "next to the stock profiles (holdout.json)");
  hc->add_option("--data", holdout.data_dir, "shared/data directory (util/ inside)");
  hc->add_option("--out", holdout.out_dir, "output directory (holdout.json)")->required();
  hc->add_option("--jobs", holdout.jobs, "replays run in parallel");
  std::string view_dir;
  auto* vc = app.add_subcommand("view", "write DIR/view.html: a 3D viewer (browser, offline) of a run or replay output");
  vc->add_option("dir", view_dir, "output directory of `landloc run` or `landloc replay`")->required();
  app::SweepOptions sweep;
  auto* sc = app.add_subcommand("sweep", "a study: every cell of GRID.yaml (base scenario x varied keys x seeds), resumable");
  sc->add_option("grid", sweep.grid_path, "grid file (YAML: base, vary, seeds)")->required();
  sc->add_option("--out", sweep.out_dir, "sweep directory (sweep.json, cells/<id>.json)")->required();
  sc->add_option("--shard", sweep.shard, "run shard I of N (0 <= I < N): the cells k with k mod N = I");
  sc->add_option("--jobs", sweep.jobs, "missions run in parallel");
  app::MergeOptions merge;
  auto* mc = app.add_subcommand("merge", "a sweep's cells (from one or more directories) -> TABLE.csv, TABLE.json, figures");
  mc->add_option("dirs", merge.dirs, "sweep directories (shards)")->required();
  mc->add_option("--out", merge.table, "table path without extension")->required();
  bool merge_no_figures = false;
  mc->add_flag("--no-figures", merge_no_figures, "skip the matplotlib figures");
  app::ScaleOptions scale;
  scale.jobs = jobs;
  auto* scl = app.add_subcommand("scale", "ranging modes (tdma-twr, broadcast-twr, tdoa) × 4 … 128 MDs, automatic landing");
  scl->add_option("--out", scale.out_dir, "output directory (scale.json)")->required();
  scl->add_option("--repetitions", scale.repetitions, "seeds per cell (1, 2, …)");
  scl->add_option("--circle-s", scale.circle_s, "circle duration, s");
  scl->add_option("--max-mds", scale.max_mission_drones, "largest swarm (rows 4, 8, … up to it)");
  scl->add_option("--mode", scale.modes, "fly only these ranging modes (repeatable; default: all three)");
  scl->add_option("--jobs", scale.jobs, "missions run in parallel");
  CLI11_PARSE(app, argc, argv);
  if (*scl) return app::scale_command(scale);
  if (*vc) return app::view_command(view_dir);
  if (*sc) return app::sweep_command(sweep);
  merge.figures = !merge_no_figures;
  if (*mc) return app::merge_command(merge);
  if (*fc) return app::faults_command(faults);
  if (*rc) return app::rates_command(rates);
  if (*hc) return app::holdout_command(holdout);
  if (*run) return run_command(scenario, out, usd_logs);
  if (*replay) return replay_command(log_path, anchors_path, tag_offset, init_from_truth, features, out, !no_figures);
  return reproduce_command(out, repetitions, circle_s, jobs, !no_figures, flying_switch, only_systems, reproduce_profile);
}
