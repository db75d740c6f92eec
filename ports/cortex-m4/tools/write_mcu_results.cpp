// SPDX-License-Identifier: MIT
// Merges the instruction counts measured by mcu_bench.sh into bench/results.json (other benches'
// keys are kept; atomic write through bench/results_file.hpp) and prints them as a table.
//   landloc_mcu_bench_results <results.json> <counts.txt> <method text>
// counts.txt: one "<key> <instructions>" per line.
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/results_file.hpp"

namespace {

constexpr double kCoreClockMhz = 168.0;  // STM32F405 on the Crazyflie 2.x

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <results.json> <counts.txt> <method>\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[2]);
  std::vector<std::pair<std::string, long long>> counts;
  std::string key;
  long long count = 0;
  while (in >> key >> count) counts.emplace_back(key, count);
  if (counts.empty()) {
    std::fprintf(stderr, "%s: no counts in %s\n", argv[0], argv[2]);
    return 1;
  }
  nlohmann::json instructions = nlohmann::json::object();
  nlohmann::json microseconds = nlohmann::json::object();
  std::printf("| operation | instructions | µs at %.0f MHz |\n|---|---:|---:|\n", kCoreClockMhz);
  for (const auto& [name, n] : counts) {
    instructions[name] = n;
    microseconds[name] = static_cast<double>(n) / kCoreClockMhz;
    std::printf("| %s | %lld | %.2f |\n", name.c_str(), n, static_cast<double>(n) / kCoreClockMhz);
  }
  const nlohmann::json section = {
      {"mcu_instructions", instructions},
      {"mcu_instructions_info",
       {{"method", argv[3]},
        {"us_at_168mhz", microseconds},
        {"us_assumes", "one instruction per cycle at 168 MHz; a real Cortex-M4 spends extra cycles on loads, "
                       "taken branches, divisions and flash wait states, so these are lower bounds"}}},
  };
  if (!landloc::bench::merge_results(argv[1], section)) return 1;
  std::printf("wrote %s (mcu_instructions)\n", argv[1]);
  return 0;
}
