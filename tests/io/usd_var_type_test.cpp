// SPDX-License-Identifier: MIT
#include "io/usd_var_type.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace landloc::io {
namespace {

TEST(UsdLogVarType, CharactersAndSizesOfTheFormat) {
  const char chars[] = {'B', 'b', 'H', 'h', 'I', 'i', 'f', 'e'};
  const size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 2};
  for (size_t k = 0; k < std::size(chars); ++k) {
    const std::optional<VarType> t = var_type_from_char(chars[k]);
    ASSERT_TRUE(t.has_value()) << chars[k];
    EXPECT_EQ(var_type_char(*t), chars[k]);
    EXPECT_EQ(var_type_size(*t), sizes[k]);
  }
  for (const char c : {'q', 'Q', 'd', 'c', 'x', '\0', ')'}) EXPECT_FALSE(var_type_from_char(c).has_value()) << c;
}

TEST(UsdLogVarType, IntegersAreLittleEndianAndSigned) {
  uint8_t b[4] = {0xFE, 0xFF, 0xFF, 0x7F};
  EXPECT_EQ(decode_value(VarType::U8, b), 254.0);
  EXPECT_EQ(decode_value(VarType::I8, b), -2.0);
  EXPECT_EQ(decode_value(VarType::U16, b), 65534.0);
  EXPECT_EQ(decode_value(VarType::I16, b), -2.0);
  EXPECT_EQ(decode_value(VarType::U32, b), 2147483646.0);
  EXPECT_EQ(decode_value(VarType::I32, b), 2147483646.0);
  encode_value(VarType::I32, -2147483648.0, b);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[3], 0x80);
  encode_value(VarType::U32, 4294967295.0, b);
  EXPECT_EQ(decode_value(VarType::U32, b), 4294967295.0);
}

TEST(UsdLogVarType, RepresentableIsTheIntegerRangeOfEachType) {
  EXPECT_TRUE(representable(VarType::U8, 255));
  EXPECT_FALSE(representable(VarType::U8, 256));
  EXPECT_FALSE(representable(VarType::U8, -1));
  EXPECT_TRUE(representable(VarType::I8, -128));
  EXPECT_FALSE(representable(VarType::I8, 128));
  EXPECT_FALSE(representable(VarType::I16, 1.5));
  EXPECT_TRUE(representable(VarType::U32, 4294967295.0));
  EXPECT_FALSE(representable(VarType::U32, 4294967296.0));
  EXPECT_FALSE(representable(VarType::I32, -2147483649.0));
  EXPECT_FALSE(representable(VarType::U16, std::nan("")));
  EXPECT_FALSE(representable(VarType::I32, std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(representable(VarType::F32, std::nan("")));
  EXPECT_TRUE(representable(VarType::F16, 1e300));
}

TEST(UsdLogVarType, HalfKnownValuesAndRoundingToNearestEven) {
  EXPECT_EQ(double_to_half_bits(1.0), 0x3C00);
  EXPECT_EQ(double_to_half_bits(-2.0), 0xC000);
  EXPECT_EQ(double_to_half_bits(65504.0), 0x7BFF);  // largest finite
  EXPECT_EQ(double_to_half_bits(65519.99), 0x7BFF);
  EXPECT_EQ(double_to_half_bits(65520.0), 0x7C00);               // tie between 65504 and 65536: to even, inf
  EXPECT_EQ(double_to_half_bits(std::ldexp(1.0, -14)), 0x0400);  // smallest normal
  EXPECT_EQ(double_to_half_bits(std::ldexp(1.0, -24)), 0x0001);  // smallest subnormal
  EXPECT_EQ(double_to_half_bits(std::ldexp(1.0, -25)), 0x0000);  // tie, to even
  EXPECT_EQ(double_to_half_bits(std::ldexp(1.5, -25)), 0x0001);
  EXPECT_EQ(double_to_half_bits(1.0 + std::ldexp(1.0, -11)), 0x3C00);      // tie, to even
  EXPECT_EQ(double_to_half_bits(1.0 + 3 * std::ldexp(1.0, -11)), 0x3C02);  // tie, to even (up)
  EXPECT_EQ(double_to_half_bits(std::ldexp(1023.5, -24)), 0x0400);         // subnormal rounds into normal
  EXPECT_EQ(double_to_half_bits(-0.0), 0x8000);
  EXPECT_EQ(double_to_half_bits(1e-300), 0x0000);
  EXPECT_EQ(double_to_half_bits(std::numeric_limits<double>::denorm_min()), 0x0000);
  EXPECT_EQ(half_bits_to_double(0x3555), 0.333251953125);
  EXPECT_EQ(half_bits_to_double(0x0001), std::ldexp(1.0, -24));
  EXPECT_EQ(half_bits_to_double(0xFC00), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(half_bits_to_double(0x7E00)));
}

TEST(UsdLogVarType, EveryHalfAndManyFloatBitPatternsSurviveTheDoubleBitExactly) {
  for (uint32_t h = 0; h <= 0xFFFF; ++h)
    ASSERT_EQ(double_to_half_bits(half_bits_to_double(static_cast<uint16_t>(h))), h) << std::hex << h;
  // Every exponent and sign with varied mantissas, signalling NaNs included.
  for (uint64_t k = 0; k < (uint64_t{1} << 32); k += 65537 * 3 + 2) {
    const auto f = static_cast<uint32_t>(k);
    ASSERT_EQ(double_to_float_bits(float_bits_to_double(f)), f) << std::hex << f;
  }
  for (const uint32_t f : {0x7F800001u, 0xFF800001u, 0x7FC00000u, 0x7FFFFFFFu, 0x00000001u, 0x80000000u})
    EXPECT_EQ(double_to_float_bits(float_bits_to_double(f)), f) << std::hex << f;
  EXPECT_EQ(double_to_float_bits(0.1), std::bit_cast<uint32_t>(0.1f));
}

}  // namespace
}  // namespace landloc::io
