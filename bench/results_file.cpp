// SPDX-License-Identifier: MIT
#include "bench/results_file.hpp"

#include <cstdio>
#include <fstream>

namespace landloc::bench {

bool merge_results(const std::string& path, const nlohmann::json& section) {
  nlohmann::json all = nlohmann::json::object();
  if (std::ifstream in(path); in) {
    all = nlohmann::json::parse(in, nullptr, false);
    if (!all.is_object()) {
      std::fprintf(stderr, "%s: existing file is not a JSON object; not overwriting it\n", path.c_str());
      return false;
    }
  }
  for (const auto& [key, value] : section.items()) all[key] = value;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << all.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::fprintf(stderr, "%s: cannot rename into place\n", path.c_str());
    return false;
  }
  return true;
}

}  // namespace landloc::bench
