// SPDX-License-Identifier: MIT
#include "estimator_sink.hpp"

#include "cf_firmware.h"

namespace landloc::cf {

void QueueRangeSink::on_anchor_range(const est::RangeMeasurement& m) {
  distanceMeasurement_t d;
  d.x = m.anchor_m[0];
  d.y = m.anchor_m[1];
  d.z = m.anchor_m[2];
  d.anchorId = m.anchor_id;
  d.distance = m.distance_m;
  d.stdDev = m.std_m;
  estimatorEnqueueDistance(&d);
}

}  // namespace landloc::cf
