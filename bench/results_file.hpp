// SPDX-License-Identifier: MIT
// bench/results.json is shared by every bench: each one replaces its own top-level keys and keeps
// the others. Written atomically (temp file, then rename).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace landloc::bench {

// Merges `section`'s top-level keys into the JSON object at `path`; false (with a message on
// stderr) if the existing file is not a JSON object or cannot be written.
bool merge_results(const std::string& path, const nlohmann::json& section);

}  // namespace landloc::bench
