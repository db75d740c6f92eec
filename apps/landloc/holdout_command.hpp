// SPDX-License-Identifier: MIT
// `landloc holdout --out OUT`: leave-one-log-out over the shared UTIL logs (eval/replay_holdout):
// every candidate replay setting and both stock profiles replayed on the three logs in one run;
// per log, the setting chosen on the other two and its figure on this one, next to the stock
// profiles; the defaults the folds agree on. Table on stdout and OUT/holdout.json.
#pragma once

#include <string>

namespace landloc::app {

struct HoldoutOptions {
  std::string data_dir;  // shared/data (util/… inside)
  std::string out_dir;
  int jobs = 1;
};

// 0: done; 2: a log or survey that cannot be read, or an unwritable output (message on stderr).
int holdout_command(const HoldoutOptions& options);

}  // namespace landloc::app
