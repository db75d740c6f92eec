// SPDX-License-Identifier: MIT
// Writes a UsdLog as a Crazyflie uSD event log, format version 2 (whatever version it was read
// from): header from its definitions, the records in record_order(), CRC-32 at the end. A log
// read from a version-2 file is written back byte for byte. Never throws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/usd_log.hpp"

namespace landloc::io {

// Replaces `out` with the file's bytes.
Error encode_usd_log(const UsdLog& log, std::vector<uint8_t>& out);
// Atomic: writes a temporary file beside `path` (mode 0644), flushes it to disk, renames it over
// `path`. On failure `path` is untouched and the temporary file removed.
Error write_usd_log_file(const UsdLog& log, const std::filesystem::path& path);

}  // namespace landloc::io
