// SPDX-License-Identifier: MIT
// libFuzzer target: the authenticated frame decoder (core/uwb/frame_auth.hpp). Input: a mode
// byte, a flip position and a flip mask, then a frame as the radio delivers it (header + payload
// + trailer + 2 FCS bytes), opened by a receiver that holds the fuzz key (the seeds,
// fuzz/corpus/frame_auth, are sealed with it).
//   mode bit 0: open the frame twice (a replay);  bit 1: then open a copy with the byte at the
//   flip position (within the signed bytes) XORed with the mask;  bit 2: the same again through
//   the beacon path (core/swarm/beacon/beacon_auth.hpp: open_encoded, then decode_beacon) on a
//   second receiver;  bit 3: the same again through the broadcast DS-TWR path
//   (core/swarm/broadcast_twr/broadcast_auth.hpp: open_broadcast, then the response or poll
//   decoder, as the frame's type byte says; 0x0A for any other type) on a third receiver, and
//   the frame once through open_broadcast without security.
// Properties checked besides "no crash, no UB" (each traps on violation):
// - An accepted frame is either a plain frame of an untrusted type, decoded as decode_frame
//   decodes it, or a flagged frame of a trusted type whose tag an independent AES-CMAC confirms,
//   whose payload is the bytes before the 12-byte trailer, from an admitted sender.
// - Nothing is accepted twice: a second open of an accepted authenticated frame is a Replay.
// - A copy with any flipped bit of the signed bytes is never accepted as authenticated (it may
//   pass only as a plain frame of an untrusted type, as anyone may send).
// - Every rejection is counted under exactly one reason.
// - Beacon path: an accepted beacon was flagged (type 0x88), its tag confirms, and it is what
//   decode_beacon reads from the frame with the flag cleared and the trailer removed; the same
//   replay and flip properties hold.
// - Broadcast path: an accepted response or poll was flagged (0x8A / 0x89), its tag confirms,
//   and the plain copy is the frame with the flag cleared, the trailer removed and the FCS kept;
//   a rejection is counted once, NotOurs never; replay and flip as above. Without security only
//   an unflagged frame of the type is ours, copied unchanged.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/security/cmac.hpp"
#include "core/swarm/beacon/beacon_auth.hpp"
#include "core/swarm/broadcast_twr/broadcast_auth.hpp"
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/uwb/frame_auth.hpp"

