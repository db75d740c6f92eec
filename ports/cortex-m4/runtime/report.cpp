// SPDX-License-Identifier: MIT
#include "ports/cortex-m4/runtime/report.hpp"

#include "ports/cortex-m4/runtime/console.hpp"

namespace landloc::mcu {
namespace {

// Decimal digits of `value`, most significant first, into `out` (at least 21 bytes).
void format_unsigned(uint64_t value, char* out) {
  char reversed[20];
  int n = 0;
  do {
    reversed[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  for (int k = 0; k < n; ++k) out[k] = reversed[n - 1 - k];
  out[n] = '\0';
}

// d.dddddddde±XX from a float, in double precision (soft-float on the MCU: test code only), so
// the 9 digits are the float's value rounded once and both builds print the same text.
void format_float(float value, char* out) {
  const auto v = static_cast<double>(value);
  if (v != v) {
    out[0] = 'n', out[1] = 'a', out[2] = 'n', out[3] = '\0';
    return;
  }
  size_t n = 0;
  double a = v;
  if (a < 0) out[n++] = '-', a = -a;
  if (a > 3.5e38) {
    out[n++] = 'i', out[n++] = 'n', out[n++] = 'f', out[n] = '\0';
    return;
  }
  int exponent = 0;
  uint64_t digits = 0;
  if (a != 0) {
    // Scale into [1e8, 1e9) by powers of ten taken from a table: a float spans 1e-45 … 3.4e38.
    static constexpr double kPow10[] = {1e1, 1e2, 1e4, 1e8, 1e16, 1e32, 1e64};
    int e10 = 0;
    while (a >= 1e9) {
      int k = 6;
      while (k > 0 && a / kPow10[k] < 1e8) --k;
      a /= kPow10[k], e10 += 1 << k;
    }
    while (a < 1e8) {
      int k = 6;
      while (k > 0 && a * kPow10[k] >= 1e9) --k;
      a *= kPow10[k], e10 -= 1 << k;
    }
    digits = static_cast<uint64_t>(a + 0.5);
    if (digits >= 1000000000u) digits /= 10, ++e10;
    exponent = e10 + 8;
  }
  char d[21];
  format_unsigned(digits, d);
  if (digits == 0) {
    for (int k = 1; k < 9; ++k) d[k] = '0';
    d[9] = '\0';
  }
  out[n++] = d[0];
  out[n++] = '.';
  for (int k = 1; k < 9; ++k) out[n++] = d[k];
  out[n++] = 'e';
  out[n++] = exponent < 0 ? '-' : '+';
  const int abs_exp = exponent < 0 ? -exponent : exponent;
  out[n++] = static_cast<char>('0' + abs_exp / 10);
  out[n++] = static_cast<char>('0' + abs_exp % 10);
  out[n] = '\0';
}

}  // namespace

void Report::append(const char* text) {
  for (; *text != '\0'; ++text) {
    if (length_ == kLineCapacity) {
      overflow_ = true;
      return;
    }
    line_[length_++] = *text;
  }
}

void Report::token_separator() {
  if (length_ != 0) append(" ");
}

Report& Report::s(const char* text) {
  token_separator();
  append(text);
  return *this;
}

Report& Report::u(uint64_t value) {
  char text[21];
  format_unsigned(value, text);
  return s(text);
}

Report& Report::i(int64_t value) {
  char text[22];
  const uint64_t magnitude = value < 0 ? 0 - static_cast<uint64_t>(value) : static_cast<uint64_t>(value);
  text[0] = '-';
  format_unsigned(magnitude, value < 0 ? text + 1 : text);
  return s(text);
}

Report& Report::f(float value) {
  char text[20];
  format_float(value, text);
  return s(text);
}

void Report::end() {
  // A cut line would still compare equal on both builds: make it a failure instead.
  if (overflow_) check(false, "result line longer than the line buffer");
  line_[length_] = '\0';
  console_write(line_);
  console_write("\n");
  length_ = 0;
  overflow_ = false;
}

bool Report::check(bool ok, const char* what) {
  ++checks_;
  if (!ok) {
    ++failures_;
    console_write("FAIL: ");
    console_write(what);
    console_write("\n");
  }
  return ok;
}

}  // namespace landloc::mcu

// The entry both builds take (startup.cpp, host_console.cpp): run the checks, print a summary.
extern "C" int landloc_program_main() {
  landloc::mcu::Report report;
  landloc_run_checks(report);
  report.s("summary: checks").i(report.checks()).s("failures").i(report.failures()).end();
  return report.failures() == 0 ? 0 : 1;
}
