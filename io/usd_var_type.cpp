// SPDX-License-Identifier: MIT
#include "io/usd_var_type.hpp"

#include <bit>
#include <cmath>

#include "io/little_endian.hpp"

namespace landloc::io {
namespace {

constexpr uint64_t kDoubleMantissaMask = (uint64_t{1} << 52) - 1;
constexpr int kDoubleExponentBias = 1023;

// value >> shift, rounded to nearest even on the bits shifted out. When an exponent field sits
// above the mantissa in `value`, a carry out of the mantissa bumps it (up to infinity).
uint64_t round_shift(uint64_t value, int shift) {
  if (shift <= 0) return value;
  if (shift > 63) return 0;
  const uint64_t kept = value >> shift;
  const uint64_t rest = value & ((uint64_t{1} << shift) - 1);
  const uint64_t half = uint64_t{1} << (shift - 1);
  return (rest > half || (rest == half && (kept & 1u))) ? kept + 1 : kept;
}

}  // namespace

std::optional<VarType> var_type_from_char(char c) {
  switch (c) {
    case 'B': return VarType::U8;
    case 'b': return VarType::I8;
    case 'H': return VarType::U16;
    case 'h': return VarType::I16;
    case 'I': return VarType::U32;
    case 'i': return VarType::I32;
    case 'f': return VarType::F32;
    case 'e': return VarType::F16;
    default: return std::nullopt;
  }
}

char var_type_char(VarType t) {
  constexpr char kChars[] = {'B', 'b', 'H', 'h', 'I', 'i', 'f', 'e'};
  return kChars[static_cast<size_t>(t)];
}

size_t var_type_size(VarType t) {
  constexpr size_t kSizes[] = {1, 1, 2, 2, 4, 4, 4, 2};
  return kSizes[static_cast<size_t>(t)];
}

double half_bits_to_double(uint16_t h) {
  const uint64_t sign = uint64_t{h} >> 15;
  const unsigned exponent = (h >> 10) & 0x1Fu;
  const uint64_t mantissa = h & 0x3FFu;
  double magnitude;
  if (exponent == 0x1F) {
    // Infinity or NaN: widen the bit pattern so double_to_half_bits gets the same bits back.
    return std::bit_cast<double>(sign << 63 | uint64_t{0x7FF} << 52 | mantissa << 42);
  } else if (exponent == 0) {
    magnitude = std::ldexp(static_cast<double>(mantissa), -24);  // subnormal: m · 2^-24
  } else {
    magnitude = std::ldexp(static_cast<double>(mantissa | 0x400u), static_cast<int>(exponent) - 25);
  }
  return sign ? -magnitude : magnitude;
}

uint16_t double_to_half_bits(double v) {
  const uint64_t bits = std::bit_cast<uint64_t>(v);
  const auto sign = static_cast<uint16_t>((bits >> 63) << 15);
  const int exponent = static_cast<int>((bits >> 52) & 0x7FFu);
  const uint64_t mantissa = bits & kDoubleMantissaMask;
  if (exponent == 0x7FF) {
    if (mantissa == 0) return static_cast<uint16_t>(sign | 0x7C00u);
    const uint64_t payload = mantissa >> 42;
    return static_cast<uint16_t>(sign | 0x7C00u | (payload != 0 ? payload : 0x200u));
  }
  const int e = exponent - kDoubleExponentBias;  // v = 1.mantissa · 2^e (normal doubles)
  if (e > 15) return static_cast<uint16_t>(sign | 0x7C00u);
  if (e >= -14) {
    const uint64_t combined = static_cast<uint64_t>(e + 15) << 52 | mantissa;
    return static_cast<uint16_t>(sign | round_shift(combined, 42));  // carries into inf as it must
  }
  if (exponent == 0) return sign;  // a double subnormal is far below half's smallest subnormal
  // Half subnormal: units of 2^-24, v / 2^-24 = (2^52 + mantissa) · 2^(e + 24 - 52).
  const uint64_t full = uint64_t{1} << 52 | mantissa;
  return static_cast<uint16_t>(sign | round_shift(full, 28 - e));
}

double float_bits_to_double(uint32_t f) {
  if ((f & 0x7F800000u) == 0x7F800000u && (f & 0x007FFFFFu) != 0) {
    const uint64_t sign = uint64_t{f} >> 31;
    return std::bit_cast<double>(sign << 63 | uint64_t{0x7FF} << 52 | uint64_t{f & 0x007FFFFFu} << 29);
  }
  return static_cast<double>(std::bit_cast<float>(f));
}

uint32_t double_to_float_bits(double v) {
  if (std::isnan(v)) {
    const uint64_t bits = std::bit_cast<uint64_t>(v);
    const auto payload = static_cast<uint32_t>((bits & kDoubleMantissaMask) >> 29);
    return static_cast<uint32_t>(bits >> 63) << 31 | 0x7F800000u | (payload != 0 ? payload : 0x00400000u);
  }
  return std::bit_cast<uint32_t>(static_cast<float>(v));
}

double decode_value(VarType t, const uint8_t* p) {
  switch (t) {
    case VarType::U8: return p[0];
    case VarType::I8: return static_cast<int8_t>(p[0]);
    case VarType::U16: return static_cast<double>(load_le(p, 2));
    case VarType::I16: return static_cast<int16_t>(static_cast<uint16_t>(load_le(p, 2)));
    case VarType::U32: return static_cast<double>(load_le(p, 4));
    case VarType::I32: return static_cast<int32_t>(static_cast<uint32_t>(load_le(p, 4)));
    case VarType::F32: return float_bits_to_double(static_cast<uint32_t>(load_le(p, 4)));
    case VarType::F16: return half_bits_to_double(static_cast<uint16_t>(load_le(p, 2)));
  }
  return 0.0;
}

void encode_value(VarType t, double v, uint8_t* p) {
  const size_t n = var_type_size(t);
  switch (t) {
    case VarType::U8:
    case VarType::U16:
    case VarType::U32: store_le(static_cast<uint64_t>(v), p, n); break;
    case VarType::I8:
    case VarType::I16:
    case VarType::I32: store_le(static_cast<uint64_t>(static_cast<int64_t>(v)), p, n); break;
    case VarType::F32: store_le(double_to_float_bits(v), p, n); break;
    case VarType::F16: store_le(double_to_half_bits(v), p, n); break;
  }
}

bool representable(VarType t, double v) {
  if (t == VarType::F32 || t == VarType::F16) return true;
  if (!(std::trunc(v) == v)) return false;  // rejects NaN; infinities fail the range test
  const size_t bits = 8 * var_type_size(t);
  const bool is_signed = t == VarType::I8 || t == VarType::I16 || t == VarType::I32;
  const double lo = is_signed ? -std::ldexp(1.0, static_cast<int>(bits) - 1) : 0.0;
  const double hi = is_signed ? std::ldexp(1.0, static_cast<int>(bits) - 1) : std::ldexp(1.0, static_cast<int>(bits));
  return v >= lo && v < hi;
}

double quantize(VarType t, double v) {
  if (t == VarType::F32) return float_bits_to_double(double_to_float_bits(v));
  if (t == VarType::F16) return half_bits_to_double(double_to_half_bits(v));
  return v;
}

}  // namespace landloc::io
