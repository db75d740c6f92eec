// SPDX-License-Identifier: MIT
// Anchor self-localization (paper §IV-C), on every anchor-drone while it hovers after take-off.
// AD0 broadcasts the start (repeated, each copy saying which it is, so every AD derives the same
// epoch). AD_i then ranges with every AD_j, j > i, n_meas times Δt apart (DS-TWR 4-way: the
// initiator gets the range), from its start offset of the paper's schedule (AslSchedule), and
// averages per pair. AD_i > 0 reports its averages to AD0 (repeated); AD0 builds the distance
// matrix, runs classical MDS in the plane of the hovering ADs, fixes the frame (AD0 origin, AD1
// on +x, AD2 at y > 0) and broadcasts every AD's coordinates (repeated).
//
// Leader succession: if AD0 is silent, AD_i takes the lead once it has heard no start for
// i · leader_timeout_us after begin(), unless a lower AD started first. With leader AD_L the
// procedure runs over AD_L … AD_{M−1} as if they were AD0 … AD_{M−1−L} (rank = index − L): the
// schedule, the reports (to AD_L) and the frame (AD_L origin, AD_{L+1} on +x, AD_{L+2} at y > 0)
// all shift. Fewer than 3 remaining ADs cannot fix a plane: Failed.
#pragma once

#include <cstdint>

#include "core/estimation/mds/classical_mds.hpp"
#include "core/swarm/role_clock.hpp"
#include "core/swarm/swarm_messages.hpp"
#include "core/swarm/tdma_schedule.hpp"
#include "core/uwb/messaging.hpp"
#include "core/uwb/node.hpp"
#include "core/uwb/ranging/twr_initiator.hpp"

namespace landloc::swarm {

struct AslConfig {
  uint8_t index = 0;
  uint8_t anchors = 4;
  uint8_t first_ad_id = 0;
  uint16_t measurements_per_pair = 100;  // n_meas (paper)
  uint32_t measurement_period_us = 4000; // Δt (paper)
  uint8_t repeats = 3;                   // copies of each broadcast/report: 1 % loss → 1e-6 all lost
  uint32_t repeat_spacing_us = 5000;
  uint32_t collect_timeout_us = 2000000;  // AD0 gives up on missing reports this long after the end
  float hover_height_m = 0.0f;            // z written into the coordinates (the ADs' common height)
  // An AD waits this long per index for a start before it leads itself; 0.5 s is 100× the start
  // burst (3 copies 5 ms apart), so a live AD0 is never overtaken while the ADs begin() within
  // a few hundred ms of each other.
  uint32_t leader_timeout_us = 500000;
};

enum class AslPhase : uint8_t { Idle, WaitingForStart, Acquiring, Reporting, WaitingForCoordinates, Done, Failed };

struct AslTimings {  // AD0's view, µs from begin()
  uint32_t own_ranging_done_us = 0;
  uint32_t reports_complete_us = 0;
  uint32_t coordinates_sent_us = 0;
};

class AslRole final : public uwb::EventHandler, public uwb::FrameMonitor, public uwb::RangingObserver {
 public:
  AslRole(uwb::Node& node, uwb::TwrInitiator& initiator, uwb::Messenger& messenger, const AslConfig& config);

  // AD0: start the procedure now. Others: wait for AD0's start.
  uwb::TimeoutUs begin(uwb::Radio& radio);

  uwb::TimeoutUs on_event(uwb::Radio& radio, const uwb::RadioEvent& event) override;
  void on_frame_heard(const uwb::Frame& frame, const uwb::RadioEvent& event) override;
  void on_range(const uwb::RangeResult& result) override;  // results of this AD's own polls

  AslPhase phase() const { return phase_; }
  bool done() const { return phase_ == AslPhase::Done; }
  // This AD's position in the ASL frame (valid when done()).
  const float* position() const { return own_position_m_; }
  // The leader: all coordinates (by rank) and the MDS outcome.
  const float (*coordinates() const)[3] { return coordinates_m_; }
  est::MdsStatus mds_status() const { return mds_status_; }
  float pair_mean_m(uint8_t i, uint8_t j) const { return distances_m_[i][j]; }
  uint16_t pair_samples(uint8_t j) const { return samples_[j]; }
  const AslTimings& timings() const { return timings_; }
  // Succession: the index of the AD that leads (0 unless AD0 was silent), this AD's rank below
  // it, and how many ADs take part (valid once the start is known).
  uint8_t leader_index() const { return leader_; }
  uint8_t rank() const { return rank_; }
  uint8_t participants() const { return count_; }

 private:
  uwb::TimeoutUs act(uwb::Radio& radio);
  void start_acquisition(uint64_t epoch_ticks);
  void finish_acquisition(uwb::Radio& radio);
  bool all_pairs_known() const;
  void solve(uwb::Radio& radio);
  void broadcast(uwb::Radio& radio, const uint8_t* payload, uint8_t length);
  uint32_t us_since_begin(uwb::Radio& radio) const;
  // UWB id of the AD of rank r (index leader + r).
  uint8_t ad_id(uint8_t r) const { return static_cast<uint8_t>(config_.first_ad_id + leader_ + r); }
  void follow_leader(uint8_t leader_index);
  void lead(uwb::Radio& radio);  // start the procedure as its leader

  uwb::Node& node_;
  uwb::TwrInitiator& initiator_;
  uwb::Messenger& messenger_;
  AslConfig config_;
  AslSchedule schedule_;
  NodeTimer node_timer_;
  AslPhase phase_ = AslPhase::Idle;
  uint64_t begin_ticks_ = 0;
  uint64_t epoch_ticks_ = 0;
  bool epoch_known_ = false;
  uint8_t leader_ = 0;  // index of the leading AD
  uint8_t rank_ = 0;    // index − leader_
  uint8_t count_ = 0;   // anchors − leader_
  uint64_t takeover_ticks_ = 0;  // no start heard by then: lead

  // Own acquisition: measurement k of `measurements_per_pair · peers` at epoch + offset + k·Δt.
  uint32_t next_measurement_ = 0;
  uint64_t next_measurement_ticks_ = 0;
  float sum_m_[kMaxAnchors] = {};
  uint16_t samples_[kMaxAnchors] = {};

  // Repeated transmissions (start broadcast, report, coordinates).
  uint8_t out_payload_[uwb::kMaxPayloadLength] = {};
  uint8_t out_length_ = 0;
  uint8_t out_left_ = 0;
  uint64_t next_out_ticks_ = 0;
  bool out_is_start_ = false;

  // The leader: the distance matrix as it fills in (by rank).
  float distances_m_[kMaxAnchors][kMaxAnchors] = {};
  bool reported_[kMaxAnchors] = {};
  uint64_t collect_deadline_ticks_ = 0;
  est::MdsStatus mds_status_ = est::MdsStatus::BadSize;
  float coordinates_m_[kMaxAnchors][3] = {};
  float own_position_m_[3] = {0, 0, 0};
  AslTimings timings_{};
  // The leader's solve: its matrices live here, not on the caller's stack (on the drone the
  // Loco deck's 1.8 kB task runs it).
  est::DistanceMatrix solve_distances_;
  est::MdsWorkspace mds_work_;
  est::MdsResult mds_result_;
};

}  // namespace landloc::swarm
