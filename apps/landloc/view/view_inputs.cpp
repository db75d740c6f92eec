// SPDX-License-Identifier: MIT
#include "apps/landloc/view/view_inputs.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace landloc::app::view {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The columns of apps/landloc/experiment.cpp's writers (and of replay.csv, which has no setpoint).
const std::vector<std::string> kTrajectoryHeader = {"t",     "truth_x", "truth_y", "truth_z", "est_x",
                                                    "est_y", "est_z",   "sp_x",    "sp_y",    "sp_z"};
const std::vector<std::string> kRangesHeader = {"t",        "md",       "anchor",     "range_m",    "anchor_x",
                                                "anchor_y", "anchor_z", "md_truth_x", "md_truth_y", "md_truth_z"};

bool read_text(const std::string& path, std::string* text, std::string* error) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    *error = path + ": missing";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) {
    *error = path + ": cannot read";
    return false;
  }
  *text = s.str();
  return true;
}

// Column-major numbers; an empty field (allowed only where `may_be_empty`) and "nan" read as NaN.
struct Table {
  std::vector<std::vector<double>> columns;
  size_t rows = 0;
};

bool read_csv(const std::string& path, const std::vector<std::string>& header, const std::vector<bool>& may_be_empty,
              Table* table, std::string* error) {
  std::string text;
  if (!read_text(path, &text, error)) return false;
  table->columns.assign(header.size(), {});
  table->rows = 0;
  size_t pos = 0, line_no = 0;
  std::vector<std::string_view> fields;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fields.clear();
    for (size_t b = 0;;) {
      const size_t c = line.find(',', b);
      fields.push_back(line.substr(b, c == std::string_view::npos ? std::string_view::npos : c - b));
      if (c == std::string_view::npos) break;
      b = c + 1;
    }
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      std::string want, got(line);
      for (const auto& h : header) want += (want.empty() ? "" : ",") + h;
      if (got != want) {
        *error = where + "header is '" + got + "', expected '" + want + "'";
        return false;
      }
      continue;
    }
    if (line.empty() && pos >= text.size()) break;  // the final newline
    if (fields.size() != header.size()) {
      *error = where + std::to_string(fields.size()) + (fields.size() == 1 ? " field" : " fields") + ", expected " +
               std::to_string(header.size());
      return false;
    }
    for (size_t k = 0; k < fields.size(); ++k) {
      const std::string_view f = fields[k];
      double v = kNaN;
      if (f.empty()) {
        if (!may_be_empty[k]) {
          *error = where + header[k] + " is empty";
          return false;
        }
      } else {
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size()) {
          *error = where + header[k] + ": '" + std::string(f) + "' is not a number";
          return false;
        }
      }
      table->columns[k].push_back(v);
    }
    ++table->rows;
  }
  if (line_no == 0) {
    *error = path + ": empty (no header)";
    return false;
  }
  return true;
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";  // a diverged estimate; JSON has no NaN
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  out.append(buf, r.ptr);
}

void append_column(std::string& out, const std::vector<double>& c) {
  out += '[';
  for (size_t i = 0; i < c.size(); ++i) {
    if (i) out += ',';
    append_number(out, c[i]);
  }
  out += ']';
}

// Three columns as one flat [x0,y0,z0,x1,…] array, or null when every value is missing.
void append_points(std::string& out, const Table& t, size_t first) {
  bool any = false;
  for (size_t i = 0; i < t.rows && !any; ++i) any = std::isfinite(t.columns[first][i]);
  if (!any) {
    out += "null";
    return;
  }
  out += '[';
  for (size_t i = 0; i < t.rows; ++i) {
    for (size_t k = 0; k < 3; ++k) {
      if (i || k) out += ',';
      append_number(out, t.columns[first + k][i]);
    }
  }
  out += ']';
}

bool check_trajectory(const std::string& path, const Table& t, bool needs_setpoint, std::string* error) {
  if (t.rows == 0) {
    *error = path + ": no samples";
    return false;
  }
  for (size_t i = 0; i < t.rows; ++i) {
    const double ti = t.columns[0][i];
    const std::string where = path + ":" + std::to_string(i + 2) + ": ";
    if (!std::isfinite(ti)) {
      *error = where + "t is not finite";
      return false;
    }
    if (i > 0 && ti < t.columns[0][i - 1]) {
      *error = where + "t goes back in time (rows must be in time order)";
      return false;
    }
    for (size_t k = 7; needs_setpoint && k < 10; ++k) {
      if (!std::isfinite(t.columns[k][i])) {
        *error = where + kTrajectoryHeader[k] + " is not finite";
        return false;
      }
    }
  }
  return true;
}

