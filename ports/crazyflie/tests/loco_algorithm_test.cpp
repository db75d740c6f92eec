// SPDX-License-Identifier: MIT
// The Loco-deck glue: core's stack driven through LocoAlgorithm by deck events, two fake
// DW1000s exchanging frames over a fake air (fixed time of flight, true antenna delays equal to
// the configured ones, crystals off by ±ppm), the app's appInit/callbacks, the flight sequence.
#include "loco_algorithm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app_config.hpp"
#include "core/uwb/device_time.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"
#include "fake_firmware.hpp"
#include "flight_sequence.hpp"

namespace landloc::cf {
namespace {

uint64_t fake_clock() { return fake::now_us(); }

constexpr double kC = 299702547.0;

struct CollectingSink final : RangeSink {
  struct Entry {
    uint8_t id;
    float pos[3];
    float range;
    float std_dev;
  };
  std::vector<Entry> got;
  void on_distance(uint8_t id, const float p[3], float r, float s) override { got.push_back({id, {p[0], p[1], p[2]}, r, s}); }
};

// Two devices in the air, `distance_m` apart. Each step takes the one pending transmission,
// stamps it, delivers TxDone to its sender and RxGood to a listening peer.
struct Air {
  struct Side {
    dwDevice_t dev;
    LocoAlgorithm algo;
  };
  Side side[2];
  double distance_m = 3.0;
  uint16_t antenna_delay = 16436;
  uint32_t frames = 0;

