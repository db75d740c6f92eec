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

void QueueRangeSink::put_tdoa(const est::TdoaMeasurement& m) {
  tdoaMeasurement_t t = {};
  t.anchorPositions[0].x = m.anchor0_m[0];
  t.anchorPositions[0].y = m.anchor0_m[1];
  t.anchorPositions[0].z = m.anchor0_m[2];
  t.anchorPositions[1].x = m.anchor1_m[0];
  t.anchorPositions[1].y = m.anchor1_m[1];
  t.anchorPositions[1].z = m.anchor1_m[2];
  t.anchorIds[0] = m.id0;
  t.anchorIds[1] = m.id1;
  t.distanceDiff = m.distance_diff_m;
  t.stdDev = m.std_m;
  estimatorEnqueueTDOA(&t);
}

}  // namespace landloc::cf
