// SPDX-License-Identifier: MIT
// core's Radio interface as physics: a DW1000-like transceiver on the simulated air.
// - its own crystal (ppm) and clock start value; 40-bit device time;
// - configured (register) vs true (hardware) TX/RX antenna delays;
// - frames take their DW1000 airtime; delayed TX on 512-tick steps, late if its preamble would
//   have had to start in the past (HPDWARN);
// - half duplex; RX with timeout; which frames are received, and which are lost to a collision,
//   its ReceptionModel decides (sim/uwb/reception_model.hpp);
// - events reach the software after a processing latency (interrupt → handler), so a reply
//   scheduled too soon is late, as on hardware;
// - time per state is metered for the energy figures.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/uwb/radio.hpp"
#include "sim/event_queue.hpp"
#include "sim/random.hpp"
#include "sim/uwb/device_clock.hpp"
#include "sim/uwb/dw1000_timing.hpp"
#include "sim/uwb/energy_meter.hpp"
#include "sim/uwb/medium.hpp"
#include "sim/uwb/reception_model.hpp"

namespace landloc::sim {

struct SimRadioConfig {
  uint32_t air_key = 0;  // stable identity on the air (channel streams, link biases)
  double crystal_ppm = 0.0;
  uint64_t clock_start_ticks = 0;
  // The antenna delay programmed in the DW1000 registers (REFERENCE.md §2: 16436 ticks) ...
  uint16_t tx_antenna_delay_ticks = 16436;
  uint16_t rx_antenna_delay_ticks = 16436;
  // ... and the one the hardware really has. A mismatch biases every range on this node by
  // (Δtx + Δrx)/2 · 4.69 mm per tick: how the LPS TWR offset of data/README §7 arises.
  double true_tx_antenna_delay_ticks = 16436.0;
  double true_rx_antenna_delay_ticks = 16436.0;
  // Interrupt → software reaction: uniform in [min, max]; REFERENCE.md §3 gives MCU turnarounds
  // of 50–150 µs.
  double latency_min_s = 50e-6;
  double latency_max_s = 150e-6;
  // The receiver must be on before this many preamble symbols have passed to acquire a frame
  // (half of the 128-symbol preamble; PAC 8).
  uint16_t acquisition_symbols = 64;
  // Preamble capture margin of the reception model (reception_model.hpp); infinity: none.
  double capture_margin_db = std::numeric_limits<double>::infinity();
  // σ of the carrier-integrator clock-offset estimate. Assumed; the DW1000 reports it to a
  // fraction of a ppm.
  double clock_offset_estimate_sigma_ppm = 0.05;
  double wake_up_s = 0.5e-3;  // REFERENCE.md §3: wake-up from (deep) sleep ≈ 0.5 ms
  PhyConfig phy{};
  RadioPowerModel power{};
};

struct SimRadioCounters {
  uint64_t tx_frames = 0;
  uint64_t tx_late = 0;
  uint64_t rx_good = 0;
  uint64_t rx_collisions = 0;  // frames lost to an overlap at this antenna
  uint64_t rx_timeouts = 0;
  uint64_t missed = 0;         // arrivals while not listening (off, transmitting, too late on)
};

class SimRadio final : public uwb::Radio, public AirReceiver {
 public:
  using EventSink = std::function<void(const uwb::RadioEvent&)>;

  SimRadio(EventQueue& queue, Medium& medium, const SimRadioConfig& config, uint64_t run_seed);
  ~SimRadio();
  SimRadio(const SimRadio&) = delete;
  SimRadio& operator=(const SimRadio&) = delete;

  // Where radio events go (the node's handler, via the software loop).
  void set_event_sink(EventSink sink) { sink_ = std::move(sink); }
  void set_position(const Eigen::Vector3d& p) { position_ = p; }
  const Eigen::Vector3d& position() const { return position_; }

  // uwb::Radio
  uint64_t device_time_ticks() override;
  uwb::RadioStatus transmit(const uwb::TxRequest& request) override;
  uwb::RadioStatus receive(uint16_t timeout_uus, bool delayed = false, uint64_t rx_time_ticks = 0) override;
  void idle() override;
  void sleep() override;
  void wake() override;
  uint16_t tx_antenna_delay_ticks() const override { return config_.tx_antenna_delay_ticks; }

  // AirReceiver
  uint32_t air_key() const override { return config_.air_key; }
  Eigen::Vector3d air_position() const override { return position_; }
  void on_arrival_start(const std::shared_ptr<const Arrival>& arrival) override;
  void on_arrival_end(const std::shared_ptr<const Arrival>& arrival) override;

  const DeviceClock& clock() const { return clock_; }
  const EnergyMeter& energy() const { return energy_; }
  EnergyMeter& energy() { return energy_; }
  const SimRadioCounters& counters() const { return counters_; }
  bool receiving() const { return rx_on_; }
  bool transmitting() const { return tx_ != nullptr; }
  const SimRadioConfig& config() const { return config_; }
  // The air key of the sender of the frame being handed to the event sink (RxGood only; 0
  // otherwise): lets the simulator tell an attacker's frame from a genuine one, which no
  // firmware can.
  uint32_t delivered_sender_key() const { return delivered_sender_key_; }

 private:
  struct PendingTx;
  void begin_tx();
  void end_tx();
  void start_rx(uint16_t timeout_uus);
  void stop_rx();
  void on_rx_timeout();
  void deliver(uwb::RadioEvent event, SimTime at, const uint8_t* data = nullptr, uint16_t length = 0);
  void update_power();
  SimTime uus(uint32_t n) const;
  bool asleep() const;

  EventQueue& queue_;
  Medium& medium_;
  SimRadioConfig config_;
  DeviceClock clock_;
  Rng rng_;
  EnergyMeter energy_;
  EventSink sink_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  SimRadioCounters counters_{};

  std::unique_ptr<PendingTx> tx_;
  std::shared_ptr<Transmission> on_air_;

  bool rx_on_ = false;
  SimTime rx_on_since_ = 0;
  EventId rx_timeout_event_ = kNoEvent;
  EventId rx_delayed_start_event_ = kNoEvent;
  ReceptionModel reception_;

  bool sleeping_ = false;
  SimTime awake_at_ = 0;
  SimTime last_delivery_ = 0;
  uint32_t pending_sender_key_ = 0;
  uint32_t delivered_sender_key_ = 0;
};

}  // namespace landloc::sim
