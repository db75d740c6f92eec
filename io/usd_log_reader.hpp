// SPDX-License-Identifier: MIT
// Reads a Crazyflie uSD event log, version 2 (version 1: uint32 millisecond timestamps, converted
// to µs). Never throws: every problem comes back as an Error naming the byte offset and what is
// wrong (io/usd_log.hpp lists the codes). A record whose id the header does not define ends the
// parse, since records carry no length and nothing after it can be trusted. When the CRC does not
// match and the records are also broken, the structural error is reported (it says where).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "io/usd_log.hpp"

namespace landloc::io {

struct ReadOptions {
  // On an error, also return what was parsed before it: the definitions read so far, the records
  // before the offending offset (for BadCrc: all records; MissingCrc: all, the last included).
  bool keep_partial = false;
};

struct ReadResult {
  UsdLog log;  // complete when ok(); with keep_partial the part before the error; else empty
  Error error;
  bool ok() const { return !error; }
};

ReadResult read_usd_log(std::span<const uint8_t> bytes, const ReadOptions& options = {});
ReadResult read_usd_log_file(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace landloc::io
