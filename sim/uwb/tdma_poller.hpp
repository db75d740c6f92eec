// SPDX-License-Identifier: MIT
// A centralised driver of the paper's TDMA ranging schedule for fixed anchors: at every slot it
// makes anchor k poll mission-drone j (DS-TWR 3-way, the poll carrying the anchor's position) so
// the mission-drone gets the range and the anchor position over the air. It stands in for the
// distributed trigger (AD0 polls, AD_i follows i·slot later) that core/swarm runs on the drones.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/swarm/tdma_schedule.hpp"
#include "sim/event_queue.hpp"
#include "sim/uwb/uwb_device.hpp"

namespace landloc::sim {

struct PollingAnchor {
  UwbDevice* device = nullptr;
  Eigen::Vector3f announced_position_m = Eigen::Vector3f::Zero();  // what the anchor believes and sends
};

class TdmaPoller {
 public:
  TdmaPoller(EventQueue& queue, const swarm::TdmaSchedule& schedule, std::vector<PollingAnchor> anchors,
             std::vector<uint8_t> mission_drone_ids);
  ~TdmaPoller();
  void start();
  void stop();
  uint64_t polls_started() const { return started_; }
  uint64_t polls_refused() const { return refused_; }

 private:
  void slot();
  EventQueue& queue_;
  swarm::TdmaSchedule schedule_;
  std::vector<PollingAnchor> anchors_;
  std::vector<uint8_t> mds_;
  uint64_t slot_index_ = 0;
  EventId next_ = kNoEvent;
  uint64_t started_ = 0, refused_ = 0;
};

}  // namespace landloc::sim
