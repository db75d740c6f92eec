// SPDX-License-Identifier: MIT
// `landloc sweep GRID.yaml --out DIR [--shard I/N] [--jobs K]`: the cells of a study grid
// (eval/sweep_grid.hpp), one mission each, written to DIR/cells/<id>.json (apps/landloc/sweep_files.hpp).
// Resumable: a cell already written is skipped. Shard I of N runs the cells k with k mod N = I.
#pragma once

#include <string>

namespace landloc::app {

struct SweepOptions {
  std::string grid_path;
  std::string out_dir;
  std::string shard = "0/1";
  int jobs = 1;
};

// 0: every cell of the shard is written; 1: some cell's mission failed (written with its error);
// 2: bad grid or options (nothing written).
int sweep_command(const SweepOptions& options);

}  // namespace landloc::app
