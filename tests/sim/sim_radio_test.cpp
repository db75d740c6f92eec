// SPDX-License-Identifier: MIT
#include "sim/uwb/sim_radio.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/uwb/device_time.hpp"
#include "sim/uwb/uwb_testbed.hpp"

namespace landloc::sim {
namespace {

struct Probe {
  Probe(UwbTestbed& bed, uint32_t key, const Eigen::Vector3d& p, double ppm = 0.0) {
    SimRadioConfig c;
    c.air_key = key;
    c.crystal_ppm = ppm;
    radio = std::make_unique<SimRadio>(bed.queue(), bed.medium(), c, bed.seed());
    radio->set_position(p);
    radio->set_event_sink([this](const uwb::RadioEvent& e) { events.push_back(e); });
  }
  std::unique_ptr<SimRadio> radio;
  std::vector<uwb::RadioEvent> events;
  int count(uwb::RadioEventType t) const {
    int n = 0;
    for (const auto& e : events) n += e.type == t;
    return n;
  }
};

const uint8_t kFrame[8] = {0xDE, 1, 2, 0x07, 1, 2, 3, 4};

uwb::TxRequest request(bool delayed = false, uint64_t at = 0) {
  uwb::TxRequest r;
  r.data = kFrame;
  r.length = sizeof kFrame;
  r.delayed = delayed;
  r.tx_time_ticks = at;
  return r;
}

TEST(SimRadio, DelayedTxTimestampIsThePredictedOneAndRxSeesTheTimeOfFlight) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0}), b(bed, 2, {6, 0, 0});
  b.radio->receive(0);
  const uint64_t at = a.radio->device_time_ticks() + uwb::uus_to_ticks(1000) + 123;  // not on a 512 step
  ASSERT_EQ(a.radio->transmit(request(true, at)), uwb::RadioStatus::Ok);
  bed.run_for(0.01);
  ASSERT_EQ(a.count(uwb::RadioEventType::TxDone), 1);
  EXPECT_EQ(a.events[0].timestamp_ticks, uwb::predicted_tx_timestamp(at, 16436));
  ASSERT_EQ(b.count(uwb::RadioEventType::RxGood), 1);
  const uwb::RadioEvent& rx = b.events[0];
  ASSERT_EQ(rx.frame_length, sizeof kFrame + 2);
  // Both clocks start at 0 with no offset: RX − TX timestamps = time of flight (6 m ≈ 1279 ticks).
  const double tof_ticks = 6.0 / uwb::kSpeedOfLightAirMps * uwb::kTickRateHz;
  EXPECT_NEAR(static_cast<double>(uwb::diff40(rx.timestamp_ticks, a.events[0].timestamp_ticks)), tof_ticks, 1.0);
}

TEST(SimRadio, DelayedTxInThePastIsLate) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0});
  bed.run_for(0.001);
  // The preamble alone takes 138 µs: 20 µs ahead is already too late, as 1 ms in the past is.
  const uint64_t now = a.radio->device_time_ticks();
  EXPECT_EQ(a.radio->transmit(request(true, now + uwb::seconds_to_ticks(20e-6))), uwb::RadioStatus::Late);
  EXPECT_EQ(a.radio->transmit(request(true, now - uwb::seconds_to_ticks(1e-3))), uwb::RadioStatus::Late);
  EXPECT_EQ(a.radio->counters().tx_late, 2u);
  bed.run_for(0.01);
  EXPECT_TRUE(a.events.empty());
  const uint64_t later = a.radio->device_time_ticks();
  EXPECT_EQ(a.radio->transmit(request(true, later + uwb::seconds_to_ticks(300e-6))), uwb::RadioStatus::Ok);
  EXPECT_EQ(a.radio->transmit(request()), uwb::RadioStatus::Busy);  // one TX at a time
}

TEST(SimRadio, InvalidFramesAreRefused) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0});
  uwb::TxRequest r = request();
  r.length = 126;  // + 2 FCS > 127
  EXPECT_EQ(a.radio->transmit(r), uwb::RadioStatus::InvalidArgument);
  r.data = nullptr;
  EXPECT_EQ(a.radio->transmit(r), uwb::RadioStatus::InvalidArgument);
}

TEST(SimRadio, ReceiveTimesOutAfterItsTimeoutPlusSoftwareLatency) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0});
  a.radio->receive(100);
  bed.run_for(0.000102);  // 100 uus = 102.6 µs: not yet
  EXPECT_TRUE(a.events.empty());
  bed.run_for(0.001);
  ASSERT_EQ(a.count(uwb::RadioEventType::RxTimeout), 1);
  EXPECT_FALSE(a.radio->receiving());
}

TEST(SimRadio, OverlappingFramesCollideAtTheReceiver) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0}), c(bed, 3, {0, 2, 0}), b(bed, 2, {2, 0, 0});
  b.radio->receive(0);
  a.radio->transmit(request());
  bed.queue().schedule_in(from_microseconds(50), [&] { c.radio->transmit(request()); });
  bed.run_for(0.01);
  EXPECT_EQ(b.count(uwb::RadioEventType::RxGood), 0);
  EXPECT_EQ(b.count(uwb::RadioEventType::RxError), 1);
  EXPECT_EQ(b.radio->counters().rx_collisions, 1u);
}

TEST(SimRadio, HalfDuplexAndLateReceiverMissFrames) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0}), b(bed, 2, {2, 0, 0});
  a.radio->transmit(request());
  b.radio->transmit(request());  // b is transmitting too: hears nothing
  bed.run_for(0.001);
  EXPECT_EQ(b.count(uwb::RadioEventType::RxGood), 0);
  // Receiver turned on 150 µs into a frame: past the acquisition window.
  a.events.clear();
  a.radio->transmit(request());
  bed.queue().schedule_in(from_microseconds(150), [&] { b.radio->receive(0); });
  bed.run_for(0.001);
  EXPECT_EQ(b.count(uwb::RadioEventType::RxGood), 0);
  EXPECT_GE(b.radio->counters().missed, 1u);
}

TEST(SimRadio, EnergyFollowsTheRadioState) {
  UwbTestbed bed(ideal_channel());
  Probe a(bed, 1, {0, 0, 0});
  a.radio->receive(0);
  bed.run_for(0.5);
  a.radio->sleep();
  bed.run_for(0.5);
  const SimTime now = bed.queue().now();
  EXPECT_NEAR(a.radio->energy().seconds_in(RadioPowerState::Rx, now), 0.5, 1e-9);
  EXPECT_NEAR(a.radio->energy().seconds_in(RadioPowerState::Sleep, now), 0.5, 1e-9);
  EXPECT_NEAR(a.radio->energy().average_power_w(now), 0.5 * 0.357 / 1.0, 1e-3);
  // Asleep, the radio refuses work until woken, and waking takes 0.5 ms.
  EXPECT_EQ(a.radio->receive(0), uwb::RadioStatus::Busy);
  a.radio->wake();
  EXPECT_EQ(a.radio->receive(0), uwb::RadioStatus::Busy);
  bed.run_for(0.0006);
  EXPECT_EQ(a.radio->receive(0), uwb::RadioStatus::Ok);
}

}  // namespace
}  // namespace landloc::sim
