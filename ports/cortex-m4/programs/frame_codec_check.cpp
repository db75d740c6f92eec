// SPDX-License-Identifier: MIT
// Frame codec on the MCU and on the host: encode/decode round trips of every USL frame type and
// every rejection of core/uwb/frame.hpp, and the ranging payload codecs of
// core/uwb/ranging/twr_payloads.hpp with their rejections. Each line prints what the codec
// returned; each check compares it with what the header promises.
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "core/uwb/frame.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"
#include "ports/cortex-m4/runtime/report.hpp"

using landloc::mcu::Report;
using namespace landloc::uwb;

namespace {

// Buffer as the radio hands it over: header + payload + 2 FCS bytes (not interpreted).
struct RxBuffer {
  uint8_t bytes[kMaxFrameLength + 2] = {};
  size_t length = 0;
};

RxBuffer with_fcs(const Frame& frame) {
  RxBuffer rx;
  const size_t n = encode_frame(frame, rx.bytes, sizeof rx.bytes);
  rx.bytes[n] = 0xA5;  // FCS bytes: any value
  rx.bytes[n + 1] = 0x5A;
  rx.length = n == 0 ? 0 : n + kFcsLength;
  return rx;
}

bool same_frame(const Frame& a, const Frame& b) {
  return a.src == b.src && a.dst == b.dst && a.type == b.type && a.payload_length == b.payload_length &&
         std::memcmp(a.payload, b.payload, a.payload_length) == 0;
}

void frame_round_trips(Report& r) {
  // Every type, with the shortest, a middle and the longest payload.
  const uint8_t lengths[] = {0, 13, static_cast<uint8_t>(kMaxPayloadLength)};
  for (uint8_t type = 1; type < kFrameTypeCount; ++type) {
    for (uint8_t length : lengths) {
      Frame sent;
      sent.src = static_cast<uint8_t>(0x10 + type);
      sent.dst = type == 7 ? kBroadcastId : static_cast<uint8_t>(0x20 + type);
      sent.type = static_cast<FrameType>(type);
      sent.payload_length = length;
      for (uint8_t k = 0; k < length; ++k) sent.payload[k] = static_cast<uint8_t>(k * 37 + type);
      const RxBuffer rx = with_fcs(sent);
      Frame got;
      const DecodeStatus status = decode_frame(rx.bytes, rx.length, &got);
      uint32_t checksum = 0;  // the wire bytes, so a host/MCU difference in layout shows
      for (size_t k = 0; k + kFcsLength < rx.length; ++k) checksum = checksum * 31u + rx.bytes[k];
      r.s("frame type").u(type).s("payload").u(length).s("wire_length").u(rx.length).s("wire_sum").u(checksum)
          .s("decode").s(to_string(status)).s("for_dst").u(is_for(got, sent.dst)).s("for_other").u(is_for(got, 0x42))
          .end();
      r.check(rx.length == kMinFrameLength + length, "encoded length = 4 + payload (+2 FCS)");
      r.check(rx.bytes[0] == kControlByte && rx.bytes[3] == type, "header bytes");
      r.check(status == DecodeStatus::Ok && same_frame(sent, got), "decode(encode(frame)) == frame");
      r.check(is_for(got, sent.dst) && is_for(got, 0x42) == (sent.dst == kBroadcastId), "destination filter");
    }
  }
}

void frame_rejections(Report& r) {
  Frame frame;
  frame.type = FrameType::Response;
  frame.payload_length = 9;
  RxBuffer rx = with_fcs(frame);
  Frame out;
  struct Case {
    const char* name;
    const uint8_t* data;
    size_t length;
    Frame* out;
    DecodeStatus expected;
  };
  uint8_t foreign[8] = {0x41, 1, 2, 3, 0, 0, 0, 0};
  uint8_t type0[8] = {kControlByte, 1, 2, 0x00, 0, 0, 0, 0};
  uint8_t type8[8] = {kControlByte, 1, 2, 0x08, 0, 0, 0, 0};
  uint8_t typeff[8] = {kControlByte, 1, 2, 0xFF, 0, 0, 0, 0};
  uint8_t long_frame[kMaxFrameLength + 1] = {kControlByte, 1, 2, 7};
  const Case cases[] = {
      {"null_data", nullptr, rx.length, &out, DecodeStatus::NullInput},
      {"null_out", rx.bytes, rx.length, nullptr, DecodeStatus::NullInput},
      {"length_0", rx.bytes, 0, &out, DecodeStatus::TooShort},
      {"length_5", rx.bytes, 5, &out, DecodeStatus::TooShort},
      {"length_6", rx.bytes, 6, &out, DecodeStatus::Ok},  // header + FCS, empty payload
      {"length_127", long_frame, kMaxFrameLength, &out, DecodeStatus::Ok},
      {"length_128", long_frame, kMaxFrameLength + 1, &out, DecodeStatus::TooLong},
      {"control_0x41", foreign, sizeof foreign, &out, DecodeStatus::BadControlByte},
      {"type_0x00", type0, sizeof type0, &out, DecodeStatus::UnknownType},
      {"type_0x08", type8, sizeof type8, &out, DecodeStatus::UnknownType},
      {"type_0xff", typeff, sizeof typeff, &out, DecodeStatus::UnknownType},
  };
  for (const Case& c : cases) {
    const DecodeStatus status = decode_frame(c.data, c.length, c.out);
    r.s("decode").s(c.name).s("->").u(static_cast<uint8_t>(status)).s(to_string(status)).end();
    r.check(status == c.expected, c.name);
  }
  r.check(out.payload_length == kMaxPayloadLength, "a 127-byte frame holds 121 payload bytes");

  uint8_t buffer[kMaxFrameLength] = {};
  Frame too_long;
  too_long.payload_length = kMaxPayloadLength + 1;
  const size_t n_long = encode_frame(too_long, buffer, sizeof buffer);
  const size_t n_small = encode_frame(frame, buffer, kHeaderLength + frame.payload_length - 1);
  const size_t n_exact = encode_frame(frame, buffer, kHeaderLength + frame.payload_length);
  const size_t n_null = encode_frame(frame, nullptr, sizeof buffer);
  r.s("encode payload_122").u(n_long).s("capacity_short").u(n_small).s("capacity_exact").u(n_exact).s("null_out")
      .u(n_null).end();
  r.check(n_long == 0 && n_small == 0 && n_null == 0 && n_exact == 13, "encode rejects what does not fit");
}

void poll_payloads(Report& r) {
  for (uint8_t method = 0; method < kTwrMethodCount; ++method) {
    for (bool coords : {false, true}) {
      PollPayload sent;
      sent.sequence = static_cast<uint8_t>(200 + method);
      sent.method = static_cast<TwrMethod>(method);
      sent.has_position = coords;
      const float position_m[3] = {-2.0f, 32.767f, 0.0174f * static_cast<float>(method)};
      const bool converted = position_to_mm(position_m, sent.position_mm);
      Frame frame;
      encode_poll(sent, &frame);
      PollPayload got;
      const PayloadStatus status = decode_poll(frame, &got);
      r.s("poll method").u(method).s("coords").u(coords).s("type").u(static_cast<uint8_t>(frame.type)).s("length")
          .u(frame.payload_length).s("status").u(static_cast<uint8_t>(status)).s("mm").i(got.position_mm[0])
          .i(got.position_mm[1]).i(got.position_mm[2]).end();
      r.check(converted && status == PayloadStatus::Ok && got.sequence == sent.sequence && got.method == sent.method &&
                  got.has_position == coords,
              "poll round trip");
      const int16_t z_mm[kTwrMethodCount] = {0, 17, 35};  // 0, 17.4, 34.8 mm
      r.check(coords ? got.position_mm[0] == -2000 && got.position_mm[1] == 32767 && got.position_mm[2] == z_mm[method]
                     : got.position_mm[0] == 0 && got.position_mm[1] == 0 && got.position_mm[2] == 0,
              "poll position in int16 mm, rounded to nearest");
    }
  }
  const float out_of_range[3] = {0.0f, 32.768f, 0.0f};
  const float not_finite[3] = {0.0f, 0.0f, __builtin_nanf("")};
  const float negative_edge[3] = {-32.767f, -0.0005f, -0.0015f};
  int16_t mm[3] = {0, 0, 0};
  const bool ok_range = position_to_mm(out_of_range, mm);
  const bool ok_nan = position_to_mm(not_finite, mm);
  const bool ok_edge = position_to_mm(negative_edge, mm);
  r.s("position_to_mm out_of_range").u(ok_range).s("nan").u(ok_nan).s("negative_edge").u(ok_edge).i(mm[0]).i(mm[1])
      .i(mm[2]).end();
  r.check(!ok_range && !ok_nan && ok_edge && mm[0] == -32767 && mm[1] == -1 && mm[2] == -2,
          "position_to_mm limits and rounding");
}

void timestamp_payloads(Report& r) {
  const uint32_t stamps[] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xDEADBEEFu, 0xFFFFFFFFu};
  for (uint32_t t : stamps) {
    Frame frame;
    const ResponsePayload response{static_cast<uint8_t>(t), t, ~t};
    encode_response(response, &frame);
    ResponsePayload got_response;
    const PayloadStatus s_response = decode_response(frame, &got_response);
    r.s("response").u(t).s("length").u(frame.payload_length).s("status").u(static_cast<uint8_t>(s_response))
        .u(got_response.poll_rx).u(got_response.resp_tx).end();
    r.check(s_response == PayloadStatus::Ok && frame.type == FrameType::Response && got_response.poll_rx == t &&
                got_response.resp_tx == ~t && got_response.sequence == response.sequence,
            "response round trip");
    for (bool report_back : {false, true}) {
      const FinalPayload final_msg{static_cast<uint8_t>(t >> 8), t, t ^ 0x5A5A5A5Au, t + 12345u};
      encode_final(final_msg, report_back, &frame);
      FinalPayload got;
      const PayloadStatus status = decode_final(frame, &got);
      r.s("final").u(t).s("report_back").u(report_back).s("type").u(static_cast<uint8_t>(frame.type)).s("status")
          .u(static_cast<uint8_t>(status)).u(got.poll_tx).u(got.resp_rx).u(got.final_tx).end();
      r.check(status == PayloadStatus::Ok && frame.payload_length == 13 &&
                  frame.type == (report_back ? FrameType::Final4 : FrameType::Final3) && got.poll_tx == final_msg.poll_tx &&
                  got.resp_rx == final_msg.resp_rx && got.final_tx == final_msg.final_tx &&
                  got.sequence == final_msg.sequence,
              "final round trip");
    }
  }
}

