// SPDX-License-Identifier: MIT
#include "core/swarm/asl/asl_role.hpp"

namespace landloc::swarm {

AslRole::AslRole(uwb::Node& node, uwb::TwrInitiator& initiator, uwb::Messenger& messenger, const AslConfig& config)
    : node_(node), initiator_(initiator), messenger_(messenger), config_(config) {
  schedule_.anchors = config.anchors;
  schedule_.measurements_per_pair = config.measurements_per_pair;
  schedule_.measurement_period_us = config.measurement_period_us;
}

uint32_t AslRole::us_since_begin(uwb::Radio& radio) const {
  return static_cast<uint32_t>(ticks_to_us(uwb::diff40(radio.device_time_ticks(), begin_ticks_)));
}

void AslRole::follow_leader(uint8_t leader_index) {
  leader_ = leader_index;
  rank_ = static_cast<uint8_t>(config_.index - leader_index);
  count_ = static_cast<uint8_t>(config_.anchors - leader_index);
  schedule_.anchors = count_;
}

uwb::TimeoutUs AslRole::begin(uwb::Radio& radio) {
  node_.set_monitor(this);
  node_.set_listening(true);
  begin_ticks_ = radio.device_time_ticks();
  phase_ = AslPhase::WaitingForStart;
  if (config_.anchors < 3 || config_.anchors > kMaxAnchors || config_.index >= config_.anchors) {
    phase_ = AslPhase::Failed;
    return uwb::kNoTimeout;
  }
  if (node_.owner() == nullptr) node_.resume(radio);
  follow_leader(0);
  takeover_ticks_ = uwb::add40(begin_ticks_, static_cast<int64_t>(us_to_ticks(uint64_t{config_.index} * config_.leader_timeout_us)));
  if (config_.index == 0) lead(radio);
  return act(radio);
}

void AslRole::lead(uwb::Radio& radio) {
  follow_leader(config_.index);
  if (count_ < 3) {  // too few ADs left to fix a plane
    phase_ = AslPhase::Failed;
    return;
  }
  // The epoch follows the last copy of the start, so every AD can place it from any copy.
  const uint64_t now = radio.device_time_ticks();
  out_length_ = encode_asl_start(0, out_payload_);
  out_is_start_ = true;
  out_left_ = config_.repeats;
  next_out_ticks_ = now;
  start_acquisition(uwb::add40(now, static_cast<int64_t>(us_to_ticks(uint64_t{config_.repeats} * config_.repeat_spacing_us))));
}

void AslRole::start_acquisition(uint64_t epoch_ticks) {
  epoch_ticks_ = epoch_ticks;
  epoch_known_ = true;
  phase_ = AslPhase::Acquiring;
  next_measurement_ = 0;
  next_measurement_ticks_ = uwb::add40(epoch_ticks, static_cast<int64_t>(us_to_ticks(schedule_.start_offset_us(rank_))));
}

void AslRole::on_frame_heard(const uwb::Frame& frame, const uwb::RadioEvent& event) {
  uint8_t copy = 0;
  // A start from any lower AD: it leads (AD0 normally; its successor when AD0 is silent).
  const int src_index = static_cast<int>(frame.src) - config_.first_ad_id;
  if (!epoch_known_ && phase_ == AslPhase::WaitingForStart && src_index >= 0 && src_index < config_.index &&
      decode_asl_start(frame, &copy) && copy < config_.repeats) {
    follow_leader(static_cast<uint8_t>(src_index));
    if (count_ < 3) {
      phase_ = AslPhase::Failed;
      return;
    }
    const uint64_t after = static_cast<uint64_t>(config_.repeats - copy) * config_.repeat_spacing_us;
    start_acquisition(uwb::add40(event.timestamp_ticks, static_cast<int64_t>(us_to_ticks(after))));
    return;
  }
  if (!epoch_known_) return;  // reports and coordinates only mean something under a known leader
  uint8_t from = 0, count = 0;
  AslPairReport pairs[kMaxAnchors];
  if (rank_ == 0 && frame.dst == ad_id(0) && decode_asl_report(frame, &from, pairs, &count)) {
    const int i = static_cast<int>(from) - config_.first_ad_id - leader_;
    if (i <= 0 || i >= count_) return;
    for (uint8_t k = 0; k < count; ++k) {
      const int j = static_cast<int>(pairs[k].peer) - config_.first_ad_id - leader_;
      if (j <= i || j >= count_) continue;
      distances_m_[i][j] = distances_m_[j][i] = pairs[k].mean_distance_m;
    }
    reported_[i] = true;
    return;
  }
  float xyz[kMaxAnchors][3];
  if (rank_ != 0 && frame.src == ad_id(0) && phase_ != AslPhase::Done && decode_asl_coordinates(frame, xyz, &count) &&
      count == count_) {
    for (int a = 0; a < 3; ++a) own_position_m_[a] = xyz[rank_][a];
    for (uint8_t k = 0; k < count; ++k) {
      for (int a = 0; a < 3; ++a) coordinates_m_[k][a] = xyz[k][a];
    }
    phase_ = AslPhase::Done;
  }
}

void AslRole::on_range(const uwb::RangeResult& r) {
  if (phase_ != AslPhase::Acquiring || !r.local_is_initiator || !r.has_range) return;
  const int j = static_cast<int>(r.peer_id) - config_.first_ad_id - leader_;
  if (j <= rank_ || j >= count_) return;
  sum_m_[j] += r.range_m;
  ++samples_[j];
}

void AslRole::broadcast(uwb::Radio& radio, const uint8_t* payload, uint8_t length) {
  (void)radio;
  for (uint8_t k = 0; k < length; ++k) out_payload_[k] = payload[k];
  out_length_ = length;
  out_left_ = config_.repeats;
}

void AslRole::finish_acquisition(uwb::Radio& radio) {
  for (int j = rank_ + 1; j < count_; ++j) {
    if (samples_[j] > 0) distances_m_[rank_][j] = distances_m_[j][rank_] = sum_m_[j] / samples_[j];
  }
  // The reports go out after everyone's acquisition, one AD after the other, so they never meet
  // a ranging exchange on the air.
  const uint64_t all_done = uwb::add40(epoch_ticks_, static_cast<int64_t>(us_to_ticks(schedule_.total_ranging_us())));
  const uint64_t burst = us_to_ticks(uint64_t{config_.repeats} * config_.repeat_spacing_us);
  if (rank_ == 0) {
    timings_.own_ranging_done_us = us_since_begin(radio);
    phase_ = AslPhase::Reporting;  // for the leader: collecting the others' reports
    collect_deadline_ticks_ = uwb::add40(all_done, static_cast<int64_t>(burst * count_ + us_to_ticks(config_.collect_timeout_us)));
    return;
  }
  if (schedule_.peers_of(rank_) == 0) {
    phase_ = AslPhase::WaitingForCoordinates;
    return;
  }
  AslPairReport pairs[kMaxAnchors];
  uint8_t n = 0;
  for (int j = rank_ + 1; j < count_; ++j) {
    if (samples_[j] == 0) continue;
    pairs[n].peer = ad_id(static_cast<uint8_t>(j));
    pairs[n].mean_distance_m = distances_m_[rank_][j];
    ++n;
  }
  uint8_t payload[uwb::kMaxPayloadLength];
  const uint8_t length = encode_asl_report(ad_id(rank_), pairs, n, payload);
  broadcast(radio, payload, length);
  out_is_start_ = false;
  next_out_ticks_ = uwb::add40(all_done, static_cast<int64_t>(burst * rank_));
  phase_ = AslPhase::Reporting;
}

bool AslRole::all_pairs_known() const {
  for (int j = 1; j < count_; ++j) {
    if (samples_[j] == 0) return false;  // the leader's own pairs
  }
  for (int i = 1; i + 1 < count_; ++i) {
    if (!reported_[i]) return false;
    for (int j = i + 1; j < count_; ++j) {
      if (!(distances_m_[i][j] > 0.0f)) return false;
    }
  }
  return true;
}

void AslRole::solve(uwb::Radio& radio) {
  timings_.reports_complete_us = us_since_begin(radio);
  const int n = count_;
  est::DistanceMatrix& d = solve_distances_;  // members, not the stack (MdsWorkspace)
  d.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) d(i, j) = i == j ? 0.0f : distances_m_[i][j];
  }
  est::MdsResult& r = mds_result_;
  est::classical_mds(d, 2, mds_work_, r);
  mds_status_ = r.status;
  if (r.status != est::MdsStatus::Ok || !est::fix_gauge(r.coordinates, 2)) {
    phase_ = AslPhase::Failed;
    return;
  }
  for (int i = 0; i < n; ++i) {
    coordinates_m_[i][0] = r.coordinates(i, 0);
    coordinates_m_[i][1] = r.coordinates(i, 1);
    coordinates_m_[i][2] = config_.hover_height_m;
  }
  for (int a = 0; a < 3; ++a) own_position_m_[a] = coordinates_m_[0][a];
  uint8_t payload[uwb::kMaxPayloadLength];
  const uint8_t length = encode_asl_coordinates(coordinates_m_, static_cast<uint8_t>(n), payload);
  broadcast(radio, payload, length);
  out_is_start_ = false;
  // After the last report burst: sent at once, the first copy would reach the other ADs while
  // they re-arm their receivers after the very report that completed the matrix, and each
  // further copy would meet the next copy of that report.
  const uint64_t reports_end = uwb::add40(
      epoch_ticks_, static_cast<int64_t>(us_to_ticks(schedule_.total_ranging_us() +
                                                     uint64_t{count_} * config_.repeats * config_.repeat_spacing_us)));
  const uint64_t now = radio.device_time_ticks();
  next_out_ticks_ = uwb::diff40(reports_end, now) > 0 ? reports_end : now;
  timings_.coordinates_sent_us = static_cast<uint32_t>(ticks_to_us(uwb::diff40(next_out_ticks_, begin_ticks_)));
  phase_ = AslPhase::Done;
}

