// SPDX-License-Identifier: MIT
// Where a tag's ranges go. LANDLOC_ESTIMATOR=stock (the default): the firmware's EKF, through
// estimatorEnqueueDistance(). LANDLOC_ESTIMATOR=oot would run core's EKF as an out-of-tree
// estimator, but core/estimation/ekf has no filter yet: that build option stops with an error
// (Makefile and estimator_sink.cpp) instead of pretending.
#pragma once

#include "loco_algorithm.hpp"

namespace landloc::cf {

class StockEkfSink final : public RangeSink {
 public:
  void on_distance(uint8_t anchor_id, const float anchor_position_m[3], float range_m, float std_dev_m) override;
};

}  // namespace landloc::cf
