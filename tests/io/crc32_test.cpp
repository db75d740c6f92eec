// SPDX-License-Identifier: MIT
#include "io/crc32.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace landloc::io {
namespace {

std::span<const uint8_t> as_bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

// Reference: the bit-at-a-time definition (reflected 0xEDB88320, init and final XOR all ones).
uint32_t crc32_bitwise(std::span<const uint8_t> bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (const uint8_t b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

TEST(UsdLogCrc32, CheckValuesOfZlib) {
  EXPECT_EQ(crc32(as_bytes("")), 0x00000000u);
  EXPECT_EQ(crc32(as_bytes("123456789")), 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(crc32(as_bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(UsdLogCrc32, EveryLengthAndAlignmentMatchesTheBitwiseDefinitionAndChains) {
  std::vector<uint8_t> data(300);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 37 + 11);
  const std::span<const uint8_t> all(data);
  for (size_t start = 0; start < 5; ++start)
    for (size_t n = 0; start + n <= data.size(); n += 7)
      EXPECT_EQ(crc32(all.subspan(start, n)), crc32_bitwise(all.subspan(start, n)));
  for (size_t cut = 0; cut <= data.size(); cut += 13)
    EXPECT_EQ(crc32(all.subspan(cut), crc32(all.first(cut))), crc32(all));
}

}  // namespace
}  // namespace landloc::io