void append_drone(std::string& out, const std::string& name, const Table& t, const nlohmann::json& detail) {
  out += "{\"name\":" + nlohmann::json(name).dump();
  const auto late = detail.find("joined_late");
  out += ",\"joined_late\":" + std::string(late != detail.end() && late->is_boolean() && late->get<bool>() ? "true" : "false");
  out += ",\"evaluation_window_s\":";
  const auto w = detail.find("evaluation_window_s");
  out += (w != detail.end() && w->is_array() && w->size() == 2 && (*w)[0].is_number() && (*w)[1].is_number()) ? w->dump()
                                                                                                             : "null";
  out += ",\"t\":";
  append_column(out, t.columns[0]);
  out += ",\"truth\":";
  append_points(out, t, 1);
  out += ",\"estimate\":";
  append_points(out, t, 4);
  out += ",\"setpoint\":";
  append_points(out, t, 7);
  out += '}';
}

bool read_summary(const std::string& path, nlohmann::json* j, std::string* error) {
  std::string text;
  if (!read_text(path, &text, error)) return false;
  *j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j->is_discarded()) {
    *error = path + ": not valid JSON";
    return false;
  }
  if (!j->is_object()) {
    *error = path + ": not a JSON object";
    return false;
  }
  return true;
}

bool is_point(const nlohmann::json& v) {
  if (!v.is_array() || v.size() != 3) return false;
  for (const auto& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) return false;
  }
  return true;
}

struct Anchor {
  nlohmann::json announced, landed = nullptr, target = nullptr;
  bool failed = false;
};

std::string anchors_json(const std::map<int, Anchor>& anchors) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& [id, x] : anchors) {
    a.push_back({{"id", id}, {"announced", x.announced}, {"landed", x.landed}, {"target", x.target}, {"failed", x.failed}});
  }
  return a.dump();
}

void extend_time(const Table& t, Inputs* in) {
  in->t_begin_s = std::min(in->t_begin_s, t.columns[0].front());
  in->t_end_s = std::max(in->t_end_s, t.columns[0].back());
  in->samples += t.rows;
}

std::optional<Inputs> read_run(const std::string& dir, std::string* error) {
  Inputs in;
  in.kind = "run";
  in.t_begin_s = std::numeric_limits<double>::infinity();
  in.t_end_s = -in.t_begin_s;
  const std::string summary_path = dir + "/summary.json";
  nlohmann::json summary;
  if (!read_summary(summary_path, &summary, error)) return std::nullopt;
  const auto n_it = summary.find("mission_drones");
  if (n_it == summary.end() || !n_it->is_number_integer() || n_it->get<int64_t>() < 1 || n_it->get<int64_t>() > 4096) {
    *error = summary_path + ": mission_drones: missing or not a count of drones";
    return std::nullopt;
  }
  const auto n = static_cast<size_t>(n_it->get<int64_t>());
  const auto system = summary.find("system");
  if (system == summary.end() || !system->is_string()) {
    *error = summary_path + ": system: missing or not a string";
    return std::nullopt;
  }
  std::map<int, Anchor> anchors;
  const auto a_it = summary.find("anchors");
  if (a_it == summary.end() || !a_it->is_array()) {
    *error = summary_path + ": anchors: missing or not an array";
    return std::nullopt;
  }
  for (size_t i = 0; i < a_it->size(); ++i) {
    const auto& a = (*a_it)[i];
    const std::string where = summary_path + ": anchors[" + std::to_string(i) + "]";
    if (!a.is_object() || !is_point(a.value("announced", nlohmann::json())) || !is_point(a.value("landed", nlohmann::json())) ||
        !is_point(a.value("target", nlohmann::json())) || !a.value("failed", nlohmann::json()).is_boolean()) {
      *error = where + ": expected announced, landed and target as [x, y, z] and failed as a boolean";
      return std::nullopt;
    }
    anchors[static_cast<int>(i)] = {a["announced"], a["landed"], a["target"], a["failed"].get<bool>()};  // id = AD index
  }
  const nlohmann::json details = summary.value("mission_drones_detail", nlohmann::json::array());

  std::string drones = "[";
  const std::vector<bool> trajectory_optional(kTrajectoryHeader.size(), false);
  for (size_t j = 0; j < n; ++j) {
    const std::string path = dir + "/md" + std::to_string(j) + ".csv";
    Table t;
    if (!read_csv(path, kTrajectoryHeader, trajectory_optional, &t, error) || !check_trajectory(path, t, true, error)) {
      return std::nullopt;
    }
    extend_time(t, &in);
    if (j) drones += ',';
    append_drone(drones, "MD" + std::to_string(j), t,
                 details.is_array() && j < details.size() && details[j].is_object() ? details[j] : nlohmann::json::object());
  }
  drones += ']';

  const std::string ranges_path = dir + "/ranges.csv";
  Table r;
  if (!read_csv(ranges_path, kRangesHeader, std::vector<bool>(kRangesHeader.size(), false), &r, error)) return std::nullopt;
  for (size_t i = 0; i < r.rows; ++i) {
    const std::string where = ranges_path + ":" + std::to_string(i + 2) + ": ";
    for (size_t k = 0; k < kRangesHeader.size(); ++k) {
      if (!std::isfinite(r.columns[k][i])) {
        *error = where + kRangesHeader[k] + " is not finite";
        return std::nullopt;
      }
    }
    const double md = r.columns[1][i], anchor = r.columns[2][i];
    if (md != std::floor(md) || md < 0 || md >= static_cast<double>(n)) {
      *error = where + "md " + nlohmann::json(md).dump() + " is not one of the " + std::to_string(n) + " MDs";
      return std::nullopt;
    }
    if (anchor != std::floor(anchor) || anchor < 0 || anchor > 65535) {
      *error = where + "anchor is not an anchor id";
      return std::nullopt;
    }
    // LPS anchors are not in summary.json: their (fixed) positions come with the ranges.
    auto [it, added] = anchors.try_emplace(static_cast<int>(anchor));
    if (added) it->second.announced = {r.columns[4][i], r.columns[5][i], r.columns[6][i]};
  }
  in.drones = n;
  in.anchors = anchors.size();
  in.ranges = r.rows;
  in.description = system->get<std::string>() + ", " + std::to_string(n) + (n == 1 ? " MD" : " MDs");

  std::string& out = in.data_json;
  out = "{\"format\":1,\"kind\":\"run\",\"summary\":" + summary.dump() + ",\"anchors\":" + anchors_json(anchors) +
        ",\"drones\":" + drones + ",\"ranges\":{\"t\":";
  append_column(out, r.columns[0]);
  out += ",\"md\":";
  append_column(out, r.columns[1]);
  out += ",\"anchor\":";
  append_column(out, r.columns[2]);
  out += ",\"range\":";
  append_column(out, r.columns[3]);
  out += ",\"anchor_pos\":";
  append_points(out, r, 4);
  out += ",\"md_pos\":";
  append_points(out, r, 7);
  out += "}}";
  return in;
}

