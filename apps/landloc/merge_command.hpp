// SPDX-License-Identifier: MIT
// `landloc merge DIR... --out TABLE`: the cells of one sweep, from one or several directories
// (shards run anywhere), → TABLE.csv and TABLE.json (a row per cell in grid order: id, the varied
// values, seed, every scalar metric of `run`'s summary, error) and TABLE_figures/<metric>.png
// against the first varied key (tools/plot_sweep.py). The table depends only on the cells, so
// merging shards gives the bytes of the unsharded sweep's merge.
#pragma once

#include <string>
#include <vector>

namespace landloc::app {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string table;  // path without extension ("study" → study.csv, study.json, study_figures/)
  bool figures = true;
};

// 0: merged; 2: not one sweep, a cell missing or unreadable (nothing written).
int merge_command(const MergeOptions& options);

}  // namespace landloc::app
