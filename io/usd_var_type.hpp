// SPDX-License-Identifier: MIT
// The variable types of the Crazyflie uSD event log (data/README §4) and their little-endian
// encoding. Every type's values are exactly representable as a double, so a log keeps its values
// as doubles and still round-trips bit for bit (NaN payloads included: floats are converted through
// their bit patterns, never through the FPU, which would quieten a signalling NaN).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace landloc::io {

enum class VarType : uint8_t {
  U8,   // 'B'
  I8,   // 'b'
  U16,  // 'H'
  I16,  // 'h'
  U32,  // 'I'
  I32,  // 'i'
  F32,  // 'f'
  F16,  // 'e' (the firmware writes it for event payload fields only)
};

std::optional<VarType> var_type_from_char(char c);
char var_type_char(VarType t);
size_t var_type_size(VarType t);  // bytes in a record

// Reads one value of type `t` from `p` (little-endian, no alignment needed).
double decode_value(VarType t, const uint8_t* p);
// Writes `v` as type `t` at `p`. `v` must satisfy representable(t, v); floats are rounded to
// nearest-even (use quantize() to know the value that will be stored).
void encode_value(VarType t, double v, uint8_t* p);
// Integer types: `v` is an integer within the type's range (NaN is not). Float types: always.
bool representable(VarType t, double v);
// The value a reader gets back after encode_value(t, v): v for integers, v rounded for floats.
double quantize(VarType t, double v);

// IEEE binary16 <-> double, round to nearest even, NaN payload kept (top 10 mantissa bits).
double half_bits_to_double(uint16_t h);
uint16_t double_to_half_bits(double v);
// IEEE binary32 <-> double through the bit patterns (NaN payload kept).
double float_bits_to_double(uint32_t f);
uint32_t double_to_float_bits(double v);

}  // namespace landloc::io
