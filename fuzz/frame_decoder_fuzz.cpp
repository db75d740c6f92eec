// SPDX-License-Identifier: MIT
// libFuzzer target: a frame as the radio delivers it (header + payload + 2 FCS bytes) through
// decode_frame, then through every payload decoder of the ranging and swarm messages.
//
// Properties checked besides "no crash, no UB" (each traps on violation):
// - decode_frame accepts exactly the frames the format allows (6..127 bytes, 0xDE, type 1..7):
//   a second, independent statement of the rule, so a wrong accept or a wrong reject shows.
// - It never reads the FCS bytes: they are cut off the buffer ASan watches.
// - The codec is canonical (the header is fixed, the payload opaque): an accepted frame
//   re-encodes to the same bytes. Likewise every payload a decoder accepts re-encodes to the
//   same type and payload, since each field has one encoding.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/swarm/swarm_messages.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"

namespace {

using namespace landloc;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

bool same_payload(const uwb::Frame& a, const uwb::Frame& b) {
  return a.type == b.type && a.payload_length == b.payload_length &&
         std::memcmp(a.payload, b.payload, a.payload_length) == 0;
}

void check_ranging_payloads(const uwb::Frame& f) {
  uwb::Frame again = f;
  uwb::PollPayload poll;
  if (uwb::decode_poll(f, &poll) == uwb::PayloadStatus::Ok) {
    check(static_cast<uint8_t>(poll.method) < uwb::kTwrMethodCount);
    uwb::encode_poll(poll, &again);
    check(same_payload(f, again));
  }
  uwb::ResponsePayload response;
  if (uwb::decode_response(f, &response) == uwb::PayloadStatus::Ok) {
    uwb::encode_response(response, &again);
    check(same_payload(f, again));
  }
  uwb::FinalPayload final_msg;
  if (uwb::decode_final(f, &final_msg) == uwb::PayloadStatus::Ok) {
    uwb::encode_final(final_msg, f.type == uwb::FrameType::Final4, &again);
    check(same_payload(f, again));
  }
  uwb::ResultPayload result;
  if (uwb::decode_result(f, &result) == uwb::PayloadStatus::Ok) {
    check(result.range_m > -1e6f && result.range_m < 1e6f);  // a range, never NaN / inf
    uwb::encode_result(result, &again);
    check(same_payload(f, again));
  }
}

// Swarm messages travel in UserMessage payloads; their encoders write a raw payload buffer.
void check_swarm_payloads(const uwb::Frame& f) {
  uint8_t out[uwb::kMaxPayloadLength] = {};
  auto reencodes = [&](uint8_t n) { return n == f.payload_length && std::memcmp(out, f.payload, n) == 0; };
  uint8_t value = 0;
  if (swarm::decode_md_count(f, &value)) {
    check(value > 0);
    check(reencodes(swarm::encode_md_count(value, out)));
  }
  if (swarm::decode_asl_start(f, &value)) check(reencodes(swarm::encode_asl_start(value, out)));
  swarm::AslPairReport pairs[swarm::kMaxAnchors];
  uint8_t count = 0;
  if (swarm::decode_asl_report(f, &value, pairs, &count)) {
    check(count <= swarm::kMaxAnchors);
    check(reencodes(swarm::encode_asl_report(value, pairs, count, out)));
  }
  float xyz[swarm::kMaxAnchors][3];
  if (swarm::decode_asl_coordinates(f, xyz, &count)) {
    check(count <= swarm::kMaxAnchors);
    check(reencodes(swarm::encode_asl_coordinates(xyz, count, out)));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The decoder may look at frame_length − 2 bytes only: give it a buffer of exactly that many
  // (when there are that many), so a read of the FCS is a heap overflow ASan reports.
  const size_t visible = size >= uwb::kFcsLength ? size - uwb::kFcsLength : size;
  const std::vector<uint8_t> bytes(data, data + visible);
  const uint8_t* input = bytes.empty() ? data : bytes.data();

  uwb::Frame f;
  const uwb::DecodeStatus status = uwb::decode_frame(input, size, &f);
  const char* text = uwb::to_string(status);
  check(text != nullptr && text[0] != '\0' && std::strcmp(text, "invalid status") != 0);

  const bool allowed = size >= 6 && size <= 127 && data[0] == 0xDE && data[3] >= 1 && data[3] <= 7;
  check((status == uwb::DecodeStatus::Ok) == allowed);
  if (status != uwb::DecodeStatus::Ok) return 0;

  check(f.payload_length == size - 6);
  uint8_t out[uwb::kMaxFrameLength] = {};
  const size_t n = uwb::encode_frame(f, out, sizeof out);
  check(n == visible && std::memcmp(out, data, n) == 0);

  check_ranging_payloads(f);
  check_swarm_payloads(f);
  return 0;
}
