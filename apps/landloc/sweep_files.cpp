// SPDX-License-Identifier: MIT
#include "apps/landloc/sweep_files.hpp"

#include <charconv>

namespace landloc::app {

nlohmann::json sweep_manifest(const eval::SweepGrid& grid) {
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& c : grid.cells) cells.push_back({{"id", c.id}, {"values", c.values}, {"seed", c.seed}});
  return {{"format", "landloc-sweep-1"},
          {"fingerprint", grid.fingerprint},
          {"keys", grid.keys},
          {"values", grid.values},
          {"seeds", grid.seeds},
          {"cells", cells}};
}

std::string sweep_cell_path(const std::string& dir, const std::string& id) { return dir + "/cells/" + id + ".json"; }

nlohmann::json typed_value(const std::string& canonical) {
  const char* b = canonical.data();
  const char* e = b + canonical.size();
  long long i = 0;
  if (auto [p, ec] = std::from_chars(b, e, i); ec == std::errc() && p == e) return i;
  double d = 0;
  if (auto [p, ec] = std::from_chars(b, e, d); ec == std::errc() && p == e) return d;
  if (canonical == "true") return true;
  if (canonical == "false") return false;
  return canonical;
}

}  // namespace landloc::app
