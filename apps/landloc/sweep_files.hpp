// SPDX-License-Identifier: MIT
// The files of a sweep directory, shared by `landloc sweep` (writes) and `landloc merge` (reads):
//   DIR/sweep.json        the manifest: the grid's fingerprint, keys, values, seeds and every cell
//                         (id, values, seed) in grid order; the same bytes from every shard
//   DIR/cells/<id>.json   one cell: its values, seed and `run`'s summary (or the error)
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "eval/sweep_grid.hpp"

namespace landloc::app {

nlohmann::json sweep_manifest(const eval::SweepGrid& grid);
std::string sweep_cell_path(const std::string& dir, const std::string& id);
// A canonical value as JSON: a number, true/false, or the text.
nlohmann::json typed_value(const std::string& canonical);

}  // namespace landloc::app
