// SPDX-License-Identifier: MIT
#include "sim/uwb/sim_radio.hpp"

#include <algorithm>
#include <array>

#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"

namespace landloc::sim {
namespace {
constexpr uint64_t kRadioStreamKey = 0x5AD10;
// One tick in picoseconds.
constexpr double kTickPs = 1e12 / uwb::kTickRateHz;
}  // namespace

struct SimRadio::PendingTx {
  std::array<uint8_t, uwb::kMaxFrameLength> bytes{};
  uint16_t frame_length = 0;  // with FCS
  SimTime start = 0, rmarker = 0, end = 0;
  uint64_t tx_timestamp = 0;
  bool wait_for_response = false;
  uint32_t rx_delay_uus = 0;
  uint16_t rx_timeout_uus = 0;
  EventId start_event = kNoEvent;
  EventId end_event = kNoEvent;
};

SimRadio::SimRadio(EventQueue& queue, Medium& medium, const SimRadioConfig& config, uint64_t run_seed)
    : queue_(queue),
      medium_(medium),
      config_(config),
      clock_(config.crystal_ppm, config.clock_start_ticks),
      rng_(Rng::stream(run_seed, {kRadioStreamKey, config.air_key})),
      energy_(config.power),
      reception_(ReceptionConfig{config.acquisition_symbols, config.capture_margin_db, config.phy}) {
  energy_.reset(queue_.now());
  medium_.attach(this);
}

SimRadio::~SimRadio() {
  medium_.detach(this);
  if (tx_) {
    queue_.cancel(tx_->start_event);
    queue_.cancel(tx_->end_event);
  }
  queue_.cancel(rx_timeout_event_);
  queue_.cancel(rx_delayed_start_event_);
}

SimTime SimRadio::uus(uint32_t n) const {
  return static_cast<SimTime>(static_cast<double>(n) * static_cast<double>(uwb::kTicksPerUus) * kTickPs /
                              (1.0 + config_.crystal_ppm * 1e-6));
}

bool SimRadio::asleep() const { return sleeping_ || queue_.now() < awake_at_; }

void SimRadio::update_power() {
  RadioPowerState s = RadioPowerState::Idle;
  if (sleeping_) {
    s = RadioPowerState::Sleep;
  } else if (on_air_) {
    s = RadioPowerState::Tx;
  } else if (rx_on_) {
    s = RadioPowerState::Rx;
  }
  if (s != energy_.state()) energy_.set_state(s, queue_.now());
}

uint64_t SimRadio::device_time_ticks() { return clock_.ticks_floor(queue_.now()); }

uwb::RadioStatus SimRadio::transmit(const uwb::TxRequest& request) {
  if (request.data == nullptr || request.length == 0 || request.length + uwb::kFcsLength > uwb::kMaxFrameLength) {
    return uwb::RadioStatus::InvalidArgument;
  }
  if (asleep() || tx_) return uwb::RadioStatus::Busy;
  stop_rx();
  const SimTime now = queue_.now();
  const auto frame_length = static_cast<uint16_t>(request.length + uwb::kFcsLength);
  const FrameTiming timing = frame_timing(config_.phy, frame_length);

  uint64_t rmarker_ticks = 0;
  SimTime rmarker = 0;
  if (request.delayed) {
    rmarker_ticks = uwb::delayed_tx_instant(request.tx_time_ticks);
    rmarker = clock_.true_time_of(rmarker_ticks, now);
    if (rmarker - timing.preamble_and_sfd < now) {
      ++counters_.tx_late;
      return uwb::RadioStatus::Late;
    }
  } else {
    // The transmitter starts at once; its RMARKER falls on the next 512-tick step.
    const SimTime earliest = now + timing.preamble_and_sfd;
    const uint64_t d = clock_.ticks_floor(earliest);
    rmarker_ticks = uwb::wrap40((d + uwb::kDelayedTxLowMask) & ~uwb::kDelayedTxLowMask);
    rmarker = clock_.true_time_of(rmarker_ticks, earliest);
  }

  tx_ = std::make_unique<PendingTx>();
  std::copy(request.data, request.data + request.length, tx_->bytes.begin());
  tx_->frame_length = frame_length;  // the FCS bytes stay zero: receivers here never corrupt bits
  tx_->rmarker = rmarker;
  tx_->start = rmarker - timing.preamble_and_sfd;
  tx_->end = rmarker + timing.phr_and_data;
  tx_->tx_timestamp = uwb::wrap40(rmarker_ticks + config_.tx_antenna_delay_ticks);
  tx_->wait_for_response = request.wait_for_response;
  tx_->rx_delay_uus = request.rx_delay_uus;
  tx_->rx_timeout_uus = request.rx_timeout_uus;
  tx_->start_event = queue_.schedule_at(tx_->start, [this] { begin_tx(); });
  tx_->end_event = queue_.schedule_at(tx_->end, [this] { end_tx(); });
  return uwb::RadioStatus::Ok;
}

void SimRadio::begin_tx() {
  auto t = std::make_shared<Transmission>();
  t->sender_key = config_.air_key;
  t->bytes = tx_->bytes;
  t->frame_length = tx_->frame_length;
  // The digital RMARKER leaves the antenna after the hardware's true TX delay.
  const auto antenna = static_cast<SimTime>(config_.true_tx_antenna_delay_ticks * kTickPs);
  t->start = tx_->start + antenna;
  t->rmarker = tx_->rmarker + antenna;
  t->end = tx_->end + antenna;
  t->sender_clock_ppm = config_.crystal_ppm;
  on_air_ = t;
  ++counters_.tx_frames;
  update_power();
  medium_.transmit(t, position_);
}

void SimRadio::end_tx() {
  const std::unique_ptr<PendingTx> done = std::move(tx_);
  on_air_.reset();
  update_power();
  uwb::RadioEvent ev;
  ev.type = uwb::RadioEventType::TxDone;
  ev.timestamp_ticks = done->tx_timestamp;
  deliver(ev, queue_.now());
  if (done->wait_for_response) {
    const uint16_t timeout = done->rx_timeout_uus;
    if (done->rx_delay_uus == 0) {
      start_rx(timeout);
    } else {
      rx_delayed_start_event_ = queue_.schedule_in(uus(done->rx_delay_uus), [this, timeout] {
        rx_delayed_start_event_ = kNoEvent;
        start_rx(timeout);
      });
    }
  }
}

uwb::RadioStatus SimRadio::receive(uint16_t timeout_uus, bool delayed, uint64_t rx_time_ticks) {
  if (asleep() || tx_) return uwb::RadioStatus::Busy;
  stop_rx();
  if (!delayed) {
    start_rx(timeout_uus);
    return uwb::RadioStatus::Ok;
  }
  const SimTime at = clock_.true_time_of(uwb::delayed_tx_instant(rx_time_ticks), queue_.now());
  if (at < queue_.now()) return uwb::RadioStatus::Late;
  rx_delayed_start_event_ = queue_.schedule_at(at, [this, timeout_uus] {
    rx_delayed_start_event_ = kNoEvent;
    start_rx(timeout_uus);
  });
  return uwb::RadioStatus::Ok;
}

void SimRadio::start_rx(uint16_t timeout_uus) {
  rx_on_ = true;
  rx_on_since_ = queue_.now();
  reception_.drop_lock();
  update_power();
  if (timeout_uus > 0) rx_timeout_event_ = queue_.schedule_in(uus(timeout_uus), [this] { on_rx_timeout(); });
}

void SimRadio::stop_rx() {
  queue_.cancel(rx_timeout_event_);
  queue_.cancel(rx_delayed_start_event_);
  rx_timeout_event_ = rx_delayed_start_event_ = kNoEvent;
  rx_on_ = false;
  reception_.drop_lock();
  update_power();
}

void SimRadio::on_rx_timeout() {
  rx_timeout_event_ = kNoEvent;
  if (!rx_on_ || reception_.locked()) return;
  rx_on_ = false;
  update_power();
  ++counters_.rx_timeouts;
  uwb::RadioEvent ev;
  ev.type = uwb::RadioEventType::RxTimeout;
  deliver(ev, queue_.now());
}

void SimRadio::idle() {
  if (tx_) {
    queue_.cancel(tx_->start_event);
    queue_.cancel(tx_->end_event);
    tx_.reset();
  }
  if (on_air_) {
    on_air_->aborted = true;  // receivers see a truncated frame
    on_air_.reset();
  }
  stop_rx();
}

void SimRadio::sleep() {
  idle();
  sleeping_ = true;
  update_power();
}

void SimRadio::wake() {
  if (!sleeping_) return;
  sleeping_ = false;
  awake_at_ = queue_.now() + from_seconds(config_.wake_up_s);
  update_power();
}

void SimRadio::on_arrival_start(const std::shared_ptr<const Arrival>& arrival) {
  switch (reception_.on_arrival_start(arrival, rx_on_, rx_on_since_)) {
    case ArrivalStart::Missed:
      ++counters_.missed;
      return;
    case ArrivalStart::Interferer:
      return;
    case ArrivalStart::Acquired:
      queue_.cancel(rx_timeout_event_);  // preamble detected: the frame-wait timeout stops
      rx_timeout_event_ = kNoEvent;
      return;
  }
}

void SimRadio::on_arrival_end(const std::shared_ptr<const Arrival>& arrival) {
  const ArrivalEnd outcome = reception_.on_arrival_end(arrival);
  if (outcome == ArrivalEnd::NotLocked) return;
  rx_on_ = false;  // the DW1000 stops receiving after a frame unless re-enabled
  update_power();
  uwb::RadioEvent ev;
  if (outcome != ArrivalEnd::Good) {
    ++counters_.rx_collisions;
    ev.type = uwb::RadioEventType::RxError;
    deliver(ev, queue_.now());
    return;
  }
  ++counters_.rx_good;
  ev.type = uwb::RadioEventType::RxGood;
  const auto rx_delay = static_cast<SimTime>(config_.true_rx_antenna_delay_ticks * kTickPs);
  ev.timestamp_ticks = uwb::wrap40(clock_.ticks_nearest(arrival->rmarker + rx_delay) - config_.rx_antenna_delay_ticks);
  ev.quality.rx_power_dbm = arrival->channel.rx_power_dbm;
  ev.quality.first_path_power_dbm = arrival->channel.first_path_power_dbm;
  const double offset =
      ((1.0 + arrival->tx->sender_clock_ppm * 1e-6) / (1.0 + config_.crystal_ppm * 1e-6) - 1.0) * 1e6 +
      rng_.normal(0.0, config_.clock_offset_estimate_sigma_ppm);
  ev.quality.clock_offset_ppm = static_cast<float>(offset);
  pending_sender_key_ = arrival->tx->sender_key;
  deliver(ev, queue_.now(), arrival->tx->bytes.data(), arrival->tx->frame_length);
}

void SimRadio::deliver(uwb::RadioEvent event, SimTime at, const uint8_t* data, uint16_t length) {
  const SimTime latency = from_seconds(rng_.uniform(config_.latency_min_s, config_.latency_max_s));
  // The software sees events in the order the radio raised them.
  const SimTime t = std::max(at + latency, last_delivery_);
  last_delivery_ = t;
  std::array<uint8_t, uwb::kMaxFrameLength> buffer{};
  if (data != nullptr) std::copy(data, data + length, buffer.begin());
  event.frame_length = length;
  const uint32_t sender = data != nullptr ? pending_sender_key_ : 0;
  auto hand_over = [this, event, buffer, sender]() mutable {
    if (event.frame_length > 0) event.data = buffer.data();
    delivered_sender_key_ = sender;
    if (sink_) sink_(event);
  };
  static_assert(sizeof(hand_over) <= EventAction::kInline, "kept inside the event, not on the heap");
  queue_.schedule_at(t, std::move(hand_over));
}

}  // namespace landloc::sim
