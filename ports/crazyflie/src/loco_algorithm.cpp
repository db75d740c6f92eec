// SPDX-License-Identifier: MIT
#include "loco_algorithm.hpp"

#include <cstring>

#include <new>

namespace landloc::cf {
namespace {
constexpr uint8_t kRequestServe = 1;
constexpr uint8_t kRequestStop = 2;
constexpr uint8_t kRequestAsl = 3;
}  // namespace

bool same_stack(const AppConfig& a, const AppConfig& b) {
  return a.role == b.role && a.id == b.id && a.anchors == b.anchors && a.first_ad_id == b.first_ad_id &&
         a.first_md_id == b.first_md_id && a.slot_us == b.slot_us && a.range_std_dev_m == b.range_std_dev_m &&
         a.radio.tx_antenna_delay_ticks == b.radio.tx_antenna_delay_ticks &&
         a.radio.rx_antenna_delay_ticks == b.radio.rx_antenna_delay_ticks &&
         a.radio.min_delay_lead_ticks == b.radio.min_delay_lead_ticks &&
         a.twr.reply_delay_uus == b.twr.reply_delay_uus && a.twr.rx_delay_uus == b.twr.rx_delay_uus &&
         a.twr.rx_timeout_uus == b.twr.rx_timeout_uus && a.twr.ss_clock_correction == b.twr.ss_clock_correction &&
         a.twr.watchdog_us == b.twr.watchdog_us && a.security == b.security && a.security_epoch == b.security_epoch &&
         std::memcmp(a.security_key, b.security_key, sizeof a.security_key) == 0;
}

void LocoAlgorithm::init(dwDevice_s* dev, const AppConfig& config, swarm::AnchorRangeSink* sink, ClockUs clock) {
  config_ = config;
  sink_ = sink;
  clock_ = clock;
  radio_.attach(dev, config_.radio);
  air_ = &radio_;
  build();
}

void LocoAlgorithm::init_on(uwb::Radio* radio, const AppConfig& config, swarm::AnchorRangeSink* sink, ClockUs clock) {
  config_ = config;
  sink_ = sink;
  clock_ = clock;
  air_ = radio;
  build();
}

void LocoAlgorithm::build() {
  // Placement construction over trivially destructible objects: nothing to destroy first. A
  // rebuild leaves an AD not serving: the app task asks again (it re-requests while on the
  // ground with serving wanted).
  node_ = new (node_storage_) uwb::Node(config_.id);
  if (config_.security) {
    const bool same_key = auth_keyed_ && auth_epoch_ == config_.security_epoch &&
                          std::memcmp(auth_key_, config_.security_key, sizeof auth_key_) == 0;
    if (!same_key) {
      auth_.set_key(config_.security_key, config_.security_epoch);
      std::memcpy(auth_key_, config_.security_key, sizeof auth_key_);
      auth_epoch_ = config_.security_epoch;
      auth_keyed_ = true;
    }
    node_->set_auth(&auth_);
  }
  messenger_ = new (messenger_storage_) uwb::Messenger(*node_, nullptr);
  initiator_ = new (initiator_storage_) uwb::TwrInitiator(*node_, config_.twr, this);
  ad_ = nullptr;
  md_ = nullptr;
  asl_ = nullptr;
  asl_posted_ = swarm::AslPhase::Idle;
  if (config_.role == SwarmRole::AnchorDrone) {
    responder_ = new (responder_storage_) uwb::TwrResponder(*node_, config_.twr, this);
    // After an ASL that AD_L led, the serving swarm is AD_L … AD_{M−1} (asl_frame.hpp).
    if (serve_leader_ > config_.ad_index()) serve_leader_ = 0;
    const swarm::AslServingSlot slot =
        swarm::asl_serving_slot(config_.ad_index(), serve_leader_, config_.anchors, config_.first_ad_id);
    swarm::AnchorDroneConfig a;
    a.index = slot.index;
    a.anchors = slot.anchors;
    a.mission_drones = config_.mission_drones;
    a.first_ad_id = slot.first_ad_id;
    a.first_md_id = config_.first_md_id;
    a.slot_us = config_.slot_us;
    ad_ = new (ad_storage_) swarm::AnchorDroneRole(*node_, *initiator_, *messenger_, a);
  } else {
    swarm::MissionDroneConfig m;
    m.first_ad_id = config_.first_ad_id;
    m.anchors = config_.anchors;
    m.range_std_m = config_.range_std_dev_m;
    md_ = new (md_storage_) swarm::MissionDroneRole(m, sink_);
    responder_ = new (responder_storage_) uwb::TwrResponder(*node_, config_.twr, md_);
  }
  md_count_param_ = config_.mission_drones;
  if (air_ == &radio_) radio_.attach(radio_.device(), config_.radio);
  deadline_armed_ = false;
  ++counters_.rebuilds;
  arm(node_->resume(*air_));
  snapshot();
}

void LocoAlgorithm::begin_asl(float hover_z_m, uint16_t measurements_per_pair) {
  if (ad_ == nullptr || ad_->running() || asl_ != nullptr) return;
  swarm::AslConfig a;
  a.index = config_.ad_index();
  a.anchors = config_.anchors;
  a.first_ad_id = config_.first_ad_id;
  a.measurements_per_pair = measurements_per_pair > 0 ? measurements_per_pair : 1;
  a.hover_height_m = hover_z_m;
  asl_ = new (asl_storage_) swarm::AslRole(*node_, *initiator_, *messenger_, a);
  ++counters_.asl_runs;
  arm(asl_->begin(*air_));
}

void LocoAlgorithm::snapshot() {
  serving_.store(ad_ != nullptr && ad_->running(), std::memory_order_release);
  converged_.store(ranging_converged(config_.converged_ranges), std::memory_order_release);
  if (md_ != nullptr) {
    uint8_t n = 0;
    for (uint8_t k = 0; k < config_.anchors; ++k) n = static_cast<uint8_t>(n + (md_->ranges_from(k) >= config_.converged_ranges));
    anchors_converged_.store(n, std::memory_order_release);
    md_ranges_.store(md_->counters().ranges, std::memory_order_release);
  }
  // The ASL's outcome, posted whole when its phase moves (the app task reads the newest).
  if (asl_ != nullptr && asl_->phase() != asl_posted_) {
    asl_posted_ = asl_->phase();
    MailMessage<3> m;
    m.kind = static_cast<uint8_t>(asl_posted_);
    m.value[0] = static_cast<float>(asl_->leader_index());
    m.value[1] = asl_->position()[0];
    m.value[2] = asl_->position()[1];
    asl_out_.post(m);
  }
}

bool LocoAlgorithm::exchange_running() const {
  return node_->owner() != nullptr || initiator_->busy() || responder_->busy();
}

void LocoAlgorithm::update_config(const AppConfig& config) {
  if (!initialized()) return;
  if (!same_stack(config, config_)) {
    if (exchange_running()) return;  // after the exchange
    config_ = config;
    build();
    return;
  }
  if (config.mission_drones == md_count_param_ || config.mission_drones == 0) return;
  md_count_param_ = config.mission_drones;
  config_.mission_drones = config.mission_drones;
  if (ad_ == nullptr) return;  // an MD answers whoever polls it
  if (ad_->running()) {
    if (config_.ad_index() == 0) {
      ad_->announce_mission_drones(config.mission_drones);  // broadcast in AD0's next slot
      ++counters_.md_count_broadcasts;
    }
    return;  // a follower learns it from AD0's broadcast
  }
  if (!exchange_running()) build();  // not serving: the new count is part of the next start
}

void LocoAlgorithm::request_serve(const float position_m[3], uint8_t leader) {
  MailMessage<4> m;
  m.kind = kRequestServe;
  for (int i = 0; i < 3; ++i) m.value[i] = position_m[i];
  m.value[3] = static_cast<float>(leader);
  requests_.post(m);
}

void LocoAlgorithm::request_stop() {
  MailMessage<4> m;
  m.kind = kRequestStop;
  requests_.post(m);
}

void LocoAlgorithm::request_asl(float hover_z_m, uint16_t measurements_per_pair) {
  MailMessage<4> m;
  m.kind = kRequestAsl;
  m.value[0] = hover_z_m;
  m.value[1] = static_cast<float>(measurements_per_pair);
  requests_.post(m);
}

bool LocoAlgorithm::asl_outcome(AslOutcome* out) {
  MailMessage<3> m;
  if (!asl_out_.take(&m)) return false;
  out->phase = static_cast<swarm::AslPhase>(m.kind);
  out->leader = static_cast<uint8_t>(m.value[0]);
  out->position_m[0] = m.value[1];
  out->position_m[1] = m.value[2];
  return true;
}

void LocoAlgorithm::take_requests() {
  MailMessage<4> r;
  if (!requests_.take(&r) || ad_ == nullptr) return;
  if (r.kind == kRequestStop) {
    if (ad_->running()) ad_->stop(*air_);
    return;
  }
  if (r.kind == kRequestAsl) {
    begin_asl(r.value[0], static_cast<uint16_t>(r.value[1]));
    return;
  }
  if (r.kind != kRequestServe) return;
  const float leader_f = r.value[3];
  const uint8_t leader = leader_f >= 0.0f && leader_f < static_cast<float>(config_.anchors) ? static_cast<uint8_t>(leader_f) : 0;
  if (!ad_->running() && (asl_ != nullptr || leader != serve_leader_)) {
    // Serving after the ASL: the AD role in the slot of the swarm that remains (a new stack;
    // the ASL's exchanges, if any still run, are abandoned: the ASL is over for this AD).
    serve_leader_ = leader;
    build();
  }
  ad_->set_position(r.value);  // a serving AD announces the new one from its next poll
  if (!ad_->running()) arm(ad_->start(*air_));
}

uwb::EventHandler& LocoAlgorithm::handler() {
  if (asl_ != nullptr) return *asl_;
  if (ad_ != nullptr) return *ad_;
  return *node_;
}

void LocoAlgorithm::arm(uwb::TimeoutUs timeout_us) {
  if (timeout_us == uwb::kNoTimeout) {
    deadline_armed_ = false;
    return;
  }
  deadline_armed_ = true;
  deadline_us_ = clock_() + timeout_us;
}

uint32_t LocoAlgorithm::on_radio_event(const uwb::RadioEvent& event) {
  if (!initialized()) return kWaitForeverMs;
  if (event.type == uwb::RadioEventType::SoftwareTimeout) return on_event(LocoEvent::Timeout);
  arm(handler().on_event(*air_, event));
  take_requests();
  snapshot();
  return next_wait_ms();
}

uint32_t LocoAlgorithm::on_event(LocoEvent event) {
  if (!initialized()) return kWaitForeverMs;
  uwb::RadioEvent ev;
  bool deliver = true;
  switch (event) {
    case LocoEvent::PacketSent: ev = radio_.tx_done_event(); break;
    case LocoEvent::PacketReceived: ev = radio_.rx_good_event(); break;
    case LocoEvent::ReceiveTimeout: ev.type = uwb::RadioEventType::RxTimeout; break;
    case LocoEvent::ReceiveFailed: ev.type = uwb::RadioEventType::RxError; break;
    case LocoEvent::Timeout:
      if (deadline_armed_ && clock_() >= deadline_us_) {
        ++counters_.software_timeouts;
        ev.type = uwb::RadioEventType::SoftwareTimeout;
      } else {
        ++counters_.spurious_wakes;
        deliver = false;
      }
      break;
  }
  if (deliver) arm(handler().on_event(*air_, ev));
  take_requests();
  snapshot();
  return next_wait_ms();
}

uint32_t LocoAlgorithm::next_wait_ms() const {
  uint32_t cap = kWaitForeverMs;
  if (ad_ != nullptr && !ad_->running()) cap = kRequestPollMs;  // also during the ASL: its serve request
  if (!deadline_armed_) return cap;
  const uint64_t now = clock_();
  if (deadline_us_ <= now) return 1;
  const uint64_t ms = (deadline_us_ - now + 999u) / 1000u;
  return ms < cap ? static_cast<uint32_t>(ms) : cap;
}

void LocoAlgorithm::on_range(const uwb::RangeResult& result) {
  if (asl_ != nullptr) asl_->on_range(result);  // its own polls' ranges (and the responder's, which it ignores)
  if (result.status == uwb::RangeStatus::Ok) {
    ++ranges_ok_;
  } else {
    ++ranges_failed_;
  }
}

bool LocoAlgorithm::anchor_position(uint8_t anchor_id, float out_m[3]) const {
  if (md_ == nullptr || anchor_id < config_.first_ad_id) return false;
  return md_->anchor_position(static_cast<uint8_t>(anchor_id - config_.first_ad_id), out_m);
}

uint8_t LocoAlgorithm::anchor_ids(uint8_t* out, int max_count) const {
  uint8_t n = 0;
  float p[3];
  if (md_ == nullptr) return 0;
  for (uint8_t k = 0; k < config_.anchors && n < max_count; ++k) {
    if (md_->anchor_position(k, p)) out[n++] = static_cast<uint8_t>(config_.first_ad_id + k);
  }
  return n;
}

bool LocoAlgorithm::ranging_converged(uint32_t min_ranges) const {
  if (md_ == nullptr || config_.anchors == 0) return false;
  for (uint8_t k = 0; k < config_.anchors; ++k) {
    if (md_->ranges_from(k) < min_ranges) return false;
  }
  return true;
}

}  // namespace landloc::cf
