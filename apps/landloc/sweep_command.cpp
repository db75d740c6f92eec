// SPDX-License-Identifier: MIT
#include "apps/landloc/sweep_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "apps/landloc/experiment.hpp"
#include "apps/landloc/output_files.hpp"
#include "apps/landloc/parallel_runs.hpp"
#include "apps/landloc/sweep_files.hpp"
#include "eval/sweep_grid.hpp"

namespace landloc::app {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "landloc sweep: %s\n", message.c_str());
  return 2;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string duration(double s) {
  char b[32];
  if (s < 120) {
    std::snprintf(b, sizeof b, "%.0f s", s);
  } else if (s < 7200) {
    std::snprintf(b, sizeof b, "%.1f min", s / 60);
  } else {
    std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  }
  return b;
}

}  // namespace

int sweep_command(const SweepOptions& o) {
  int shard = 0, shards = 1;
  std::string error;
  if (!eval::parse_shard(o.shard, &shard, &shards, &error)) return fail(error);
  if (o.jobs < 1 || o.jobs > 1024) return fail("--jobs must be within 1..1024");
  const eval::SweepGridResult g = eval::load_sweep_grid(o.grid_path);
  if (!g.ok) return fail(g.error);  // nothing is written
  const eval::SweepGrid& grid = g.grid;

  // The manifest: the same bytes from every shard; a directory of another study is refused.
  const std::string manifest = sweep_manifest(grid).dump(1) + "\n";
  const std::string manifest_path = o.out_dir + "/sweep.json";
  if (std::filesystem::exists(manifest_path) && read_all(manifest_path) != manifest) {
    return fail(manifest_path + ": this directory holds another sweep (other base, keys, values or seeds); use a new --out");
  }
  if (!make_directory(o.out_dir + "/cells", &error) || !write_file_atomically(manifest_path, manifest, &error)) {
    return fail(error);
  }

  std::vector<size_t> todo;
  size_t in_shard = 0;
  for (size_t k = static_cast<size_t>(shard); k < grid.cells.size(); k += static_cast<size_t>(shards)) {
    ++in_shard;
    if (!std::filesystem::exists(sweep_cell_path(o.out_dir, grid.cells[k].id))) todo.push_back(k);
  }
  const size_t skipped = in_shard - todo.size();
  std::fprintf(stderr, "sweep %s: %zu cells, shard %d/%d has %zu (%zu already written), %d jobs\n", o.grid_path.c_str(),
               grid.cells.size(), shard, shards, in_shard, skipped, o.jobs);

  // Progress: a line per second at most; '\r' on a terminal, new lines in a log (Slurm, parallel).
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> done{0}, failed{0}, write_errors{0};
  std::mutex print;
  double last_print_s = -1;
  run_parallel(todo.size(), o.jobs, [&](size_t t) {
    const eval::SweepCell& cell = grid.cells[todo[t]];
    const sim::MissionResult r = sim::run_mission(cell.config);
    std::string why;
    const auto m = measure(r, &why);
    nlohmann::json j;
    j["id"] = cell.id;
    for (size_t a = 0; a < grid.keys.size(); ++a) j["values"][grid.keys[a]] = typed_value(cell.values[a]);
    j["seed"] = cell.seed;
    if (m) {
      j["summary"] = summary_json(r, *m);
    } else {
      j["summary"] = nullptr;
      j["error"] = why;
      ++failed;
    }
    std::string werr;
    if (!write_file_atomically(sweep_cell_path(o.out_dir, cell.id), j.dump(1) + "\n", &werr)) {
      ++write_errors;
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "%slandloc sweep: %s\n", tty ? "\n" : "", werr.c_str());
    }
    const size_t d = ++done;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(print);
    if (d == todo.size() || el - last_print_s >= 1.0) {
      last_print_s = el;
      const double rate = static_cast<double>(d) / std::max(el, 1e-9);
      std::fprintf(stderr, "%s[%zu/%zu] %.2f cells/s, %s elapsed, ETA %s%s", tty ? "\r" : "", skipped + d, in_shard, rate,
                   duration(el).c_str(), duration(static_cast<double>(todo.size() - d) / rate).c_str(), tty ? "   " : "\n");
    }
  });
  if (tty && !todo.empty()) std::fprintf(stderr, "\n");
  if (failed > 0) std::fprintf(stderr, "landloc sweep: %zu cells' missions failed (written with their error)\n", failed.load());
  if (write_errors > 0) return fail(std::to_string(write_errors.load()) + " cells could not be written");
  std::printf("shard %d/%d: %zu cells written, %zu were there -> %s\n", shard, shards, todo.size(), skipped, o.out_dir.c_str());
  return failed > 0 ? 1 : 0;
}

}  // namespace landloc::app