namespace {

using namespace landloc;

// The fuzz key (also in make_seed_corpus.cpp): a test constant, never a drone's key.
const uint8_t kFuzzKey[16] = {0x66, 0x75, 0x7a, 0x7a, 0x2d, 0x6b, 0x65, 0x79, 0x2d, 0x6e, 0x6f, 0x74, 0x2d, 0x61, 0x2d, 0x6b};

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_accepted(const uint8_t* data, size_t size, const uwb::Frame& f) {
  const bool flagged = (data[3] & uwb::kAuthFlag) != 0;
  if (!flagged) {
    uwb::Frame plain;
    check(uwb::decode_frame(data, size, &plain) == uwb::DecodeStatus::Ok);
    check(!uwb::is_trusted_frame_type(plain.type));
    check(plain.type == f.type && plain.payload_length == f.payload_length &&
          std::memcmp(plain.payload, f.payload, f.payload_length) == 0);
    return;
  }
  check(uwb::is_trusted_frame_type(f.type));
  check(size == uwb::kHeaderLength + f.payload_length + uwb::kAuthTrailerLength + uwb::kFcsLength);
  check(std::memcmp(f.payload, data + uwb::kHeaderLength, f.payload_length) == 0);
  check(f.src == data[1] && f.dst == data[2] && f.src != uwb::kBroadcastId);
  security::Cmac cmac;
  cmac.set_key(kFuzzKey);
  const size_t signed_length = size - uwb::kFcsLength - uwb::kTagLength;
  check(cmac.verify(data, signed_length, data + signed_length, uwb::kTagLength));
}

uwb::OpenResult open_checked(uwb::FrameAuth& rx, const uint8_t* data, size_t size, uwb::Frame* f) {
  const uint32_t before = rx.counters().total_rejected();
  const uwb::OpenResult r = rx.open(data, size, f);
  const uint32_t after = rx.counters().total_rejected();
  check(after == before + (r.status == uwb::OpenStatus::Rejected ? 1u : 0u));
  if (r.status == uwb::OpenStatus::Ok) check_accepted(data, size, *f);
  return r;
}

swarm::BeaconOpen open_beacon_checked(uwb::FrameAuth& rx, const uint8_t* data, size_t size) {
  const uint32_t before = rx.counters().total_rejected();
  swarm::Beacon b;
  uint8_t src = 0;
  const swarm::BeaconOpen r = swarm::open_beacon(&rx, data, size, &src, &b);
  const uint32_t after = rx.counters().total_rejected();
  check(after == before + (r == swarm::BeaconOpen::Rejected ? 1u : 0u));
  if (r != swarm::BeaconOpen::Ok) return r;
  check(size >= uwb::kMinFrameLength + uwb::kAuthTrailerLength && data[3] == (swarm::kBeaconFrameType | uwb::kAuthFlag));
  security::Cmac cmac;
  cmac.set_key(kFuzzKey);
  const size_t signed_length = size - uwb::kFcsLength - uwb::kTagLength;
  check(cmac.verify(data, signed_length, data + signed_length, uwb::kTagLength));
  std::vector<uint8_t> plain(data, data + size - uwb::kAuthTrailerLength);
  plain[3] = swarm::kBeaconFrameType;
  swarm::Beacon expect;
  uint8_t expect_src = 0;
  check(swarm::decode_beacon(plain.data(), plain.size(), &expect_src, &expect) == swarm::BeaconDecodeStatus::Ok);
  check(expect_src == src && expect.seq == b.seq && expect.tx_timestamp == b.tx_timestamp &&
        expect.entry_count == b.entry_count && std::memcmp(expect.position_mm, b.position_mm, sizeof b.position_mm) == 0);
  return r;
}

// The broadcast type a frame is opened as: its own when it is a response or a poll (flagged or
// not), the response otherwise (then NotOurs).
uint8_t broadcast_type_of(const std::vector<uint8_t>& frame) {
  const uint8_t t = frame.size() > 3 ? static_cast<uint8_t>(frame[3] & ~uwb::kAuthFlag) : 0;
  return t == swarm::kBroadcastPollType ? t : swarm::kBroadcastResponseType;
}

// Runs the type's decoder on an opened frame (its verdict is the role's business; it must not
// read past the frame) and returns whether it decoded.
bool decode_broadcast(uint8_t type, const uint8_t* plain, size_t length) {
  uint8_t src = 0, dst = 0;
  if (type == swarm::kBroadcastPollType) {
    swarm::BroadcastPoll p;
    return swarm::decode_broadcast_poll(plain, length, &src, &p) == swarm::BroadcastDecodeStatus::Ok;
  }
  swarm::BroadcastResponse r;
  return swarm::decode_broadcast_response(plain, length, &src, &dst, &r) == swarm::BroadcastDecodeStatus::Ok;
}

swarm::BroadcastOpen open_broadcast_checked(uwb::FrameAuth* rx, const uint8_t* data, size_t size) {
  const std::vector<uint8_t> frame(data, data + size);
  const uint8_t type = broadcast_type_of(frame);
  const uint32_t before = rx != nullptr ? rx->counters().total_rejected() : 0;
  std::vector<uint8_t> plain(size + 1, 0xA5);
  size_t plain_length = 0;
  const swarm::BroadcastOpen r = swarm::open_broadcast(rx, type, data, size, plain.data(), &plain_length);
  if (rx != nullptr) {
    const uint32_t after = rx->counters().total_rejected();
    check(after == before + (r == swarm::BroadcastOpen::Rejected ? 1u : 0u));
  } else {
    check(r != swarm::BroadcastOpen::Rejected);
  }
  if (r != swarm::BroadcastOpen::Ok) return r;
  check(plain_length <= size);
  if (rx == nullptr) {
    check(data[3] == type && plain_length == size && std::memcmp(plain.data(), data, size) == 0);
  } else {
    check(size >= uwb::kMinFrameLength + uwb::kAuthTrailerLength && data[3] == (type | uwb::kAuthFlag));
    check(plain_length == size - uwb::kAuthTrailerLength);
    security::Cmac cmac;
    cmac.set_key(kFuzzKey);
    const size_t signed_length = size - uwb::kFcsLength - uwb::kTagLength;
    check(cmac.verify(data, signed_length, data + signed_length, uwb::kTagLength));
    const size_t body = plain_length - uwb::kFcsLength;
    check(plain[3] == type && std::memcmp(plain.data(), data, 3) == 0);
    check(std::memcmp(plain.data() + 4, data + 4, body - 4) == 0);
    check(plain[body] == data[size - 2] && plain[body + 1] == data[size - 1]);
  }
  check(plain[plain_length] == 0xA5);  // nothing written past the plain frame
  decode_broadcast(type, plain.data(), plain_length);
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* input, size_t size) {
  if (size < 3) return 0;
  const uint8_t mode = input[0];
  const uint8_t flip_at = input[1], flip_mask = input[2];
  // A private copy: ASan then catches any read past the frame.
  std::vector<uint8_t> frame(input + 3, input + size);
  uwb::FrameAuth rx;
  rx.set_key(kFuzzKey, 0);
  uwb::Frame f;
  const uwb::OpenResult first = open_checked(rx, frame.data(), frame.size(), &f);
  const bool authenticated_ok = first.status == uwb::OpenStatus::Ok && (frame[3] & uwb::kAuthFlag) != 0;
  if (mode & 1) {
    const uwb::OpenResult again = open_checked(rx, frame.data(), frame.size(), &f);
    if (authenticated_ok) check(again.status == uwb::OpenStatus::Rejected && again.reject == uwb::AuthReject::Replay);
  }
  if ((mode & 2) && frame.size() > uwb::kFcsLength && flip_mask != 0) {
    std::vector<uint8_t> altered = frame;
    const size_t at = flip_at % (altered.size() - uwb::kFcsLength);  // a signed byte, never the FCS
    altered[at] = static_cast<uint8_t>(altered[at] ^ flip_mask);
    const uwb::OpenResult r = open_checked(rx, altered.data(), altered.size(), &f);
    if (authenticated_ok && r.status == uwb::OpenStatus::Ok) check((altered[3] & uwb::kAuthFlag) == 0);
  }
  if (mode & 4) {
    uwb::FrameAuth brx;
    brx.set_key(kFuzzKey, 0);
    const bool beacon_ok = open_beacon_checked(brx, frame.data(), frame.size()) == swarm::BeaconOpen::Ok;
    if (mode & 1) {
      const swarm::BeaconOpen again = open_beacon_checked(brx, frame.data(), frame.size());
      if (beacon_ok) check(again == swarm::BeaconOpen::Rejected);
    }
    if ((mode & 2) && frame.size() > uwb::kFcsLength && flip_mask != 0) {
      std::vector<uint8_t> altered = frame;
      const size_t at = flip_at % (altered.size() - uwb::kFcsLength);
      altered[at] = static_cast<uint8_t>(altered[at] ^ flip_mask);
      const swarm::BeaconOpen r = open_beacon_checked(brx, altered.data(), altered.size());
      if (beacon_ok) check(r != swarm::BeaconOpen::Ok);
    }
  }
  if (mode & 8) {
    open_broadcast_checked(nullptr, frame.data(), frame.size());
    uwb::FrameAuth arx;
    arx.set_key(kFuzzKey, 0);
    const bool broadcast_ok = open_broadcast_checked(&arx, frame.data(), frame.size()) == swarm::BroadcastOpen::Ok;
    if (mode & 1) {
      const swarm::BroadcastOpen again = open_broadcast_checked(&arx, frame.data(), frame.size());
      if (broadcast_ok) {
        check(again == swarm::BroadcastOpen::Rejected);
        check(arx.counters().rejected[static_cast<int>(uwb::AuthReject::Replay)] == 1);
      }
    }
    if ((mode & 2) && frame.size() > uwb::kFcsLength && flip_mask != 0) {
      std::vector<uint8_t> altered = frame;
      const size_t at = flip_at % (altered.size() - uwb::kFcsLength);
      altered[at] = static_cast<uint8_t>(altered[at] ^ flip_mask);
      const swarm::BroadcastOpen r = open_broadcast_checked(&arx, altered.data(), altered.size());
      if (broadcast_ok) check(r != swarm::BroadcastOpen::Ok);
    }
  }
  return 0;
}
