// SPDX-License-Identifier: MIT
// `landloc scale --out DIR`: ranging that scales (issue 14, item 7). Automatic landing, each
// ranging mode, 4 … 128 mission-drones, seeds 1 … repetitions: l-RMSE, measurements fused per
// second per MD (ranges or TDoAs), position updates per second (a full anchor set of ranges, or
// M − 1 TDoAs), MD and AD UWB power. DIR/scale.json; progress on stderr; table on stdout.
#pragma once

#include <string>
#include <vector>

namespace landloc::app {

struct ScaleOptions {
  std::string out_dir;
  int repetitions = 5;
  double circle_s = 30.0;           // the paper's circle
  int max_mission_drones = 128;     // rows 4, 8, … up to this
  std::vector<std::string> modes;   // ranging modes to fly (names); empty: all three
  int jobs = 1;
};

// 0: done; 2: bad options, a failed mission or an unwritable output (message on stderr).
int scale_command(const ScaleOptions& options);

}  // namespace landloc::app
