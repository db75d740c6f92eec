// SPDX-License-Identifier: MIT
#include "eval/sweep_grid.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/scenario.hpp"

namespace landloc::eval {
namespace {

std::string at(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1);
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// The base scenario of one cell, freshly loaded (each cell's document is edited in place).
struct Base {
  std::string file;  // where its nodes come from, for errors
  std::string text;  // the whole document that holds it
  bool inline_in_grid = false;
  YAML::Node load() const {
    YAML::Node doc = YAML::Load(text);
    if (inline_in_grid) return doc["base"];
    return doc;
  }
};

// Sets a dotted key ("channel.packet_loss") of a scenario document to `value`.
void set_key(YAML::Node doc, const std::string& dotted, const YAML::Node& value) {
  YAML::Node n = doc;
  size_t from = 0;
  for (size_t dot = dotted.find('.'); dot != std::string::npos; from = dot + 1, dot = dotted.find('.', from)) {
    YAML::Node child = n[dotted.substr(from, dot - from)];
    n.reset(child);  // rebinds; `n = child` would assign the child's value to n
  }
  n[dotted.substr(from)] = value;
}

bool covers(const std::string& varied, const std::string& key) {
  return key == varied || key.rfind(varied + ".", 0) == 0 || varied.rfind(key + ".", 0) == 0;
}

}  // namespace

std::string fnv1a_hex(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64-bit offset basis and prime
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string canonical_value(const std::string& scalar) {
  long long i = 0;
  const char* b = scalar.data();
  const char* e = b + scalar.size();
  if (auto [p, ec] = std::from_chars(b, e, i); ec == std::errc() && p == e) return std::to_string(i);
  double d = 0;
  if (auto [p, ec] = std::from_chars(b, e, d); ec == std::errc() && p == e && std::isfinite(d)) {
    char out[32];
    const auto r = std::to_chars(out, out + sizeof out, d);  // shortest text that reads back as d
    return std::string(out, r.ptr);
  }
  bool v = false;
  if (YAML::convert<bool>::decode(YAML::Node(scalar), v)) return v ? "true" : "false";
  return scalar;
}

bool parse_shard(const std::string& text, int* index, int* count, std::string* error) {
  const size_t slash = text.find('/');
  int i = -1, n = 0;
  const auto number = [](const std::string& s, int* out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
    return !s.empty() && ec == std::errc() && p == s.data() + s.size();
  };
  if (slash == std::string::npos || !number(text.substr(0, slash), &i) || !number(text.substr(slash + 1), &n) || n < 1 ||
      n > 100000 || i < 0 || i >= n) {
    *error = "--shard: expected I/N with 0 <= I < N (e.g. 0/2, or $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), got '" +
             text + "'";
    return false;
  }
  *index = i;
  *count = n;
  return true;
}

SweepGridResult parse_sweep_grid(const std::string& yaml_text, const std::string& file_name, const std::string& base_dir) {
  SweepGridResult r;
  const auto fail = [&](const std::string& where, const std::string& what) {
    r.error = where + ": " + what;
    return r;
  };
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return fail(file_name + ":" + std::to_string(e.mark.line + 1), std::string("not valid YAML: ") + e.msg);
  }
  if (!root.IsMap()) return fail(file_name + ":1", "a grid must be a map of keys (base, vary, seeds)");
  std::map<std::string, int> seen;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) return fail(at(file_name, kv.first), "(key): a key must be a name");
    const std::string k = kv.first.Scalar();
    if (k != "base" && k != "vary" && k != "seeds") return fail(at(file_name, kv.first), k + ": unknown key (known: base, vary, seeds)");
    if (!seen.emplace(k, kv.first.Mark().line + 1).second) return fail(at(file_name, kv.first), k + ": given twice");
  }

  // The base scenario, checked alone first: its errors name its own file.
  Base base;
  const YAML::Node b = root["base"];
  if (!b) return fail(file_name + ":1", "base: missing (a scenario file, or a scenario map)");
  if (b.IsScalar()) {
    namespace fs = std::filesystem;
    const fs::path p = fs::path(b.Scalar()).is_absolute() ? fs::path(b.Scalar()) : fs::path(base_dir) / b.Scalar();
    std::ifstream f(p);
    if (!f) return fail(at(file_name, b), "base: cannot open the scenario file '" + p.string() + "'");
    std::stringstream ss;
    ss << f.rdbuf();
    base.file = p.string();
    base.text = ss.str();
  } else if (b.IsMap()) {
    base.file = file_name;
    base.text = yaml_text;
    base.inline_in_grid = true;
  } else {
    return fail(at(file_name, b), "base: must be a scenario file name or a scenario map");
  }
  YAML::Node base_doc;
  try {
    base_doc = base.load();
  } catch (const YAML::Exception& e) {
    return fail(base.file + ":" + std::to_string(e.mark.line + 1), std::string("not valid YAML: ") + e.msg);
  }
  const auto in_base = [&](const std::string&, int line) { return base.file + ":" + std::to_string(line); };
  if (const sim::ScenarioResult s = sim::parse_scenario_document(base_doc, in_base); !s.ok) {
    r.error = s.error;
    return r;
  }

  // The varied keys and their values.
  SweepGrid& g = r.grid;
  std::map<std::string, int> key_line;
  if (const YAML::Node v = root["vary"]) {
    if (!v.IsMap()) return fail(at(file_name, v), "vary: must be a map of scenario keys to lists of values");
    for (const auto& kv : v) {
      if (!kv.first.IsScalar()) return fail(at(file_name, kv.first), "vary.(key): a key must be a name");
      const std::string k = kv.first.Scalar();
      const std::string name = "vary." + k;
      if (k == "seed") return fail(at(file_name, kv.first), name + ": seeds are given by `seeds:`, not varied");
      if (k.empty() || k.front() == '.' || k.back() == '.' || k.find("..") != std::string::npos) {
        return fail(at(file_name, kv.first), name + ": not a dotted scenario key (e.g. channel.packet_loss)");
      }
      for (const auto& other : g.keys) {
        if (covers(other, k)) return fail(at(file_name, kv.first), name + ": overlaps vary." + other);
      }
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        return fail(at(file_name, kv.second), name + ": must be a non-empty list of values");
      }
      std::vector<std::string> canon;
      for (const auto& x : kv.second) {
        const std::string c = x.IsScalar() ? canonical_value(x.Scalar()) : emit(x);
        for (const auto& seen_value : canon) {
          if (seen_value == c) return fail(at(file_name, x), name + ": value " + c + " given twice");
        }
        canon.push_back(c);
      }
      g.keys.push_back(k);
      g.values.push_back(canon);
      key_line[k] = kv.first.Mark().line + 1;
    }
  }

  // The seeds: a list, or {first, count}.
  const YAML::Node sd = root["seeds"];
  if (!sd) return fail(file_name + ":1", "seeds: missing (a list of seeds, or {first: 1, count: 10})");
  const auto seed_of = [&](const YAML::Node& n, const std::string& name, long long lo, long long hi, long long* out) {
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, *out) || *out < lo || *out > hi) {
      r.error = at(file_name, n) + ": " + name + ": must be an integer within [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]";
      return false;
    }
    return true;
  };
  constexpr long long kMaxSeed = (1ll << 62);
  if (sd.IsSequence() && sd.size() > 0) {
    for (const auto& x : sd) {
      long long s = 0;
      if (!seed_of(x, "seeds", 0, kMaxSeed, &s)) return r;
      for (uint64_t other : g.seeds) {
        if (other == static_cast<uint64_t>(s)) return fail(at(file_name, x), "seeds: " + std::to_string(s) + " given twice");
      }
      g.seeds.push_back(static_cast<uint64_t>(s));
    }
  } else if (sd.IsMap()) {
    for (const auto& kv : sd) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(key)";
      if (k != "first" && k != "count") return fail(at(file_name, kv.first), "seeds." + k + ": unknown key (known: first, count)");
    }
    long long first = 1, count = 0;
    if (!sd["count"]) return fail(at(file_name, sd), "seeds.count: missing");
    if (sd["first"] && !seed_of(sd["first"], "seeds.first", 0, kMaxSeed, &first)) return r;
    if (!seed_of(sd["count"], "seeds.count", 1, 1000000, &count)) return r;
    for (long long s = 0; s < count; ++s) g.seeds.push_back(static_cast<uint64_t>(first + s));
  } else {
    return fail(at(file_name, sd), "seeds: must be a non-empty list of integers or {first, count}");
  }

  // The cells: every one is a whole scenario, parsed as a scenario file would be.
  const auto locate = [&](const std::string& key, int line) {
    for (const auto& k : g.keys) {
      if (covers(k, key)) return file_name + ":" + std::to_string(line > 0 ? line : key_line[k]);
    }
    if (key == "seed") return file_name + ":" + std::to_string(sd.Mark().line + 1);
    return base.file + ":" + std::to_string(line);
  };
  size_t total = g.seeds.size();
  for (const auto& v : g.values) total *= v.size();
  if (total > 10000000) return fail(file_name + ":1", "the grid has " + std::to_string(total) + " cells (at most 10 000 000)");
  std::set<std::string> ids;
  std::vector<size_t> pick(g.keys.size(), 0);
  for (size_t n = 0; n < total; ++n) {
    size_t rest = n / g.seeds.size();
    for (size_t a = g.keys.size(); a-- > 0;) {
      pick[a] = rest % g.values[a].size();
      rest /= g.values[a].size();
    }
    SweepCell cell;
    cell.seed = g.seeds[n % g.seeds.size()];
    // A fresh copy of the grid and of the base per cell: assigning a node of one document into
    // another joins their node stores in yaml-cpp, so reusing one grid document for every cell
    // would copy a growing store each time (quadratic). The copies keep the files' line marks.
    const YAML::Node grid_doc = YAML::Load(yaml_text);
    YAML::Node doc = base.inline_in_grid ? YAML::Node(grid_doc["base"]) : base.load();
    std::string canon, describe;
    for (size_t a = 0; a < g.keys.size(); ++a) {
      try {
        set_key(doc, g.keys[a], grid_doc["vary"][g.keys[a]][pick[a]]);
      } catch (const YAML::Exception&) {  // a part of the path is a value, not a section
        return fail(file_name + ":" + std::to_string(key_line[g.keys[a]]), "vary." + g.keys[a] + ": not a scenario key");
      }
      cell.values.push_back(g.values[a][pick[a]]);
      canon += g.keys[a] + "=" + g.values[a][pick[a]] + "\n";
      describe += g.keys[a] + "=" + g.values[a][pick[a]] + ", ";
    }
    doc["seed"] = cell.seed;
    canon += "seed=" + std::to_string(cell.seed) + "\n";
    const sim::ScenarioResult s = sim::parse_scenario_document(doc, locate);
    if (!s.ok) {
      r.error = s.error + " (in the cell " + describe + "seed=" + std::to_string(cell.seed) + ")";
      return r;
    }
    cell.config = s.config;
    cell.id = fnv1a_hex(canon);
    if (!ids.insert(cell.id).second) return fail(file_name + ":1", "two cells hash to the id " + cell.id + " (rename a value)");
    g.cells.push_back(std::move(cell));
  }
  std::string all = "base=" + emit(base_doc) + "\n";
  for (size_t a = 0; a < g.keys.size(); ++a) {
    all += g.keys[a] + "=";
    for (const auto& v : g.values[a]) all += v + "\x1f";
    all += "\n";
  }
  for (uint64_t s : g.seeds) all += std::to_string(s) + ",";
  g.fingerprint = fnv1a_hex(all);
  r.ok = true;
  return r;
}

SweepGridResult load_sweep_grid(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    SweepGridResult r;
    r.error = path + ": cannot open the grid file";
    return r;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_sweep_grid(ss.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace landloc::eval
