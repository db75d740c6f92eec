// SPDX-License-Identifier: MIT
// Operations whose executed instructions mcu_bench.sh counts on qemu netduinoplus2 (STM32F405,
// -Os hard float). Each runs once: the emulator has no cache or branch predictor to warm up, so
// the count depends only on the code path and the data. A count covers the operation's own
// function (loading its inputs from the context, calling core/, storing the results).
//   calibration_*    checks the counting itself (mcu_bench.sh subtracts calibration_empty from
//                    every count and requires calibration_nop10 to give 10)
//   frame_encode     a DS-TWR final (the largest ranging frame, 13-byte payload): payload codec
//                    + header into a TX buffer, as TwrInitiator sends it
//   frame_decode     the same frame from an RX buffer (17 bytes + FCS): header, then payload
//   ds_twr_tof       asymmetric DS-TWR ToF from four intervals (ds_twr_tof_ticks)
//   ds_twr_ratio_tof MILUV's double-response form (ds_twr_ratio_tof_ticks)
//   frame_mac_poll   seal a coordinate poll (8-byte payload: one AES-CMAC block) into a TX buffer
//   frame_verify_poll open it again on the receiver: MAC check, replay state, payload copy
//   frame_mac_asl_coordinates  seal the ASL coordinates of 4 ADs (26-byte payload, 3 blocks)
// (core/uwb/frame_auth.hpp; the key schedule and subkeys are set once, outside the count.)
// The EKF (predict, range/flow/ToF updates) and MDS (4, 8, 16 anchors) are added the same way:
// a context, an operation and one measure() call each, under the keys of bench/results.json's
// "mcu_instructions" (ekf_predict, ekf_update_range, …, mds_16).
#include <cmath>
#include <cstdint>

#include "core/estimation/ekf/ekf_core.hpp"
#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tof.hpp"
#include "core/estimation/mds/classical_mds.hpp"
#include "core/uwb/frame.hpp"
#include "core/uwb/frame_auth.hpp"
#include "core/uwb/ranging/ds_twr.hpp"
#include "core/uwb/ranging/twr_payloads.hpp"
#include "ports/cortex-m4/bench/bench_markers.hpp"

using landloc::mcu::measure;
using landloc::mcu::Report;
using namespace landloc::uwb;

namespace {

struct FrameCase {
  FinalPayload final_msg;
  Frame frame;
  uint8_t wire[kMaxFrameLength];
  size_t wire_length;
  DecodeStatus frame_status;
  PayloadStatus payload_status;
  FinalPayload decoded;
};

template <typename T>
T& as(void* context) {
  return *static_cast<T*>(context);
}

struct TofCase {
  const char* key;
  landloc::mcu::BenchOperation operation;
  uint32_t a, b, c, d;  // Ra, Db, Rb, Da or Ra, Db, Ra2, Db2
  float expected_ticks;
  float tof_ticks;
  bool ok;
};

// The ToF function is a template argument, so it is inlined as at a real call site.
template <bool (*tof_ticks)(uint32_t, uint32_t, uint32_t, uint32_t, float*)>
void tof_operation(void* context) {
  TofCase& x = as<TofCase>(context);
  x.ok = tof_ticks(x.a, x.b, x.c, x.d, &x.tof_ticks);
}

// One EKF step of each kind on a hovering, slightly tilted drone: predict over 10 ms, then one
// scalar update per model (flow = its two scalar updates).
struct EkfCase {
  landloc::est::Ekf ekf;
  landloc::est::ImuAverage imu;
  landloc::est::RangeMeasurement range;
  landloc::est::FlowMeasurement flow;
  landloc::est::TofMeasurement tof;
  landloc::est::SourceStatus status;
  int fused = 0;
};

// The same predict and range update with every optional bias state switched on (AugmentedEkf,
// 9 + 3 accelerometer + 8 range-bias states): what BiasStateConfig costs when it is used.
struct EkfBiasCase {
  landloc::est::AugmentedEkf ekf;
  landloc::est::ImuAverage imu;
  landloc::est::RangeMeasurement range;
  landloc::est::SourceStatus status;
  int fused = 0;
};

struct AuthCase {
  FrameAuth tx, rx;
  Frame frame, opened;
  uint8_t wire[kMaxFrameLength];
  size_t wire_length = 0;
  OpenResult verdict;
};

struct MdsCase {
  landloc::est::DistanceMatrix d;
  landloc::est::MdsResult result;
  bool gauge_ok = false;
};

void mds_operation(void* c) {
  MdsCase& x = as<MdsCase>(c);
  x.result = landloc::est::classical_mds(x.d, x.d.rows() == 4 ? 2 : 3);
  x.gauge_ok = landloc::est::fix_gauge(x.result.coordinates, x.d.rows() == 4 ? 2 : 3);
}

void make_mds_case(int n, MdsCase* c) {
  landloc::est::MdsCoordinates p = landloc::est::MdsCoordinates::Zero(n, 3);
  for (int i = 0; i < n; ++i) {  // a spiral: no three of the first anchors collinear
    const float a = 1.3f * static_cast<float>(i), rad = 2.5f - 0.08f * static_cast<float>(i);
    p(i, 0) = rad * std::cos(a);
    p(i, 1) = rad * std::sin(a);
    p(i, 2) = n == 4 ? 0.0f : 0.4f * static_cast<float>(i % 3) + 0.05f * static_cast<float>(i);
  }
  c->d.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c->d(i, j) = (p.row(i) - p.row(j)).norm();
  }
}

}  // namespace

