// SPDX-License-Identifier: MIT
#include "core/uwb/frame_auth.hpp"

namespace landloc::uwb {
namespace {

bool bit(const uint8_t* set, uint8_t id) { return (set[id >> 3] >> (id & 7)) & 1; }
void set_bit(uint8_t* set, uint8_t id, bool on) {
  const uint8_t mask = static_cast<uint8_t>(1u << (id & 7));
  set[id >> 3] = static_cast<uint8_t>(on ? (set[id >> 3] | mask) : (set[id >> 3] & ~mask));
}

}  // namespace

const char* to_string(AuthReject reason) {
  switch (reason) {
    case AuthReject::Truncated: return "authenticated frame too short for its trailer";
    case AuthReject::MissingTag: return "trusted frame type without authentication";
    case AuthReject::BadMac: return "authentication tag does not match";
    case AuthReject::Replay: return "counter not newer than the last accepted (replay)";
    case AuthReject::StaleEpoch: return "epoch older than the sender's last (replay across a reboot)";
    case AuthReject::UnknownSender: return "sender id not admitted";
  }
  return "invalid reason";
}

const char* key_name(AuthReject reason) {
  switch (reason) {
    case AuthReject::Truncated: return "truncated";
    case AuthReject::MissingTag: return "missing_tag";
    case AuthReject::BadMac: return "bad_mac";
    case AuthReject::Replay: return "replay";
    case AuthReject::StaleEpoch: return "stale_epoch";
    case AuthReject::UnknownSender: return "unknown_sender";
  }
  return "invalid";
}

void FrameAuth::set_key(const uint8_t key[security::kAes128KeyLength], uint8_t epoch) {
  cmac_.set_key(key);
  epoch_ = epoch;
  counter_ = 0;
  admit_all_senders();
  forget_senders();  // counters under another key say nothing about this one
}

void FrameAuth::admit_all_senders() {
  for (uint8_t& b : admitted_) b = 0xFF;
  set_bit(admitted_, kBroadcastId, false);
}

void FrameAuth::admit_sender(uint8_t id, bool admitted) { set_bit(admitted_, id, admitted); }

void FrameAuth::forget_senders() {
  for (uint8_t& b : known_) b = 0;
}

size_t FrameAuth::seal(const Frame& frame, uint8_t* out, size_t capacity) {
  if (!is_trusted_frame_type(frame.type)) return encode_frame(frame, out, capacity);
  if (!has_key() || frame.payload_length > kMaxAuthPayloadLength) return 0;
  const size_t n = encode_frame(frame, out, capacity);
  return n == 0 ? 0 : seal_encoded(out, n, capacity);
}

size_t FrameAuth::seal_encoded(uint8_t* out, size_t n, size_t capacity) {
  if (!has_key() || out == nullptr || n < kHeaderLength || n + kAuthTrailerLength + kFcsLength > kMaxFrameLength ||
      capacity < n + kAuthTrailerLength) {
    return 0;
  }
  out[3] = static_cast<uint8_t>(out[3] | kAuthFlag);
  out[n] = epoch_;
  out[n + 1] = static_cast<uint8_t>(counter_);
  out[n + 2] = static_cast<uint8_t>(counter_ >> 8);
  out[n + 3] = static_cast<uint8_t>(counter_ >> 16);
  uint8_t tag[security::kCmacLength];
  cmac_.compute(out, n + kFreshnessLength, tag);
  for (size_t i = 0; i < kTagLength; ++i) out[n + kFreshnessLength + i] = tag[i];
  // The 24-bit counter runs out after 2^24 sealed frames — ≈ 56 h for an AD polling 4 MDs (one
  // sealed poll per 12 ms, paper §IV), ≈ 46 h for a beaconing AD (100 Hz) — then the sender
  // moves to the next epoch.
  if (counter_ == kMaxCounter) {
    counter_ = 0;
    epoch_ = static_cast<uint8_t>(epoch_ + 1);
  } else {
    ++counter_;
  }
  ++counters_.sealed;
  return n + kAuthTrailerLength;
}

OpenResult FrameAuth::reject(AuthReject reason) {
  ++counters_.rejected[static_cast<uint8_t>(reason)];
  OpenResult r;
  r.status = OpenStatus::Rejected;
  r.reject = reason;
  return r;
}

OpenResult FrameAuth::verify(const uint8_t* data, size_t frame_length, size_t* body_length) {
  const size_t body = frame_length - kFcsLength;  // header + payload + trailer
  if (body < kHeaderLength + kAuthTrailerLength) return reject(AuthReject::Truncated);
  if (!has_key()) return reject(AuthReject::BadMac);
  const uint8_t src = data[1];
  if (!bit(admitted_, src)) return reject(AuthReject::UnknownSender);
  const size_t signed_length = body - kTagLength;
  if (!cmac_.verify(data, signed_length, data + signed_length, kTagLength)) return reject(AuthReject::BadMac);
  const size_t f = signed_length - kFreshnessLength;
  const uint8_t epoch = data[f];
  const uint32_t counter = static_cast<uint32_t>(data[f + 1]) | (static_cast<uint32_t>(data[f + 2]) << 8) |
                           (static_cast<uint32_t>(data[f + 3]) << 16);
  if (bit(known_, src)) {
    const uint8_t last_epoch = static_cast<uint8_t>(last_[src] >> 24);
    const uint32_t last_counter = last_[src] & kMaxCounter;
    // Epochs compare as serial numbers (RFC 1982): up to 127 reboots ahead is newer. Within an
    // epoch the counter must exceed the last accepted one: strictly monotonic, no window. One
    // DW1000 sends one frame at a time and the air does not reorder them, so a genuine frame
    // never arrives after a later one of its sender; a lower counter is always a replay, also of
    // a frame this receiver never got (FrameAuth.MissedFrameReplayedLaterIsAReplay).
    const uint8_t ahead = static_cast<uint8_t>(epoch - last_epoch);
    if (ahead == 0 && counter <= last_counter) return reject(AuthReject::Replay);
    if (ahead >= 128) return reject(AuthReject::StaleEpoch);
  }
  set_bit(known_, src, true);
  last_[src] = (static_cast<uint32_t>(epoch) << 24) | counter;
  *body_length = f;
  ++counters_.accepted;
  return OpenResult{};
}

OpenResult FrameAuth::open(const uint8_t* data, size_t frame_length, Frame* out) {
  OpenResult result;
  const bool flagged = data != nullptr && frame_length >= kMinFrameLength && (data[3] & kAuthFlag) != 0;
  if (!flagged) {
    result.decode = decode_frame(data, frame_length, out);
    if (result.decode != DecodeStatus::Ok) {
      result.status = OpenStatus::DecodeError;
      return result;
    }
    if (is_trusted_frame_type(out->type)) return reject(AuthReject::MissingTag);
    return result;
  }
  // Check what decode_frame checks, on the header with the flag removed.
  if (frame_length > kMaxFrameLength || data[0] != kControlByte) {
    result.status = OpenStatus::DecodeError;
    result.decode = frame_length > kMaxFrameLength ? DecodeStatus::TooLong : DecodeStatus::BadControlByte;
    return result;
  }
  const uint8_t type = static_cast<uint8_t>(data[3] & ~kAuthFlag);
  if (!is_known_frame_type(type)) {
    result.status = OpenStatus::DecodeError;
    result.decode = DecodeStatus::UnknownType;
    return result;
  }
  // A flagged frame of an untrusted type is not ours to accept either: nobody sends one.
  if (!is_trusted_frame_type(static_cast<FrameType>(type))) return reject(AuthReject::BadMac);
  size_t f = 0;
  result = verify(data, frame_length, &f);
  if (result.status != OpenStatus::Ok) return result;
  out->src = data[1];
  out->dst = data[2];
  out->type = static_cast<FrameType>(type);
  const size_t n = f - kHeaderLength;
  out->payload_length = static_cast<uint8_t>(n);
  for (size_t i = 0; i < n; ++i) out->payload[i] = data[kHeaderLength + i];
  return result;
}

OpenResult FrameAuth::open_encoded(const uint8_t* data, size_t frame_length, uint8_t* plain, size_t* plain_length) {
  OpenResult result;
  if (data == nullptr || plain == nullptr || plain_length == nullptr || frame_length < kMinFrameLength ||
      frame_length > kMaxFrameLength || data[0] != kControlByte) {
    result.status = OpenStatus::DecodeError;
    result.decode = data == nullptr || plain == nullptr || plain_length == nullptr ? DecodeStatus::NullInput
                    : frame_length < kMinFrameLength                              ? DecodeStatus::TooShort
                    : frame_length > kMaxFrameLength                              ? DecodeStatus::TooLong
                                                                                  : DecodeStatus::BadControlByte;
    return result;
  }
  if ((data[3] & kAuthFlag) == 0) return reject(AuthReject::MissingTag);
  size_t body = 0;
  result = verify(data, frame_length, &body);
  if (result.status != OpenStatus::Ok) return result;
  for (size_t i = 0; i < body; ++i) plain[i] = data[i];
  plain[3] = static_cast<uint8_t>(plain[3] & ~kAuthFlag);
  plain[body] = data[frame_length - 2];  // the FCS, as the radio delivered it
  plain[body + 1] = data[frame_length - 1];
  *plain_length = body + kFcsLength;
  return result;
}

}  // namespace landloc::uwb
