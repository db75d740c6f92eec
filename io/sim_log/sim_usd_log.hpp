// SPDX-License-Identifier: MIT
// A simulated drone's sensor streams as a Crazyflie uSD event log, with the event names, variable
// names, types and units of the real logs (shared/data/README §2): estGyroscope (deg/s),
// estAcceleration (g), estFlow (raw PMW3901 counts, int16), estTOF (mm, uint16), estDistance
// (anchor id, m), estPose (the simulated truth, as a mocap system would radio it). So `landloc
// replay` and any Crazyflie log tool read simulated and real flights alike.
#pragma once

#include <vector>

#include "io/usd_log.hpp"
#include "sim/drone.hpp"

namespace landloc::io {

// Flow axes are written as the replay reads them back (eval/log_replay: body x ← −deltaY,
// body y ← −deltaX, × 0.1).
UsdLog usd_log_of(const sim::SensorRecord& sensors, const std::vector<sim::RangeSample>& ranges);

}  // namespace landloc::io
