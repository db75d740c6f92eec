// SPDX-License-Identifier: MIT
// Authenticated beacons (core/swarm/beacon/beacon_auth.hpp, issue 18): a sealed beacon opens to
// the beacon that was sent; an unsealed, forged, altered, replayed or truncated one is rejected
// and counted by reason; other frames are not beacons; the trailer's cost in entries.
#include "core/swarm/beacon/beacon_auth.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/swarm/beacon/beacon_anchor.hpp"

namespace landloc::swarm {
namespace {

const uint8_t kKey[16] = {0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6, 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
const uint8_t kWrongKey[16] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};

Beacon beacon(uint8_t seq, uint8_t entries) {
  Beacon b;
  b.seq = seq;
  b.tx_timestamp = 0xFFFFFFFF00ull + seq;
  b.position_mm[0] = 2000;
  b.position_mm[1] = -2000;
  b.position_mm[2] = 30;
  b.entry_count = entries;
  for (uint8_t i = 0; i < entries; ++i) b.entries[i] = {static_cast<uint8_t>(i + 1), static_cast<uint8_t>(seq - 1), 1000u * i};
  return b;
}

// On air: the sealed (or plain) bytes + 2 FCS bytes.
std::vector<uint8_t> on_air(const Beacon& b, uint8_t src, uwb::FrameAuth* auth) {
  std::vector<uint8_t> bytes(uwb::kMaxFrameLength, 0);
  const size_t n = encode_sealed_beacon(b, src, auth, bytes.data(), bytes.size());
  bytes.resize(n == 0 ? 0 : n + uwb::kFcsLength);
  return bytes;
}

uint32_t rejected(const uwb::FrameAuth& a, uwb::AuthReject r) { return a.counters().rejected[static_cast<int>(r)]; }

TEST(BeaconAuth, SealedBeaconOpensToTheBeaconSent) {
  uwb::FrameAuth tx, rx;
  tx.set_key(kKey, 4);
  rx.set_key(kKey, 0);
  for (uint8_t seq = 0; seq < 5; ++seq) {
    const Beacon sent = beacon(seq, 3);
    const auto air = on_air(sent, 2, &tx);
    ASSERT_EQ(air.size(), uwb::kMinFrameLength + beacon_payload_length(3) + uwb::kAuthTrailerLength);
    EXPECT_EQ(air[3], kBeaconFrameType | uwb::kAuthFlag);
    Beacon got;
    uint8_t src = 0;
    ASSERT_EQ(open_beacon(&rx, air.data(), air.size(), &src, &got), BeaconOpen::Ok);
    EXPECT_EQ(src, 2);
    EXPECT_EQ(got.seq, seq);
    EXPECT_EQ(got.tx_timestamp, sent.tx_timestamp);
    EXPECT_EQ(got.position_mm[1], -2000);
    ASSERT_EQ(got.entry_count, 3);
    EXPECT_EQ(got.entries[2].rx_timestamp, 2000u);
  }
  EXPECT_EQ(rx.counters().accepted, 5u);
  EXPECT_EQ(rx.counters().total_rejected(), 0u);
  EXPECT_EQ(tx.counters().sealed, 5u);
}

TEST(BeaconAuth, ForgedReplayedAlteredTruncatedAndPlainBeaconsAreRejectedAndCounted) {
  uwb::FrameAuth tx, rx, attacker;
  tx.set_key(kKey, 1);
  rx.set_key(kKey, 0);
  attacker.set_key(kWrongKey, 1);
  Beacon got;
  uint8_t src = 0;
  const auto first = on_air(beacon(1, 3), 0, &tx);
  const auto second = on_air(beacon(2, 3), 0, &tx);
  ASSERT_EQ(open_beacon(&rx, second.data(), second.size(), &src, &got), BeaconOpen::Ok);
  // `first` never reached this receiver: replayed after `second`, it is a replay all the same.
  EXPECT_EQ(open_beacon(&rx, first.data(), first.size(), &src, &got), BeaconOpen::Rejected);
  EXPECT_EQ(open_beacon(&rx, second.data(), second.size(), &src, &got), BeaconOpen::Rejected);
  EXPECT_EQ(rejected(rx, uwb::AuthReject::Replay), 2u);
  // A forgery under AD0's id with a key of its own, and the genuine beacon sent plain.
  const auto forged = on_air(beacon(3, 3), 0, &attacker);
  EXPECT_EQ(open_beacon(&rx, forged.data(), forged.size(), &src, &got), BeaconOpen::Rejected);
  EXPECT_EQ(rejected(rx, uwb::AuthReject::BadMac), 1u);
  const auto plain = on_air(beacon(3, 3), 0, nullptr);
  EXPECT_EQ(open_beacon(&rx, plain.data(), plain.size(), &src, &got), BeaconOpen::Rejected);
  EXPECT_EQ(rejected(rx, uwb::AuthReject::MissingTag), 1u);
  // Every flipped bit of the signed bytes of a fresh beacon (the position above all).
  const auto fresh = on_air(beacon(4, 3), 0, &tx);
  int flips = 0;
  for (size_t byte = 0; byte + uwb::kFcsLength < fresh.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> x = fresh;
      x[byte] = static_cast<uint8_t>(x[byte] ^ (1u << bit));
      const BeaconOpen r = open_beacon(&rx, x.data(), x.size(), &src, &got);
      EXPECT_NE(r, BeaconOpen::Ok) << byte << ":" << bit;
      ++flips;
    }
  }
  // Cut inside the trailer: truncated.
  std::vector<uint8_t> cut(fresh.begin(), fresh.begin() + 12);
  EXPECT_EQ(open_beacon(&rx, cut.data(), cut.size(), &src, &got), BeaconOpen::Rejected);
  EXPECT_EQ(rejected(rx, uwb::AuthReject::Truncated), 1u);
  // After all that the genuine beacon still passes: nothing above moved the sender's counter.
  EXPECT_EQ(open_beacon(&rx, fresh.data(), fresh.size(), &src, &got), BeaconOpen::Ok);
  EXPECT_EQ(rx.counters().accepted, 2u);
  EXPECT_GT(flips, 300);
}

TEST(BeaconAuth, OtherFramesAreNotBeaconsAndSecurityOffDecodesPlain) {
  uwb::FrameAuth rx;
  rx.set_key(kKey, 0);
  Beacon got;
  uint8_t src = 0;
  const uint8_t poll[] = {uwb::kControlByte, 0, 10, 0x01, 1, 2, 0, 0};
  const uint8_t foreign[] = {0x41, 0x88, 0, 0x08, 1, 2, 3, 0, 0};
  EXPECT_EQ(open_beacon(&rx, poll, sizeof poll, &src, &got), BeaconOpen::NotABeacon);
  EXPECT_EQ(open_beacon(&rx, foreign, sizeof foreign, &src, &got), BeaconOpen::NotABeacon);
  EXPECT_EQ(open_beacon(&rx, poll, 3, &src, &got), BeaconOpen::NotABeacon);
  EXPECT_EQ(open_beacon(&rx, nullptr, 20, &src, &got), BeaconOpen::NotABeacon);
  EXPECT_EQ(rx.counters().total_rejected(), 0u);
  // Security off: plain beacons decode, sealed ones (type 0x88) are of an unknown type.
  uwb::FrameAuth tx;
  tx.set_key(kKey, 0);
  const auto plain = on_air(beacon(1, 2), 1, nullptr);
  const auto sealed = on_air(beacon(1, 2), 1, &tx);
  EXPECT_EQ(open_beacon(nullptr, plain.data(), plain.size(), &src, &got), BeaconOpen::Ok);
  EXPECT_EQ(open_beacon(nullptr, sealed.data(), sealed.size(), &src, &got), BeaconOpen::NotABeacon);
}

TEST(BeaconAuth, TheTrailerLeavesRoomForThirteenEntries) {
  EXPECT_EQ(kMaxSealedBeaconPeers, 13);
  EXPECT_EQ(kMaxSealedBeaconAnchors, 14);
  uwb::FrameAuth tx;
  tx.set_key(kKey, 0);
  EXPECT_EQ(on_air(beacon(0, kMaxSealedBeaconPeers), 0, &tx).size(),
            uwb::kMinFrameLength + beacon_payload_length(kMaxSealedBeaconPeers) + uwb::kAuthTrailerLength);
  EXPECT_LE(on_air(beacon(0, kMaxSealedBeaconPeers), 0, &tx).size(), uwb::kMaxFrameLength);
  EXPECT_TRUE(on_air(beacon(0, kMaxSealedBeaconPeers + 1), 0, &tx).empty());
  uwb::FrameAuth keyless;
  EXPECT_TRUE(on_air(beacon(0, 1), 0, &keyless).empty());  // no key: nothing sealed
}

// A radio that accepts everything and records nothing: BeaconAnchorRole::start needs one.
struct NullRadio final : uwb::Radio {
  uint64_t device_time_ticks() override { return 0; }
  uwb::RadioStatus transmit(const uwb::TxRequest&) override { return uwb::RadioStatus::Ok; }
  uwb::RadioStatus receive(uint16_t, bool, uint64_t) override { return uwb::RadioStatus::Ok; }
  void idle() override {}
  void sleep() override {}
  void wake() override {}
  uint16_t tx_antenna_delay_ticks() const override { return 0; }
};

TEST(BeaconAuth, AnAnchorWithSecurityRefusesASchedulesItsBeaconsCannotHold) {
  uwb::FrameAuth auth;
  auth.set_key(kKey, 0);
  NullRadio radio;
  BeaconAnchorConfig c;
  c.schedule.anchors = kMaxSealedBeaconAnchors + 1;
  c.schedule.cycle_us = 20000;
  ASSERT_TRUE(c.schedule.valid());
  BeaconAnchorRole unsealed(c);
  unsealed.start(radio);
  EXPECT_TRUE(unsealed.running());
  BeaconAnchorRole sealed(c);
  sealed.set_auth(&auth);
  sealed.start(radio);
  EXPECT_FALSE(sealed.running());
  c.schedule.anchors = kMaxSealedBeaconAnchors;
  BeaconAnchorRole too_tight(c);  // 14 entries fit, but the plain schedule leaves no time to seal
  too_tight.set_auth(&auth);
  too_tight.start(radio);
  EXPECT_FALSE(too_tight.running());
  c.schedule = sealed_beacon_schedule(c.schedule);
  BeaconAnchorRole fits(c);
  fits.set_auth(&auth);
  fits.start(radio);
  EXPECT_TRUE(fits.running());
}

// Issue 18: the AD fixes its beacon's TX timestamp when its timer fires program_lead_us before
// the RMARKER, then seals the beacon and programs the delayed TX, which the DW1000 must have
// before the preamble starts (139 µs before the RMARKER). The plain lead leaves 31 µs, less than
// the seal's MCU time; the sealed schedule leaves the seal, the SPI transfer and timer slack, and
// a slot in which the previous AD's sealed beacon is also verified first.
TEST(BeaconAuth, TheSealedScheduleLeavesTheMcuTimeToSealBetweenTimestampAndTransmission) {
  // The budget covers what the STM32F405 measured (bench/results.json → mcu_instructions).
  EXPECT_GE(security::cmac_budget_instructions(sealed_beacon_signed_bytes(4)), 12949u);  // frame_mac_beacon
  EXPECT_GE(security::cmac_budget_instructions(sealed_beacon_signed_bytes(4)), 13676u);  // frame_verify_beacon
  EXPECT_GE(security::cmac_budget_instructions(16), 4606u);                              // frame_verify_poll
  EXPECT_EQ(security::cmac_blocks(sealed_beacon_signed_bytes(4)), 3u);
  EXPECT_EQ(sealed_beacon_air_bytes(4), 52u);
  // At least the measured instructions at 168 MHz (one per cycle: 77 µs for a 4-AD beacon).
  EXPECT_GE(security::cmac_mcu_us(sealed_beacon_signed_bytes(4)), 12949u / 168u + 1u);
  BeaconSchedule plain;
  EXPECT_FALSE(leaves_time_to_seal(plain)) << "the plain lead covers the seal: the sealed schedule is not needed";
  EXPECT_LT(plain.program_lead_us - kPreambleAndSfdUs, security::cmac_mcu_us(sealed_beacon_signed_bytes(4)));
  for (uint8_t m = 2; m <= kMaxSealedBeaconAnchors; ++m) {
    plain.anchors = m;
    const BeaconSchedule s = sealed_beacon_schedule(plain);
    EXPECT_TRUE(s.valid()) << int(m);
    EXPECT_TRUE(leaves_time_to_seal(s)) << int(m);
    const uint32_t seal = security::cmac_mcu_us(sealed_beacon_signed_bytes(m));
    EXPECT_GE(s.program_lead_us, kPreambleAndSfdUs + seal + beacon_tx_program_us(sealed_beacon_air_bytes(m))) << int(m);
    // The previous slot's beacon: its tail, the handler, its verification, then our lead.
    EXPECT_GE(s.slot_us, frame_tail_us(sealed_beacon_air_bytes(m)) + kBeaconHandlerLatencyUs + seal + s.program_lead_us);
    EXPECT_GE(s.cycle_us, uint32_t{m} * s.slot_us);
    EXPECT_EQ(s.anchors, m);
  }
  plain.anchors = 4;
  const BeaconSchedule s4 = sealed_beacon_schedule(plain);
  EXPECT_EQ(s4.program_lead_us, 325u);
  EXPECT_EQ(s4.slot_us, 690u);
  EXPECT_EQ(s4.cycle_us, 10000u);  // the 10 ms cycle holds the 2.76 ms burst
  // A longer cycle or slot than needed is kept.
  plain.slot_us = 2000;
  plain.cycle_us = 20000;
  EXPECT_EQ(sealed_beacon_schedule(plain).slot_us, 2000u);
  EXPECT_EQ(sealed_beacon_schedule(plain).cycle_us, 20000u);
}

}  // namespace
}  // namespace landloc::swarm