int landloc_run_checks(Report& r) {
  measure(r, "calibration_empty", [](void*) {}, nullptr);
  measure(r, "calibration_nop10", [](void*) { asm volatile("nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop"); },
          nullptr);

  FrameCase f{};
  f.final_msg = {42, 0xFFFFF000u, 0x0354A2B1u, 0x0412C0DEu};
  f.frame.src = 3;
  f.frame.dst = 9;
  measure(r, "frame_encode", [](void* c) {
    FrameCase& x = as<FrameCase>(c);
    encode_final(x.final_msg, true, &x.frame);
    x.wire_length = encode_frame(x.frame, x.wire, sizeof x.wire);
  }, &f);
  r.check(f.wire_length == kHeaderLength + 13, "frame_encode wrote a 17-byte final");
  f.wire_length += kFcsLength;  // as the radio delivers it
  measure(r, "frame_decode", [](void* c) {
    FrameCase& x = as<FrameCase>(c);
    x.frame_status = decode_frame(x.wire, x.wire_length, &x.frame);
    if (x.frame_status == DecodeStatus::Ok) x.payload_status = decode_final(x.frame, &x.decoded);
  }, &f);
  r.check(f.frame_status == DecodeStatus::Ok && f.payload_status == PayloadStatus::Ok &&
              f.decoded.final_tx == f.final_msg.final_tx,
          "frame_decode got the final back");

  static AuthCase a;  // 2 × (replay table 1 kB + key state): static storage
  const uint8_t key[16] = {0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6, 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
  a.tx.set_key(key, 1);
  a.rx.set_key(key, 1);
  a.frame.src = 1;
  a.frame.dst = 12;
  {
    PollPayload poll;
    poll.sequence = 7;
    poll.has_position = true;
    poll.position_mm[0] = 2000;
    poll.position_mm[1] = -2000;
    encode_poll(poll, &a.frame);
  }
  measure(r, "frame_mac_poll", [](void* c) {
    AuthCase& x = as<AuthCase>(c);
    x.wire_length = x.tx.seal(x.frame, x.wire, sizeof x.wire);
  }, &a);
  r.check(a.wire_length == kHeaderLength + a.frame.payload_length + kAuthTrailerLength, "frame_mac_poll sealed the poll");
  a.wire_length += kFcsLength;
  measure(r, "frame_verify_poll", [](void* c) {
    AuthCase& x = as<AuthCase>(c);
    x.verdict = x.rx.open(x.wire, x.wire_length, &x.opened);
  }, &a);
  r.check(a.verdict.status == OpenStatus::Ok && a.opened.payload_length == a.frame.payload_length, "frame_verify_poll accepted it");
  a.frame.type = FrameType::UserMessage;
  a.frame.dst = kBroadcastId;
  a.frame.payload_length = 26;  // AslCoordinates of 4 ADs: kind, count, 4 × 6 bytes
  measure(r, "frame_mac_asl_coordinates", [](void* c) {
    AuthCase& x = as<AuthCase>(c);
    x.wire_length = x.tx.seal(x.frame, x.wire, sizeof x.wire);
  }, &a);
  r.check(a.wire_length == kHeaderLength + 26 + kAuthTrailerLength, "frame_mac_asl_coordinates sealed 26 bytes");

  // A 5 m exchange with 850 uus replies and ±20 ppm crystals; ToF 700 ticks with a 312 µs reply
  // and a second response 1.5 ms later, +10/−7 ppm (the synthetic cases of ds_twr_check.cpp).
  TofCase tof_cases[] = {
      {"ds_twr_tof", tof_operation<ds_twr_tof_ticks>, 55708846u, 55704486u, 72417964u, 72418728u, 1066.0f, 0.0f, false},
      {"ds_twr_ratio_tof", tof_operation<ds_twr_ratio_tof_ticks>, 19937650u, 19935911u, 95847358u, 95845729u, 700.0f,
       0.0f, false},
  };
  for (TofCase& t : tof_cases) {
    measure(r, t.key, t.operation, &t);
    r.check(t.ok && t.tof_ticks > t.expected_ticks - 1.0f && t.tof_ticks < t.expected_ticks + 1.0f, t.key);
  }

  using namespace landloc::est;
  static EkfCase e;  // static storage: the 9×9 covariance is 324 B, kept off the small stack
  e.ekf.reset(Eigen::Vector3f(0.5f, 0.2f, 0.8f), 0.1f, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
  e.imu.accel_mps2 = Eigen::Vector3f(0.1f, -0.2f, 9.81f);
  e.imu.gyro_rad_s = Eigen::Vector3f(0.01f, 0.02f, -0.01f);
  e.range.anchor_m[0] = -2.0f;
  e.range.anchor_m[1] = 2.0f;
  e.range.distance_m = 3.4f;
  e.range.std_m = 0.1f;
  e.flow.dpixel_x = 0.05f;
  e.tof.distance_m = 0.81f;
  measure(r, "ekf_predict", [](void* c) {
    EkfCase& x = as<EkfCase>(c);
    x.ekf.predict(x.imu, 0.01f);
  }, &e);
  measure(r, "ekf_update_range", [](void* c) {
    EkfCase& x = as<EkfCase>(c);
    x.fused += x.ekf.fuse(range_model(x.ekf.state(), x.range), 16.0f, &x.status, 0) == FuseResult::Fused;
  }, &e);
  measure(r, "ekf_update_flow", [](void* c) {
    EkfCase& x = as<EkfCase>(c);
    const Eigen::Vector3f gyro(0.01f, 0.0f, 0.0f);
    x.fused += x.ekf.fuse(flow_model(x.ekf.state(), x.flow, gyro, 0), 100.0f, &x.status, 0) == FuseResult::Fused;
    x.fused += x.ekf.fuse(flow_model(x.ekf.state(), x.flow, gyro, 1), 100.0f, &x.status, 0) == FuseResult::Fused;
  }, &e);
  measure(r, "ekf_update_tof", [](void* c) {
    EkfCase& x = as<EkfCase>(c);
    x.fused += x.ekf.fuse(tof_model(x.ekf.state(), x.tof), 100.0f, &x.status, 0) == FuseResult::Fused;
  }, &e);
  r.check(e.fused == 4, "every EKF update was fused (no early exit measured)");

  static EkfBiasCase b;  // 20×20 covariance: 1.6 kB, static storage
  b.ekf.reset(Eigen::Vector3f(0.5f, 0.2f, 0.8f), 0.1f, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
  for (int i = 0; i < 3; ++i) b.ekf.enable_extra(kBax + i, 0.0f, 0.2f, 0.002f);
  for (int k = 0; k < kMaxBiasAnchors; ++k) b.ekf.enable_extra(kRangeBias0 + k, -0.26f, 0.1f, 0.001f);
  b.imu = e.imu;
  b.range = e.range;
  b.range.anchor_id = 3;
  measure(r, "ekf_bias_predict", [](void* c) {
    EkfBiasCase& x = as<EkfBiasCase>(c);
    x.ekf.predict(x.imu, 0.01f);
  }, &b);
  measure(r, "ekf_bias_update_range", [](void* c) {
    EkfBiasCase& x = as<EkfBiasCase>(c);
    const AugmentedMeasurement a = with_range_bias(range_model(x.ekf.state(), x.range), x.ekf, x.range.anchor_id, -1);
    x.fused += x.ekf.fuse(a.m, a.H, 16.0f, &x.status, 0) == FuseResult::Fused;
  }, &b);
  r.check(b.fused == 1, "the bias-state range update was fused");

  static MdsCase m;
  const struct {
    const char* key;
    int n;
  } mds_cases[] = {{"mds_4", 4}, {"mds_8", 8}, {"mds_16", 16}};
  for (const auto& k : mds_cases) {
    make_mds_case(k.n, &m);
    measure(r, k.key, mds_operation, &m);
    r.check(m.result.status == MdsStatus::Ok && m.gauge_ok && m.result.stress < 1e-3f, k.key);
  }
  return r.failures();
}
