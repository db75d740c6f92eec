// SPDX-License-Identifier: MIT
// Result lines and checks of a test program, the same on the MCU and on the host: no printf
// (newlib's pulls in malloc), a fixed line buffer, a formatter for integers and floats.
// A line is tokens separated by single spaces; a float is written in scientific notation with
// 9 significant digits (e.g. 1.23456789e-05), an integer in decimal, so that the host and MCU
// outputs compare token by token (tools/compare_outputs.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::mcu {

class Report {
 public:
  // Tokens of the current line.
  Report& s(const char* text);
  Report& u(uint64_t value);
  Report& i(int64_t value);
  Report& f(float value);
  // Ends the line and writes it to the console.
  void end();

  // Counts a check; a failed one is written at once as "FAIL: <what>".
  bool check(bool ok, const char* what);
  int checks() const { return checks_; }
  int failures() const { return failures_; }

 private:
  void append(const char* text);
  void token_separator();

  static constexpr size_t kLineCapacity = 240;
  char line_[kLineCapacity + 1] = {};
  size_t length_ = 0;
  bool overflow_ = false;
  int checks_ = 0;
  int failures_ = 0;
};

}  // namespace landloc::mcu

// Each test program defines this; its host and MCU builds call it and exit with its status,
// which is 0 when every check passed.
int landloc_run_checks(landloc::mcu::Report& report);
