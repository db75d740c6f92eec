// SPDX-License-Identifier: MIT
// Where an MD's ranges go: the firmware's measurement queue, through estimatorEnqueueDistance()
// (estimator.h). With the stock EKF that is its TWR input; with LANDLOC_ESTIMATOR=oot the same
// queue is drained by core's EKF running as the out-of-tree estimator (oot_estimator.cpp), so
// the deck's task never touches the filter and both builds share one path. In the tdoa ranging
// mode (landloc.rangingMode 2) an MD's TDoAs go the same way through estimatorEnqueueTDOA (the
// stock EKF's TDoA input, mm_tdoa; core's add_tdoa in the OOT build).
#pragma once

#include "core/swarm/mission_drone.hpp"
#include "loco_algorithm.hpp"

namespace landloc::cf {

class QueueRangeSink final : public swarm::AnchorRangeSink, public TdoaOutput {
 public:
  void on_anchor_range(const est::RangeMeasurement& m) override;
  void put_tdoa(const est::TdoaMeasurement& m) override;
};

}  // namespace landloc::cf