void result_payloads(Report& r) {
  const float ranges[] = {0.0f, 2.328209f, -0.25f, 999999.9f, 1e-30f};
  for (float range : ranges) {
    Frame frame;
    encode_result({77, range}, &frame);
    ResultPayload got;
    const PayloadStatus status = decode_result(frame, &got);
    r.s("result").f(range).s("status").u(static_cast<uint8_t>(status)).f(got.range_m).end();
    r.check(status == PayloadStatus::Ok && frame.payload_length == 5 && got.range_m == range && got.sequence == 77,
            "result round trip, bit exact");
  }
  const float rejected[] = {__builtin_nanf(""), __builtin_inff(), -__builtin_inff(), 1e6f, -1e6f};
  for (float range : rejected) {
    Frame frame;
    encode_result({1, range}, &frame);
    ResultPayload got;
    const PayloadStatus status = decode_result(frame, &got);
    r.s("result").f(range).s("status").u(static_cast<uint8_t>(status)).end();
    r.check(status == PayloadStatus::BadField, "a non-finite or absurd range is a bad field");
  }
}

void payload_rejections(Report& r) {
  Frame response;
  encode_response({1, 2, 3}, &response);
  Frame poll;
  encode_poll({1, TwrMethod::SingleSided, false, {0, 0, 0}}, &poll);
  Frame final4;
  encode_final({1, 2, 3, 4}, true, &final4);
  Frame result;
  encode_result({1, 1.0f}, &result);
  PollPayload p;
  ResponsePayload q;
  FinalPayload fin;
  ResultPayload res;
  struct Case {
    const char* name;
    PayloadStatus status;
    PayloadStatus expected;
  };
  Frame bad_method = poll;
  bad_method.payload[1] = kTwrMethodCount;
  Frame long_poll = poll;
  long_poll.payload_length = 8;
  Frame short_coords = poll;
  short_coords.type = FrameType::RangeInitCoords;
  Frame long_response = response;
  long_response.payload_length = 10;
  Frame short_final = final4;
  short_final.payload_length = 12;
  Frame long_result = result;
  long_result.payload_length = 6;
  const Case cases[] = {
      {"poll_from_response", decode_poll(response, &p), PayloadStatus::WrongType},
      {"response_from_poll", decode_response(poll, &q), PayloadStatus::WrongType},
      {"final_from_result", decode_final(result, &fin), PayloadStatus::WrongType},
      {"result_from_final", decode_result(final4, &res), PayloadStatus::WrongType},
      {"poll_method_3", decode_poll(bad_method, &p), PayloadStatus::BadField},
      {"poll_length_8", decode_poll(long_poll, &p), PayloadStatus::WrongLength},
      {"coords_length_2", decode_poll(short_coords, &p), PayloadStatus::WrongLength},
      {"response_length_10", decode_response(long_response, &q), PayloadStatus::WrongLength},
      {"final_length_12", decode_final(short_final, &fin), PayloadStatus::WrongLength},
      {"result_length_6", decode_result(long_result, &res), PayloadStatus::WrongLength},
  };
  for (const Case& c : cases) {
    r.s("payload_reject").s(c.name).s("->").u(static_cast<uint8_t>(c.status)).end();
    r.check(c.status == c.expected, c.name);
  }
}

}  // namespace

int landloc_run_checks(Report& r) {
  frame_round_trips(r);
  frame_rejections(r);
  poll_payloads(r);
  timestamp_payloads(r);
  result_payloads(r);
  payload_rejections(r);
  return r.failures();
}
