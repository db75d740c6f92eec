// SPDX-License-Identifier: MIT
// `landloc rates --out OUT`: what the mission-drones' update rate costs. The paper (§V-A) finds
// the l-RMSE 21–31 % higher with 8 MDs than with 4 and blames the TDMA round, which halves each
// MD's ranging rate; the simulator, with its channel calibrated on the real recordings, finds no
// such cost. This runs ideal landing (no landing error to hide the effect) with 4, 8 and 16 MDs,
// under the calibrated channel and under variants that make the range error whiter or remove its
// slow in-flight part, so the table shows what kind of error an update-rate cost needs. Table on
// stdout and OUT/rates.json.
#pragma once

#include <string>

namespace landloc::app {

struct RatesOptions {
  std::string out_dir;
  int repetitions = 6;  // seeds 1 … repetitions
  int jobs = 1;
};

// 0: done; 2: bad options or an unwritable output (message on stderr).
int rates_command(const RatesOptions& options);

}  // namespace landloc::app
