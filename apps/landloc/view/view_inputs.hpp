// SPDX-License-Identifier: MIT
// What `landloc view DIR` reads: the outputs of `landloc run` (summary.json, md<j>.csv,
// ranges.csv) or of `landloc replay` (summary.json, replay.csv), checked strictly (a missing
// file, a wrong header, a short row, a field that is no number, time running backwards: an error
// naming file, line and column) and turned into the JSON the browser viewer reads. Every sample is
// kept: the viewer decimates on load, the file stays the full record.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace landloc::app::view {

struct Inputs {
  std::string kind;  // "run" or "replay"
  std::string data_json;  // {"format":1,"kind":…,"summary":…,"anchors":[…],"drones":[…],"ranges":{…}}
  size_t drones = 0;  // mission-drones (run) or 1 (replay)
  size_t anchors = 0;
  size_t samples = 0;  // trajectory rows over all drones
  size_t ranges = 0;
  double t_begin_s = 0, t_end_s = 0;
  std::string description;  // e.g. "automatic-landing, 4 MDs" or "replay of LOG (TDoA3)"
};

// nullopt and *error = "PATH[:LINE]: what is wrong" when DIR is not a readable run or replay output.
std::optional<Inputs> read_inputs(const std::string& dir, std::string* error);

}  // namespace landloc::app::view
