// SPDX-License-Identifier: MIT
// A DW1000 device clock: a crystal with a frequency offset (ppm) and an arbitrary start value.
// Ticks are computed exactly from integer picoseconds; the offset term in double.
#pragma once

#include <cstdint>

#include "sim/sim_time.hpp"

namespace landloc::sim {

class DeviceClock {
 public:
  DeviceClock(double offset_ppm = 0.0, uint64_t start_ticks = 0) : ppm_(offset_ppm), start_(start_ticks) {}

  double offset_ppm() const { return ppm_; }
  // Device time at true time t, in real-valued ticks since the start value (not wrapped).
  double elapsed_ticks(SimTime t) const;
  // 40-bit device time at true time t: the last whole tick (floor), or the nearest one.
  uint64_t ticks_floor(SimTime t) const;
  uint64_t ticks_nearest(SimTime t) const;
  // The earliest picosecond at which the device clock reads `ticks` (40-bit), taking the
  // occurrence nearest to `near` (within ±8.6 s).
  SimTime true_time_of(uint64_t ticks, SimTime near) const;

 private:
  void split(SimTime t, int64_t* whole, double* frac) const;
  double ppm_;
  uint64_t start_;
};

}  // namespace landloc::sim
