// SPDX-License-Identifier: MIT
// A study's grid (GRID.yaml) → its cells: a base scenario, the scenario keys to vary with their
// values, and the seeds. Every cell is a complete scenario checked by sim/scenario's parser, so a
// bad value is the same error as in a scenario file, naming the grid's file and line.
//
//   base: ../automatic_landing_4md.yaml   # a scenario file (relative to this file) or a scenario map
//   vary:                                 # dotted scenario keys, each with its list of values
//     mission_drones: [4, 8]
//     channel.packet_loss: [0.01, 0.1]
//   seeds: [1, 2]                         # or {first: 1, count: 50}
//
// Cells are the product of the lists (first key outermost, seeds innermost). A cell's id is a hash
// of its canonical values and seed only, so a shard, a rerun or another machine names and computes
// a cell identically; the grid's own hash guards a directory against a different study.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/mission.hpp"

namespace landloc::eval {

struct SweepCell {
  std::string id;                   // 16 hex digits
  std::vector<std::string> values;  // canonical text, one per varied key
  uint64_t seed = 0;
  sim::MissionConfig config;
};

struct SweepGrid {
  std::vector<std::string> keys;                 // the varied keys, as given
  std::vector<std::vector<std::string>> values;  // canonical values per key
  std::vector<uint64_t> seeds;
  std::string fingerprint;  // hash of the base scenario (canonical), the keys, values and seeds
  std::vector<SweepCell> cells;
};

struct SweepGridResult {
  bool ok = false;
  std::string error;  // "<file>:<line>: <key>: <what is wrong>"
  SweepGrid grid;
};

// `file_name` names the grid in errors; a relative `base:` path is read relative to `base_dir`.
SweepGridResult parse_sweep_grid(const std::string& yaml_text, const std::string& file_name, const std::string& base_dir);
SweepGridResult load_sweep_grid(const std::string& path);

// The canonical text of a scalar (integers and reals in shortest round-trip form, true/false,
// other text as written), so `0.10` and `0.1` are one cell.
std::string canonical_value(const std::string& scalar);

// "I/N" with 0 ≤ I < N: cell k belongs to shard k mod N. false and `error` on anything else.
bool parse_shard(const std::string& text, int* index, int* count, std::string* error);

// 64-bit FNV-1a, as 16 hex digits.
std::string fnv1a_hex(const std::string& bytes);

}  // namespace landloc::eval