uwb::TimeoutUs AslRole::on_event(uwb::Radio& radio, const uwb::RadioEvent& event) {
  node_timer_.forward(node_, radio, event);
  return node_timer_.merge(radio, act(radio));
}

uwb::TimeoutUs AslRole::act(uwb::Radio& radio) {
  const uint64_t now = radio.device_time_ticks();
  const bool free = !initiator_.busy() && node_.owner() == nullptr;
  uint64_t next = 0;
  bool has_next = false;
  const auto consider = [&](uint64_t t) {
    if (!has_next || uwb::diff40(t, next) < 0) next = t;
    has_next = true;
  };

  if (out_left_ > 0) {
    if (free && uwb::diff40(next_out_ticks_, now) <= kDueTicks) {
      if (out_is_start_) out_payload_[1] = static_cast<uint8_t>(config_.repeats - out_left_);
      const bool to_ad0 = phase_ == AslPhase::Reporting && rank_ != 0;
      const uint8_t dst = to_ad0 ? ad_id(0) : uwb::kBroadcastId;
      if (messenger_.send_msg(radio, dst, out_payload_, out_length_) == uwb::MessageStatus::Ok) {
        --out_left_;
        next_out_ticks_ = uwb::add40(next_out_ticks_, static_cast<int64_t>(us_to_ticks(config_.repeat_spacing_us)));
      }
    }
    if (out_left_ > 0) consider(next_out_ticks_);
    if (out_left_ == 0 && phase_ == AslPhase::Reporting && rank_ != 0) phase_ = AslPhase::WaitingForCoordinates;
  }

  if (phase_ == AslPhase::Acquiring) {
    const uint32_t total = schedule_.peers_of(rank_) * config_.measurements_per_pair;
    if (free && uwb::diff40(next_measurement_ticks_, now) <= kDueTicks) {
      if (next_measurement_ < total) {
        const auto peer = static_cast<uint8_t>(rank_ + 1 + next_measurement_ / config_.measurements_per_pair);
        const uwb::StartResult s = initiator_.start(radio, ad_id(peer), uwb::TwrMethod::DoubleSided4);
        if (s.status == uwb::RangeStatus::Ok) node_timer_.note(radio, s.timeout_us);
        ++next_measurement_;
        next_measurement_ticks_ = uwb::add40(next_measurement_ticks_, static_cast<int64_t>(us_to_ticks(config_.measurement_period_us)));
      } else {
        finish_acquisition(radio);
        return act(radio);  // the report may be due, or AD0 may start collecting
      }
    }
    if (phase_ == AslPhase::Acquiring) consider(next_measurement_ticks_);
  }

  if (phase_ == AslPhase::WaitingForStart && !epoch_known_ && config_.index != 0) {
    if (uwb::diff40(takeover_ticks_, now) <= 0) {
      lead(radio);  // nobody lower has started: this AD leads
      return act(radio);
    }
    consider(takeover_ticks_);
  }

  if (rank_ == 0 && epoch_known_ && phase_ == AslPhase::Reporting) {
    if (all_pairs_known()) {
      solve(radio);
      return act(radio);  // send the coordinates
    }
    if (uwb::diff40(collect_deadline_ticks_, now) <= 0) {
      phase_ = AslPhase::Failed;
    } else {
      consider(collect_deadline_ticks_);
    }
  }
  return has_next ? timeout_until(next, now) : uwb::kNoTimeout;
}

}  // namespace landloc::swarm