std::optional<Inputs> read_replay(const std::string& dir, std::string* error) {
  Inputs in;
  in.kind = "replay";
  const std::string summary_path = dir + "/summary.json";
  nlohmann::json summary;
  if (!read_summary(summary_path, &summary, error)) return std::nullopt;
  const auto mode = summary.find("mode");
  if (mode == summary.end() || !mode->is_string()) {
    *error = summary_path + ": mode: missing or not a string (is this a replay output?)";
    return std::nullopt;
  }
  std::map<int, Anchor> anchors;
  if (const auto a = summary.find("anchors_m"); a != summary.end()) {  // written by `replay` since the viewer
    if (!a->is_object()) {
      *error = summary_path + ": anchors_m: not an object of id: [x, y, z]";
      return std::nullopt;
    }
    for (const auto& [key, p] : a->items()) {
      int id = -1;
      const auto r = std::from_chars(key.data(), key.data() + key.size(), id);
      if (r.ec != std::errc() || r.ptr != key.data() + key.size() || id < 0 || !is_point(p)) {
        *error = summary_path + ": anchors_m: '" + key + "': expected an id and [x, y, z]";
        return std::nullopt;
      }
      anchors[id].announced = p;
    }
  }
  const std::string path = dir + "/replay.csv";
  std::vector<bool> optional(kTrajectoryHeader.size(), true);  // mocap truth or estimate may be missing
  optional[0] = false;
  Table t;
  if (!read_csv(path, kTrajectoryHeader, optional, &t, error) || !check_trajectory(path, t, false, error)) {
    return std::nullopt;
  }
  in.t_begin_s = t.columns[0].front();
  in.t_end_s = t.columns[0].back();
  in.samples = t.rows;
  in.drones = 1;
  in.anchors = anchors.size();
  const auto log_it = summary.find("log");
  const std::string log = log_it != summary.end() && log_it->is_string() ? log_it->get<std::string>() : "log";
  in.description = "replay of " + fs::path(log).filename().string() + " (" + mode->get<std::string>() + ")";
  std::string drone;
  nlohmann::json detail = nlohmann::json::object();
  append_drone(drone, fs::path(log).filename().string(), t, detail);
  in.data_json = "{\"format\":1,\"kind\":\"replay\",\"summary\":" + summary.dump() + ",\"anchors\":" + anchors_json(anchors) +
                 ",\"drones\":[" + drone + "],\"ranges\":null}";
  return in;
}

}  // namespace

std::optional<Inputs> read_inputs(const std::string& dir, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir + ": not a directory";
    return std::nullopt;
  }
  const bool run = fs::exists(dir + "/md0.csv", ec), replay = fs::exists(dir + "/replay.csv", ec);
  if (run && replay) {
    *error = dir + ": holds both md0.csv (a run) and replay.csv (a replay): view one output directory at a time";
    return std::nullopt;
  }
  if (!run && !replay) {
    *error = dir + ": neither a `landloc run` output (summary.json, md<j>.csv, ranges.csv) nor a `landloc replay` "
                   "output (summary.json, replay.csv)";
    return std::nullopt;
  }
  return run ? read_run(dir, error) : read_replay(dir, error);
}

}  // namespace landloc::app::view
