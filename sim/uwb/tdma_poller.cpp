// SPDX-License-Identifier: MIT
#include "sim/uwb/tdma_poller.hpp"

namespace landloc::sim {

TdmaPoller::TdmaPoller(EventQueue& queue, const swarm::TdmaSchedule& schedule, std::vector<PollingAnchor> anchors,
                       std::vector<uint8_t> mission_drone_ids)
    : queue_(queue), schedule_(schedule), anchors_(std::move(anchors)), mds_(std::move(mission_drone_ids)) {
  schedule_.anchors = static_cast<uint8_t>(anchors_.size());
  schedule_.mission_drones = static_cast<uint8_t>(mds_.size());
}

TdmaPoller::~TdmaPoller() { stop(); }

void TdmaPoller::start() {
  if (next_ != kNoEvent || !schedule_.valid()) return;
  next_ = queue_.schedule_in(0, [this] { slot(); });
}

void TdmaPoller::stop() {
  queue_.cancel(next_);
  next_ = kNoEvent;
}

void TdmaPoller::slot() {
  // Slot s of the round: MD s / M, anchor s % M (TdmaSchedule::slot_offset_us).
  const uint64_t in_round = slot_index_ % (uint64_t{schedule_.anchors} * schedule_.mission_drones);
  const auto md = static_cast<size_t>(in_round / schedule_.anchors);
  const auto anchor = static_cast<size_t>(in_round % schedule_.anchors);
  PollingAnchor& a = anchors_[anchor];
  const float* p = a.announced_position_m.data();
  if (a.device->range_with(mds_[md], uwb::TwrMethod::DoubleSided3, p).status == uwb::RangeStatus::Ok) {
    ++started_;
  } else {
    ++refused_;
  }
  ++slot_index_;
  next_ = queue_.schedule_in(from_microseconds(schedule_.slot_us), [this] { slot(); });
}

}  // namespace landloc::sim
