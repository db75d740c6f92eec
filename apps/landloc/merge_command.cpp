// SPDX-License-Identifier: MIT
#include "apps/landloc/merge_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/landloc/output_files.hpp"
#include "apps/landloc/sweep_files.hpp"

namespace landloc::app {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "landloc merge: %s\n", message.c_str());
  return 2;
}

bool read_all(const std::string& path, std::string* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::stringstream ss;
  ss << f.rdbuf();
  *out = ss.str();
  return true;
}

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The summary's keys that are settings, not measurements.
bool is_metric(const std::string& key, const nlohmann::json& v) {
  return key != "mission_drones" && (v.is_number() || v.is_null());
}

}  // namespace

int merge_command(const MergeOptions& o) {
  if (o.dirs.empty()) return fail("no sweep directory given");
  std::string table = o.table;
  if (table.size() > 4 && (table.ends_with(".csv") || table.ends_with(".json"))) table = table.substr(0, table.rfind('.'));

  // One sweep: every directory's manifest is the same bytes.
  std::string manifest_text;
  for (const auto& d : o.dirs) {
    std::string m;
    if (!read_all(d + "/sweep.json", &m)) return fail(d + "/sweep.json: cannot read (not a sweep directory?)");
    if (manifest_text.empty()) {
      manifest_text = m;
    } else if (m != manifest_text) {
      return fail(d + "/sweep.json: another sweep than " + o.dirs.front() + "'s (base, keys, values or seeds differ)");
    }
  }
  const nlohmann::json manifest = nlohmann::json::parse(manifest_text, nullptr, false);
  if (manifest.is_discarded() || manifest.value("format", "") != "landloc-sweep-1") {
    return fail(o.dirs.front() + "/sweep.json: not a landloc sweep manifest");
  }
  const std::vector<std::string> keys = manifest["keys"].get<std::vector<std::string>>();

  // Every cell from whichever directory holds it.
  std::vector<nlohmann::json> cells;
  size_t missing = 0;
  std::string first_missing;
  for (const auto& c : manifest["cells"]) {
    const std::string id = c["id"].get<std::string>();
    std::string text;
    bool found = false;
    for (const auto& d : o.dirs) {
      if (read_all(sweep_cell_path(d, id), &text)) {
        found = true;
        break;
      }
    }
    if (!found) {
      if (missing++ == 0) first_missing = id;
      continue;
    }
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || j.value("id", "") != id) return fail("cells/" + id + ".json: not a cell of this sweep");
    cells.push_back(std::move(j));
  }
  if (missing > 0) {
    return fail(std::to_string(missing) + " of " + std::to_string(manifest["cells"].size()) +
                " cells are not written yet (first: cells/" + first_missing + ".json); run the missing shards (a rerun skips what is written)");
  }

  // The metric columns: every scalar metric any cell's summary has, in the summary's key order.
  std::set<std::string> metric_set;
  for (const auto& c : cells) {
    if (!c["summary"].is_object()) continue;
    for (const auto& [k, v] : c["summary"].items()) {
      if (is_metric(k, v)) metric_set.insert(k);
    }
  }
  const std::vector<std::string> metrics(metric_set.begin(), metric_set.end());

  std::ostringstream csv;
  csv << "id";
  for (const auto& k : keys) csv << ',' << csv_field(k);
  csv << ",seed";
  for (const auto& m : metrics) csv << ',' << m;
  csv << ",error\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : cells) {
    nlohmann::json row;
    row["id"] = c["id"];
    csv << c["id"].get<std::string>();
    for (const auto& k : keys) {
      csv << ',' << csv_field(c["values"][k]);
      row["values"][k] = c["values"][k];
    }
    csv << ',' << c["seed"].dump();
    row["seed"] = c["seed"];
    for (const auto& m : metrics) {
      const nlohmann::json v = c["summary"].is_object() && c["summary"].contains(m) ? c["summary"][m] : nlohmann::json();
      csv << ',' << csv_field(v);
      row["metrics"][m] = v;
    }
    const nlohmann::json err = c.contains("error") ? c["error"] : nlohmann::json();
    csv << ',' << csv_field(err) << '\n';
    row["error"] = err;
    rows.push_back(row);
  }
  const nlohmann::json out = {{"fingerprint", manifest["fingerprint"]}, {"keys", keys},       {"values", manifest["values"]},
                              {"seeds", manifest["seeds"]},             {"metrics", metrics}, {"rows", rows}};
  std::string error;
  const std::filesystem::path parent = std::filesystem::path(table).parent_path();
  if ((!parent.empty() && !make_directory(parent.string(), &error)) ||
      !write_file_atomically(table + ".csv", csv.str(), &error) ||
      !write_file_atomically(table + ".json", out.dump(1) + "\n", &error)) {
    return fail(error);
  }
  std::printf("%zu cells, %zu metrics -> %s.csv, %s.json\n", cells.size(), metrics.size(), table.c_str(), table.c_str());
  if (o.figures) {
    const std::string cmd = "/usr/bin/python3 " + std::string(LANDLOC_SOURCE_DIR) + "/tools/plot_sweep.py '" + table +
                            ".json' '" + table + "_figures'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "landloc merge: NOTICE: figures not drawn (needs /usr/bin/python3 with matplotlib: scripts/setup.sh)\n");
    }
  }
  return 0;
}

}  // namespace landloc::app
