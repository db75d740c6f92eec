// SPDX-License-Identifier: MIT
// The drone's "is flying" for a log that does not record it (the UTIL logs carry no motor data and
// no sys.isFlying): read from the ToF height. The Crazyflie's supervisor says "flying" from the
// first motor command above idle until 2 s after the last one (REFERENCE.md §4; supervisor.c
// isFlyingCheck, as sim/vehicle/flying_detector). From the log, the drone flies while its ToF reads
// clearly above the floor level it read at rest at the start, and for the same 2 s after the last
// such reading (the supervisor's hysteresis). What it cannot see: the motors spinning before
// lift-off (the floor still carries the drone, the accelerometer still reads 1 g), so the switch
// comes that much late at take-off.
#pragma once

#include <cstdint>
#include <vector>

#include "io/usd_log.hpp"

namespace landloc::eval {

struct LogFlyingParams {
  // Above the floor level by this much: airborne. The ToF's σ is 2.5 mm at rest (REFERENCE §4);
  // a landing gear compressing or a tilted deck moves it by a few mm; 5 cm is none of those.
  double liftoff_margin_m = 0.05;
  double hysteresis_s = 2.0;  // the supervisor's IS_FLYING_HYSTERESIS_THRESHOLD
  double floor_window_s = 0.5;  // the floor level: median ToF over the log's first 0.5 s
};

struct FlyingChange {
  uint64_t t_us = 0;  // log time of the change
  bool flying = false;
};

// The flying state's changes, in time order, starting with the state at the first ToF record
// (ToF in mm, event estTOF / range.zrange). Empty when the log has no ToF.
std::vector<FlyingChange> flying_from_tof(const io::EventLog& tof, const LogFlyingParams& params = {});

// Fraction of [t0, t1] in which two change series agree (each holds its last state; before its
// first change, its first state).
double flying_agreement(const std::vector<FlyingChange>& a, const std::vector<FlyingChange>& b, uint64_t t0_us,
                        uint64_t t1_us);

}  // namespace landloc::eval
