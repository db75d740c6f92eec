// SPDX-License-Identifier: MIT
#include "estimator_sink.hpp"

#include "cf_firmware.h"

#if defined(LANDLOC_CF_ESTIMATOR_OOT)
#error "LANDLOC_ESTIMATOR=oot: core's EKF (core/estimation/ekf) does not exist yet; build with the stock EKF"
#endif

namespace landloc::cf {

void StockEkfSink::on_distance(uint8_t anchor_id, const float anchor_position_m[3], float range_m, float std_dev_m) {
  distanceMeasurement_t m;
  m.x = anchor_position_m[0];
  m.y = anchor_position_m[1];
  m.z = anchor_position_m[2];
  m.anchorId = anchor_id;
  m.distance = range_m;
  m.stdDev = std_dev_m;
  estimatorEnqueueDistance(&m);
}

}  // namespace landloc::cf