  bool step() {
    for (int s = 0; s < 2; ++s) {
      dwDevice_t& tx = side[s].dev;
      if (!tx.tx_pending) continue;
      const uint64_t instant = tx.delayed ? (tx.dx_time & ~uint64_t{0x1FF}) : uwb::add40(fake::device_ticks(tx, fake::now_s), 640000);
      const double t_tx = fake::time_of_ticks(tx, instant);
      if (t_tx > fake::now_s) fake::now_s = t_tx;
      tx.tx_pending = false;
      tx.tx_stamp = instant;
      tx.mode = tx.wait4resp ? FakeMode::Rx : FakeMode::Idle;
      dwDevice_t& rx = side[1 - s].dev;
      const bool heard = rx.mode == FakeMode::Rx;
      if (heard) {
        // Antenna at digital + TX delay, flight, RX delay back to the digital stamp.
        const double t_rx = t_tx + distance_m / kC;
        rx.rx_stamp = uwb::add40(fake::device_ticks(rx, t_rx), 2 * antenna_delay);
        rx.rx_data = tx.tx_data;
        rx.mode = FakeMode::Idle;
      }
      ++frames;
      fake::now_s += 100e-6;  // interrupt latency
      side[s].algo.on_event(LocoEvent::PacketSent);
      if (heard) {
        fake::now_s += 50e-6;
        side[1 - s].algo.on_event(LocoEvent::PacketReceived);
      }
      return true;
    }
    return false;
  }
  void run(int max_steps = 20) {
    for (int i = 0; i < max_steps && step(); ++i) {
    }
  }
};

AppConfig anchor_config() {
  AppConfig c;
  c.role = UwbRole::Anchor;
  c.id = 3;
  c.first_peer = 10;
  c.peer_count = 1;
  c.poll_period_ms = 20;
  c.position_m[0] = -2.0f;
  c.position_m[1] = 2.0f;
  c.position_m[2] = 0.0f;
  return c;
}

AppConfig tag_config() {
  AppConfig c;
  c.role = UwbRole::Tag;
  c.id = 10;
  c.range_std_dev_m = 0.1f;
  return c;
}

class LocoAlgorithmTest : public ::testing::Test {
 protected:
  void SetUp() override { fake::reset(); }
};

TEST_F(LocoAlgorithmTest, TagListensAndWaitsForever) {
  dwDevice_t dev;
  LocoAlgorithm algo;
  CollectingSink sink;
  algo.init(&dev, tag_config(), &sink, fake_clock);
  EXPECT_EQ(dev.mode, FakeMode::Rx);
  EXPECT_FALSE(dev.rxwtoe_on_chip);
  EXPECT_EQ(algo.on_event(LocoEvent::Timeout), kWaitForeverMs);  // the deck's 2 s probe
  EXPECT_EQ(algo.counters().spurious_wakes, 1u);
  EXPECT_EQ(algo.counters().software_timeouts, 0u);
}

TEST_F(LocoAlgorithmTest, AnchorPollsOnItsScheduleWithItsPosition) {
  dwDevice_t dev;
  LocoAlgorithm algo;
  algo.init(&dev, anchor_config(), nullptr, fake_clock);
  // First poll after (id % 8 + 1) / 8 of a period: 4/8 × 20 ms.
  EXPECT_EQ(algo.on_event(LocoEvent::Timeout), 10u);
  EXPECT_FALSE(dev.tx_pending);
  fake::now_s += 0.010;
  const uint32_t wait = algo.on_event(LocoEvent::Timeout);
  ASSERT_TRUE(dev.tx_pending);
  EXPECT_EQ(algo.counters().polls_started, 1u);
  EXPECT_EQ(wait, 10u);  // core's 10 ms watchdog
  uwb::Frame f;
  ASSERT_EQ(uwb::decode_frame(dev.tx_data.data(), dev.tx_data.size() + 2, &f), uwb::DecodeStatus::Ok);
  EXPECT_EQ(f.type, uwb::FrameType::RangeInitCoords);
  EXPECT_EQ(f.src, 3);
  EXPECT_EQ(f.dst, 10);
  EXPECT_TRUE(dev.wait4resp);
  EXPECT_EQ(dev.w4r_tim, 300u);
  EXPECT_EQ(dev.rx_fwto, 800);
}

TEST_F(LocoAlgorithmTest, SoftwareTimeoutOnlyOnceCoresDeadlinePassed) {
  dwDevice_t dev;
  LocoAlgorithm algo;
  AppConfig c = anchor_config();
  c.poll_period_ms = 1000;
  algo.init(&dev, c, nullptr, fake_clock);
  fake::now_s += 0.5;
  algo.on_event(LocoEvent::Timeout);  // poll sent; nobody answers
  ASSERT_EQ(algo.counters().polls_started, 1u);
  fake::now_s += 0.004;
  EXPECT_EQ(algo.on_event(LocoEvent::Timeout), 6u);  // early wake: 6 ms of the watchdog remain
  EXPECT_EQ(algo.counters().software_timeouts, 0u);
  fake::now_s += 0.0061;
  algo.on_event(LocoEvent::Timeout);
  EXPECT_EQ(algo.counters().software_timeouts, 1u);
  EXPECT_EQ(algo.counters().ranges_failed, 1u);  // Aborted
  EXPECT_EQ(algo.node()->owner(), nullptr);
}

TEST_F(LocoAlgorithmTest, DsTwrThroughTwoAdaptersFeedsTheTagsEstimator) {
  Air air;
  air.side[0].dev.ppm = 15.0;
  air.side[1].dev.ppm = -12.0;
  air.side[1].dev.clock_offset_ticks = 123456789012ull;
  CollectingSink sink;
  air.side[0].algo.init(&air.side[0].dev, anchor_config(), nullptr, fake_clock);
  air.side[1].algo.init(&air.side[1].dev, tag_config(), &sink, fake_clock);
  for (int round = 0; round < 3; ++round) {
    fake::now_s += 0.020;
    air.side[0].algo.on_event(LocoEvent::Timeout);
    air.run();
  }
  EXPECT_EQ(air.frames, 9u);  // poll, response, final × 3
  ASSERT_EQ(sink.got.size(), 3u);
  for (const auto& e : sink.got) {
    EXPECT_EQ(e.id, 3);
    EXPECT_NEAR(e.range, 3.0f, 0.01f);
    EXPECT_FLOAT_EQ(e.pos[0], -2.0f);
    EXPECT_FLOAT_EQ(e.pos[1], 2.0f);
    EXPECT_FLOAT_EQ(e.std_dev, 0.1f);
  }
  float p[3];
  ASSERT_TRUE(air.side[1].algo.anchor_position(3, p));
  EXPECT_FLOAT_EQ(p[0], -2.0f);
  uint8_t ids[4];
  EXPECT_EQ(air.side[1].algo.anchor_ids(ids, 4), 1);
  EXPECT_EQ(ids[0], 3);
  EXPECT_EQ(air.side[0].algo.counters().ranges_ok, 3u);
  EXPECT_EQ(air.side[1].dev.mode, FakeMode::Rx);  // listening again
}

// SS-TWR leaves the range on the initiator, with the carrier-integrator correction: checks the
// sign convention the adapter converts the DW1000 integrator with.
struct SsObserver final : uwb::RangingObserver {
  std::vector<uwb::RangeResult> got;
  void on_range(const uwb::RangeResult& r) override { got.push_back(r); }
};

float ss_range(double initiator_ppm, double responder_ppm, bool correct) {
  fake::reset();
  dwDevice_t a, b;
  a.ppm = initiator_ppm;
  b.ppm = responder_ppm;
  // The chip's raw integrator: Decawave's conversion (raw × 3.7193 Hz × −1e6 / 3993.6 MHz) is
  // positive when the local RX clock is slower than the remote TX, so the raw value is positive
  // when the local (receiving) clock is the faster one.
  const double local_minus_remote_ppm = initiator_ppm - responder_ppm;
  const int32_t integ = static_cast<int32_t>(std::lround(local_minus_remote_ppm / -kCarrierIntToPpm));
  const uint32_t raw = static_cast<uint32_t>(integ) & 0x1FFFFFu;
  a.carrier_int[0] = static_cast<uint8_t>(raw);
  a.carrier_int[1] = static_cast<uint8_t>(raw >> 8);
  a.carrier_int[2] = static_cast<uint8_t>(raw >> 16);
  Dw1000Radio ra, rb;
  ra.attach(&a, Dw1000RadioConfig{});
  rb.attach(&b, Dw1000RadioConfig{});
  uwb::TwrConfig cfg;
  cfg.ss_clock_correction = correct;
  SsObserver oa, ob;
  uwb::Node na(1), nb(2);
  uwb::TwrInitiator ia(na, cfg, &oa);
  uwb::TwrResponder rsp(nb, cfg, &ob);
  nb.resume(rb);
  ia.start(ra, 2, uwb::TwrMethod::SingleSided);
  // Poll: a → b.
  const uint64_t poll_instant = fake::device_ticks(a, fake::now_s);
  a.tx_stamp = poll_instant;
  const double t_poll = fake::now_s;
  fake::now_s += 100e-6;
  na.on_event(ra, ra.tx_done_event());
  b.rx_stamp = uwb::add40(fake::device_ticks(b, t_poll + 5.0 / kC), 2 * 16436);
  b.rx_data = a.tx_data;
  nb.on_event(rb, rb.rx_good_event());
  // Response: b → a at b's programmed instant.
  const uint64_t resp_instant = b.dx_time & ~uint64_t{0x1FF};
  const double t_resp = fake::time_of_ticks(b, resp_instant);
  b.tx_stamp = resp_instant;
  fake::now_s = t_resp + 100e-6;
  nb.on_event(rb, rb.tx_done_event());
  a.rx_stamp = uwb::add40(fake::device_ticks(a, t_resp + 5.0 / kC), 2 * 16436);
  a.rx_data = b.tx_data;
  na.on_event(ra, ra.rx_good_event());
  return oa.got.empty() || !oa.got.back().has_range ? -1.0f : oa.got.back().range_m;
}

TEST_F(LocoAlgorithmTest, SsTwrClockCorrectionUsesTheIntegratorWithTheRightSign) {
  EXPECT_NEAR(ss_range(0.0, 0.0, true), 5.0f, 0.02f);
  const float uncorrected = ss_range(+10.0, -10.0, false);
  EXPECT_GT(std::fabs(uncorrected - 5.0f), 1.0f);  // ½·Db·Δe ≈ 2.6 m
  EXPECT_NEAR(ss_range(+10.0, -10.0, true), 5.0f, 0.05f);
  EXPECT_NEAR(ss_range(-15.0, +5.0, true), 5.0f, 0.05f);
}

TEST_F(LocoAlgorithmTest, ParametersAreClampedIntoAUsableConfiguration) {
  landloc_params_t p = {1, 255, 10, 2, 9, 0, 0, 16000, 1.0f, 2.0f, 0.0f, -1.0f, 0.0f, 0.0f};
  const AppConfig c = app_config_from(p);
  EXPECT_EQ(c.role, UwbRole::Anchor);
  EXPECT_EQ(c.id, 254);
  EXPECT_EQ(c.method, uwb::TwrMethod::DoubleSided3);
  EXPECT_EQ(c.poll_period_ms, kMinPollPeriodMs);
  EXPECT_FLOAT_EQ(c.range_std_dev_m, 0.25f);
  EXPECT_EQ(c.radio.tx_antenna_delay_ticks, 16000);
  const FlightPlan f = flight_plan_from(p);
  EXPECT_FLOAT_EQ(f.height_m, 0.1f);
  EXPECT_FLOAT_EQ(f.goto_s, 1.0f);
}

TEST_F(LocoAlgorithmTest, RoleChangeWaitsForTheExchangeToEnd) {
  dwDevice_t dev;
  LocoAlgorithm algo;
  algo.init(&dev, anchor_config(), nullptr, fake_clock);
  fake::now_s += 0.010;
  algo.on_event(LocoEvent::Timeout);
  ASSERT_NE(algo.node()->owner(), nullptr);
  algo.update_config(tag_config());
  EXPECT_EQ(algo.config().role, UwbRole::Anchor);  // exchange in progress
  algo.on_event(LocoEvent::ReceiveTimeout);
  algo.update_config(tag_config());
  EXPECT_EQ(algo.config().role, UwbRole::Tag);
  EXPECT_EQ(algo.node()->id(), 10);
}

TEST(FlightSequenceTest, TakeoffGoToLandThenOnGround) {
  FlightSequence f;
  FlightPlan plan;
  plan.height_m = 0.8f;
  plan.target_m[0] = 1.5f;
  plan.target_m[1] = -0.5f;
  EXPECT_EQ(f.step(0, false, plan).command, FlightCommand::None);
  FlightStep s = f.step(100, true, plan);
  ASSERT_EQ(s.command, FlightCommand::Takeoff);
  EXPECT_FLOAT_EQ(s.position_m[2], 0.8f);
  EXPECT_EQ(f.step(2000, true, plan).command, FlightCommand::None);
  s = f.step(2100, true, plan);
  ASSERT_EQ(s.command, FlightCommand::GoTo);
  EXPECT_FLOAT_EQ(s.position_m[0], 1.5f);
  EXPECT_FLOAT_EQ(s.position_m[1], -0.5f);
  EXPECT_FLOAT_EQ(s.position_m[2], 0.8f);
  EXPECT_EQ(f.step(6100, true, plan).command, FlightCommand::Land);
  EXPECT_EQ(f.step(8100, true, plan).command, FlightCommand::None);
  EXPECT_EQ(f.phase(), FlightPhase::OnGround);
  EXPECT_EQ(f.step(9000, true, plan).command, FlightCommand::None);  // needs a new 0 → 1
}

TEST(FlightSequenceTest, ClearingTheTriggerInFlightLandsAtOnce) {
  FlightSequence f;
  FlightPlan plan;
  f.step(0, true, plan);
  EXPECT_EQ(f.step(500, false, plan).command, FlightCommand::Land);
  EXPECT_EQ(f.phase(), FlightPhase::Landing);
}

TEST(AppGlueTest, AppInitTakesTheDecksTwrSlotAndStartsItsTask) {
  fake::reset();
  appInit();
  ASSERT_NE(uwbTwrTagAlgorithm.init, nullptr);
  ASSERT_NE(uwbTwrTagAlgorithm.onEvent, nullptr);
  EXPECT_NE(fake::created_task, nullptr);
  dwDevice_t dev;
  landlocParams.role = 0;
  uwbTwrTagAlgorithm.init(&dev);
  EXPECT_EQ(dev.mode, FakeMode::Rx);
  EXPECT_EQ(uwbTwrTagAlgorithm.onEvent(&dev, eventTimeout), MAX_TIMEOUT);
  EXPECT_TRUE(uwbTwrTagAlgorithm.isRangingOk());
  point_t p;
  EXPECT_FALSE(uwbTwrTagAlgorithm.getAnchorPosition(3, &p));
  // A poll with coordinates arrives: the tag answers with a delayed response.
  uint8_t bytes[32];
  uwb::PollPayload pp;
  pp.sequence = 1;
  pp.method = uwb::TwrMethod::DoubleSided3;
  pp.has_position = true;
  pp.position_mm[0] = -2000;
  pp.position_mm[1] = 2000;
  uwb::Frame poll;
  poll.src = 3;
  poll.dst = landlocParams.id;
  uwb::encode_poll(pp, &poll);
  const size_t n = uwb::encode_frame(poll, bytes, sizeof bytes);
  ASSERT_GT(n, 0u);
  dev.rx_data.assign(bytes, bytes + n);
  dev.rx_stamp = fake::device_ticks(dev, fake::now_s);
  fake::now_s += 100e-6;
  const uint32_t wait = uwbTwrTagAlgorithm.onEvent(&dev, eventPacketReceived);
  EXPECT_TRUE(dev.tx_pending);
  EXPECT_TRUE(dev.delayed);
  EXPECT_GE(wait, 1u);
  EXPECT_LE(wait, 10u);
}

}  // namespace
}  // namespace landloc::cf
