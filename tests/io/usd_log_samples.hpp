// SPDX-License-Identifier: MIT
// Shared by the io tests: a small log that uses every type character, and bit-exact comparisons.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "io/usd_log.hpp"
#include "io/usd_log_writer.hpp"

namespace landloc::io::testing {

inline uint64_t bits_of(double v) { return std::bit_cast<uint64_t>(v); }

// Four event types (one per id range, one without variables), 40 records interleaved, with the
// extremes of every integer type and special floats (−0, ±inf, subnormals, NaN payloads).
inline UsdLog sample_log() {
  UsdLog log;
  EXPECT_FALSE(
      log.add_event({9, "estTDOA", {{"idA", VarType::U8}, {"idB", VarType::U8}, {"distanceDiff", VarType::F32}}}));
  EXPECT_FALSE(log.add_event({300,
                              "allInts",
                              {{"u8", VarType::U8},
                               {"s8", VarType::I8},
                               {"u16", VarType::U16},
                               {"s16", VarType::I16},
                               {"u32", VarType::U32},
                               {"s32", VarType::I32}}}));
  EXPECT_FALSE(log.add_event({0, "empty", {}}));
  EXPECT_FALSE(log.add_event({7, "floats", {{"half", VarType::F16}, {"single", VarType::F32}}}));
  const double inf = std::numeric_limits<double>::infinity();
  const double quiet_nan_payload = std::bit_cast<double>(uint64_t{0x7FF8'1234'5000'0000});
  const double signalling_nan = std::bit_cast<double>(uint64_t{0xFFF0'0000'2000'0000});  // float sNaN 0xFF800001
  const double floats[][2] = {{0.0, -0.0},
                              {1.0, 3.14159274101257324},
                              {65504.0, -inf},
                              {std::ldexp(1.0, -24), std::ldexp(1.0, -149)},
                              {-inf, signalling_nan},
                              {quiet_nan_payload, quiet_nan_payload},
                              {-2.5, 1e38}};
  uint64_t t = 16'956'877;
  for (int k = 0; k < 10; ++k) {
    const double kd = k;
    EXPECT_FALSE(log.append(9, t += 1000, {kd, static_cast<double>((k + 3) % 8), -0.125 * kd}));
    EXPECT_FALSE(
        log.append(300, t += 7,
                   {k % 2 ? 255.0 : 0.0, k % 2 ? -128.0 : 127.0, k % 2 ? 65535.0 : 0.0, k % 2 ? -32768.0 : 32767.0,
                    k % 2 ? 4294967295.0 : kd, k % 2 ? -2147483648.0 : 2147483647.0}));
    if (k % 3 == 0) {
      EXPECT_FALSE(log.append(0, t += 1, {}));
    }
    const size_t f = static_cast<size_t>(k) % std::size(floats);
    EXPECT_FALSE(log.append(7, k == 9 ? std::numeric_limits<uint64_t>::max() : t += 3, {floats[f][0], floats[f][1]}));
  }
  return log;
}

inline std::vector<uint8_t> encoded(const UsdLog& log) {
  std::vector<uint8_t> bytes;
  EXPECT_FALSE(encode_usd_log(log, bytes));
  return bytes;
}

// Byte offset of every record in the encoded file, then the end of the data.
inline std::vector<size_t> record_offsets(const UsdLog& log) {
  std::vector<size_t> offsets{log.header_size()};
  for (const uint16_t index : log.record_order())
    offsets.push_back(offsets.back() + log.events()[index].def().record_size(log.version()));
  return offsets;
}

// `part` holds the definitions of `full` and exactly its first `records` records, bit for bit.
inline void expect_prefix(const UsdLog& part, const UsdLog& full, size_t records) {
  ASSERT_EQ(part.events().size(), full.events().size());
  ASSERT_EQ(part.record_count(), records);
  std::vector<size_t> per_event(full.events().size(), 0);
  for (size_t r = 0; r < records; ++r) {
    EXPECT_EQ(part.record_order()[r], full.record_order()[r]);
    ++per_event[full.record_order()[r]];
  }
  for (size_t e = 0; e < full.events().size(); ++e) {
    const EventLog& a = part.events()[e];
    const EventLog& b = full.events()[e];
    EXPECT_EQ(a.id(), b.id());
    EXPECT_EQ(a.name(), b.name());
    ASSERT_EQ(a.def().variables.size(), b.def().variables.size());
    for (size_t v = 0; v < a.def().variables.size(); ++v) {
      EXPECT_EQ(a.def().variables[v].name, b.def().variables[v].name);
      EXPECT_EQ(a.def().variables[v].type, b.def().variables[v].type);
    }
    ASSERT_EQ(a.size(), per_event[e]) << a.name();
    for (size_t r = 0; r < a.size(); ++r) {
      EXPECT_EQ(a.timestamps_us()[r], b.timestamps_us()[r]);
      for (size_t v = 0; v < a.def().variables.size(); ++v)
        EXPECT_EQ(bits_of(a.value(r, v)), bits_of(b.value(r, v))) << a.name() << " record " << r << " variable " << v;
    }
  }
}

inline void expect_same_log(const UsdLog& a, const UsdLog& b) { expect_prefix(a, b, b.record_count()); }

}  // namespace landloc::io::testing
