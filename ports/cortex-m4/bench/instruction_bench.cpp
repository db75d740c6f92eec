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
//   beacon_encode    a 4-AD beacon (3 entries, 34-byte payload) into a TX buffer
//   beacon_decode    the same beacon from an RX buffer
//   beacon_range     BeaconRanger::on_beacon closing a DS-TWR from three beacons (5 m)
//   beacon_tdoa      BeaconTdoa::on_beacon forming one TDoA (clock ratio update included)
//   broadcast_response_encode  a broadcast DS-TWR response (17-byte payload) into a TX buffer
//   broadcast_response_decode  the same response from an RX buffer
//   broadcast_range  the MD's range to one AD from a chained round (broadcast_tof_ticks: diff40,
//                    64-bit products, 8 MDs' 13.7-ms cycle)
//   frame_mac_poll   seal a coordinate poll (8-byte payload: one AES-CMAC block) into a TX buffer
//   frame_verify_poll open it again on the receiver: MAC check, replay state, payload copy
//   frame_mac_asl_coordinates  seal the ASL coordinates of 4 ADs (26-byte payload, 3 blocks)
//   frame_mac_broadcast_response     seal a broadcast DS-TWR response in place (17-byte payload, 2 blocks)
//   frame_verify_broadcast_response  open it on the MD (open_broadcast: MAC, replay state, plain copy)
//   frame_mac_beacon    seal a 4-AD beacon in place (34-byte payload, 3 blocks: beacon_auth.hpp)
//   frame_verify_beacon open it on a listener: MAC check, replay state, plain copy, beacon decode
// (core/uwb/frame_auth.hpp; the key schedule and subkeys are set once, outside the count.)
// The EKF (predict, range/flow/ToF updates) and MDS (4, 8, 16 anchors) are added the same way:
// a context, an operation and one measure() call each, under the keys of bench/results.json's
// "mcu_instructions" (ekf_predict, ekf_update_range, …, mds_16).
//   mds_16_noisy                   MDS of 16 anchors whose distances carry ±3 cm errors (the
//                                  eigensolver iterates; exact distances converge at once)
//   shape_refinement_iteration_16  one Levenberg–Marquardt iteration of the survey refinement,
//                                  16 anchors on the floor (32 parameters), from the MDS start
//   shape_refinement_covariance_16 its covariance per anchor at the end (32 solves)
//   weighted_procrustes_8          the frame alignment of 8 surveyed anchors onto their own
//                                  estimates, one of them 1 m wrong (leave-one-out rejection)
#include <cmath>
#include <cstdint>

#include "core/estimation/ekf/ekf_core.hpp"
#include "core/estimation/ekf/mm_bias.hpp"
#include "core/estimation/ekf/mm_flow.hpp"
#include "core/estimation/ekf/mm_range.hpp"
#include "core/estimation/ekf/mm_tof.hpp"
#include "core/estimation/mds/classical_mds.hpp"
#include "core/estimation/mds/shape_refinement.hpp"
#include "core/estimation/mds/weighted_procrustes.hpp"
#include "core/swarm/beacon/beacon_auth.hpp"
#include "core/swarm/beacon/beacon_frame.hpp"
#include "core/swarm/beacon/beacon_ranging.hpp"
#include "core/swarm/beacon/beacon_tdoa.hpp"
#include "core/swarm/broadcast_twr/broadcast_auth.hpp"
#include "core/swarm/broadcast_twr/broadcast_frames.hpp"
#include "core/swarm/broadcast_twr/broadcast_ranging.hpp"
#include "core/uwb/device_time.hpp"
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

// The same predict and range update with every optional bias state switched on (the same filter
// with 9 + 3 accelerometer + 8 range-bias states): what BiasStateConfig costs when it is used.
// ekf_bias_predict_<m> / ekf_bias_update_range_<m>: with m = 0, 1, 4, 8 range-bias states on
// (anchor 3, the one ranged, first): the cost grows with the states that are on.
struct EkfBiasCase {
  landloc::est::Ekf ekf;
  landloc::est::ImuAverage imu;
  landloc::est::RangeMeasurement range;
  landloc::est::SourceStatus status;
  int fused = 0;
};

// Two ADs 5 m apart (ToF 1066 ticks), equal crystals, clocks 5·10^11 ticks apart; A beacons at
// 0 and 10 ms, B at 0.5 ms. B's ranger has heard A's first beacon and sent its own.
struct BeaconCase {
  landloc::swarm::Beacon a1, b1, a2, decoded;
  uint8_t wire[kMaxFrameLength];
  size_t wire_length;
  uint8_t src;
  landloc::swarm::BeaconDecodeStatus status;
  landloc::swarm::BeaconRanger ranger{landloc::swarm::BeaconRangerConfig{1}};
  landloc::swarm::BeaconRange range;
  uint64_t rx_a2 = 0;
  bool closed = false;
  landloc::swarm::BeaconTdoa tdoa{landloc::swarm::BeaconTdoaConfig{}};
  landloc::est::TdoaMeasurement m;
  bool formed = false;
};

// A chained broadcast DS-TWR round: AD2 5 m from the MD (ToF 1066 ticks), equal crystals.
struct BroadcastCase {
  landloc::swarm::BroadcastResponse response, decoded;
  uint8_t wire[kMaxFrameLength];
  size_t wire_length = 0;
  uint8_t src = 0, dst = 0;
  landloc::swarm::BroadcastDecodeStatus status;
  landloc::swarm::BroadcastRoundTimes times;
  float tof_ticks = 0.0f;
  bool ok = false;
};

struct SealedBroadcastCase {
  FrameAuth *tx = nullptr, *rx = nullptr;
  uint8_t wire[kMaxFrameLength];
  uint8_t plain[kMaxFrameLength];
  size_t length = 0, plain_length = 0;
  landloc::swarm::BroadcastOpen verdict = landloc::swarm::BroadcastOpen::NotOurs;
};

struct AuthCase {
  FrameAuth tx, rx;
  Frame frame, opened;
  uint8_t wire[kMaxFrameLength];
  size_t wire_length = 0;
  OpenResult verdict;
};

struct SealedBeaconCase {
  FrameAuth* tx = nullptr;
  FrameAuth* rx = nullptr;
  landloc::swarm::Beacon beacon, decoded;
  uint8_t wire[kMaxFrameLength] = {};
  size_t length = 0;
  uint8_t src = 0;
  landloc::swarm::BeaconOpen verdict = landloc::swarm::BeaconOpen::NotABeacon;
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

void make_mds_case(int n, MdsCase* c, float error_m = 0.0f) {
  landloc::est::MdsCoordinates p = landloc::est::MdsCoordinates::Zero(n, 3);
  for (int i = 0; i < n; ++i) {  // a spiral: no three of the first anchors collinear
    const float a = 1.3f * static_cast<float>(i), rad = 2.5f - 0.08f * static_cast<float>(i);
    p(i, 0) = rad * std::cos(a);
    p(i, 1) = rad * std::sin(a);
    p(i, 2) = n == 4 ? 0.0f : 0.4f * static_cast<float>(i % 3) + 0.05f * static_cast<float>(i);
  }
  c->d.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // The fixed error pattern of programs/mds_check.cpp, symmetric: −3 … +3 units.
      const float e = i == j ? 0.0f : error_m * static_cast<float>(((i + 1) * (j + 1)) % 7 - 3);
      c->d(i, j) = (p.row(i) - p.row(j)).norm() + e;
    }
  }
}

struct RefineCase {
  landloc::est::ShapeRefiner refiner;
  landloc::est::PairSurvey pairs;
  landloc::est::MdsCoordinates start;
  landloc::est::ShapeRefinementConfig config;
  landloc::est::ShapeResult result;
  bool moved = false;
};

struct ProcrustesCase {
  landloc::est::AlignmentPoint points[8];
  landloc::est::ProcrustesConfig config;
  landloc::est::ProcrustesResult result;
};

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

  {
    using namespace landloc::swarm;
    static BeaconCase bc;  // static storage: two rangers' tables, kept off the small stack
    constexpr uint64_t kA = 1000000000ull, kB = 500000000000ull, kTof = 1066, kSlot = 31948800ull, kCycle = 638976000ull;
    const float pos_a[3] = {-2.0f, 2.0f, 0.03f}, pos_b[3] = {2.0f, -1.0f, 0.03f};  // 5 m apart
    bc.a1.seq = 7;
    bc.a1.tx_timestamp = kA;
    landloc::uwb::position_to_mm(pos_a, bc.a1.position_mm);
    bc.ranger.on_beacon(0, bc.a1, kB + kTof, nullptr);
    landloc::uwb::position_to_mm(pos_b, bc.b1.position_mm);
    bc.ranger.prepare(5, kB + kSlot, &bc.b1);
    bc.a2 = bc.a1;
    bc.a2.seq = 8;
    bc.a2.tx_timestamp = kA + kCycle;
    bc.a2.entry_count = 3;
    for (uint8_t i = 0; i < 3; ++i) bc.a2.entries[i] = {static_cast<uint8_t>(i + 1), static_cast<uint8_t>(5 + i), kA + kSlot + kTof};
    bc.rx_a2 = kB + kCycle + kTof;
    measure(r, "beacon_encode", [](void* c) {
      BeaconCase& x = as<BeaconCase>(c);
      x.wire_length = encode_beacon(x.a2, 0, x.wire, sizeof x.wire);
    }, &bc);
    r.check(bc.wire_length == kHeaderLength + beacon_payload_length(3), "beacon_encode wrote a 3-entry beacon");
    bc.wire_length += kFcsLength;
    measure(r, "beacon_decode", [](void* c) {
      BeaconCase& x = as<BeaconCase>(c);
      x.status = decode_beacon(x.wire, x.wire_length, &x.src, &x.decoded);
    }, &bc);
    r.check(bc.status == BeaconDecodeStatus::Ok && bc.decoded.entries[0].rx_timestamp == bc.a2.entries[0].rx_timestamp,
            "beacon_decode got the beacon back");
    measure(r, "beacon_range", [](void* c) {
      BeaconCase& x = as<BeaconCase>(c);
      x.closed = x.ranger.on_beacon(0, x.a2, x.rx_a2, &x.range);
    }, &bc);
    r.check(bc.closed && bc.range.distance_m > 4.99f && bc.range.distance_m < 5.01f, "beacon_range closed at 5 m");
    // The MD (clock = true time + kM) hears B's previous beacon, A's, then B's naming A's.
    constexpr uint64_t kM = 2000000000ull;
    Beacon b0 = bc.b1, b = bc.b1;
    b0.tx_timestamp = kB + kSlot - kCycle;
    b0.seq = 4;
    b0.entry_count = 0;
    b.entry_count = 1;
    b.entries[0] = {0, 7, kB + kTof};
    bc.tdoa.on_beacon(1, b0, kM + kSlot - kCycle + 2000, nullptr);
    bc.tdoa.on_beacon(0, bc.a1, kM + 1500, nullptr);
    bc.b1 = b;
    measure(r, "beacon_tdoa", [](void* c) {
      BeaconCase& x = as<BeaconCase>(c);
      x.formed = x.tdoa.on_beacon(1, x.b1, kM + kSlot + 2000, &x.m);
    }, &bc);
    // The MD is 1500 ticks from A's and 2000 from B's signal path: Δd = 500 ticks ≈ 2.34 m.
    r.check(bc.formed && std::fabs(bc.m.distance_diff_m - 500.0f * kMetresPerTickF) < 0.01f, "beacon_tdoa formed the TDoA");
    // The sealed beacon (issue 18), with the AuthCase's keyed sender and receiver.
    static SealedBeaconCase sb;
    sb.tx = &a.tx;
    sb.rx = &a.rx;
    sb.beacon = bc.a2;
    sb.length = encode_beacon(sb.beacon, 0, sb.wire, sizeof sb.wire);
    measure(r, "frame_mac_beacon", [](void* c) {
      SealedBeaconCase& x = as<SealedBeaconCase>(c);
      x.length = x.tx->seal_encoded(x.wire, x.length, sizeof x.wire);
    }, &sb);
    r.check(sb.length == kHeaderLength + beacon_payload_length(3) + kAuthTrailerLength, "frame_mac_beacon sealed the beacon");
    sb.length += kFcsLength;
    measure(r, "frame_verify_beacon", [](void* c) {
      SealedBeaconCase& x = as<SealedBeaconCase>(c);
      x.verdict = open_beacon(x.rx, x.wire, x.length, &x.src, &x.decoded);
    }, &sb);
    r.check(sb.verdict == BeaconOpen::Ok && sb.decoded.entries[2].rx_timestamp == bc.a2.entries[2].rx_timestamp,
            "frame_verify_beacon accepted the beacon");
  }

  {
    using namespace landloc::swarm;
    static BroadcastCase bc;
    constexpr uint64_t kMd = 1099511000000ull, kTof = 1066;   // the MD's clock wraps mid-round
    constexpr uint64_t kReply = 65175552ull, kCycle = 874143744ull;  // 330 + 2·345 µs; 8 × 1.71 ms
    bc.response.seq = 3;
    bc.response.position_mm[0] = 2000;
    bc.response.last_seq = 2;
    bc.response.last_db = static_cast<uint32_t>(kReply);
    bc.response.last_rb = kCycle - kReply;  // the MD's next poll 13.7 ms after its first, as the AD saw it
    measure(r, "broadcast_response_encode", [](void* c) {
      BroadcastCase& x = as<BroadcastCase>(c);
      x.wire_length = encode_broadcast_response(x.response, 2, 10, x.wire, sizeof x.wire);
    }, &bc);
    r.check(bc.wire_length == kHeaderLength + kBroadcastResponsePayload, "broadcast_response_encode wrote 17 bytes");
    bc.wire_length += kFcsLength;
    measure(r, "broadcast_response_decode", [](void* c) {
      BroadcastCase& x = as<BroadcastCase>(c);
      x.status = decode_broadcast_response(x.wire, x.wire_length, &x.src, &x.dst, &x.decoded);
    }, &bc);
    r.check(bc.status == BroadcastDecodeStatus::Ok && bc.decoded.last_rb == bc.response.last_rb,
            "broadcast_response_decode got the response back");
    bc.times.poll_tx = kMd;
    bc.times.resp_rx = landloc::uwb::wrap40(kMd + kReply + 2 * kTof);
    bc.times.next_poll_tx = landloc::uwb::wrap40(kMd + kCycle);
    bc.times.db = bc.decoded.last_db;
    bc.times.rb = bc.decoded.last_rb;
    measure(r, "broadcast_range", [](void* c) {
      BroadcastCase& x = as<BroadcastCase>(c);
      x.ok = broadcast_tof_ticks(x.times, 109264896, 1748287488, &x.tof_ticks);  // a 1.71-ms round, 2 cycles
    }, &bc);
    r.check(bc.ok && bc.tof_ticks > 1065.0f && bc.tof_ticks < 1067.0f, "broadcast_range gave 1066 ticks across the wrap");
    // The sealed response (issue 18: 17-byte payload, 2 CMAC blocks), with the AuthCase's keys.
    static SealedBroadcastCase sr;
    sr.tx = &a.tx;
    sr.rx = &a.rx;
    sr.length = encode_broadcast_response(bc.response, 2, 10, sr.wire, sizeof sr.wire);
    measure(r, "frame_mac_broadcast_response", [](void* c) {
      SealedBroadcastCase& x = as<SealedBroadcastCase>(c);
      x.length = seal_broadcast(x.tx, x.wire, x.length, sizeof x.wire);
    }, &sr);
    r.check(sr.length == kHeaderLength + kBroadcastResponsePayload + kAuthTrailerLength,
            "frame_mac_broadcast_response sealed the response");
    sr.length += kFcsLength;
    measure(r, "frame_verify_broadcast_response", [](void* c) {
      SealedBroadcastCase& x = as<SealedBroadcastCase>(c);
      x.verdict = open_broadcast(x.rx, kBroadcastResponseType, x.wire, x.length, x.plain, &x.plain_length);
    }, &sr);
    r.check(sr.verdict == BroadcastOpen::Ok, "frame_verify_broadcast_response accepted the response");
  }

  using namespace landloc::est;
  static EkfCase e;  // static storage: the covariance storage is 1.6 kB, kept off the small stack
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

  static EkfBiasCase b;  // 20×20 covariance storage: 1.6 kB, static storage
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
    const ScalarMeasurement a = with_range_bias(range_model(x.ekf.state(), x.range), x.ekf, x.range.anchor_id, -1);
    x.fused += x.ekf.fuse(a, 16.0f, &x.status, 0) == FuseResult::Fused;
  }, &b);
  r.check(b.fused == 1, "the bias-state range update was fused");
  static const struct {
    const char* predict_key;
    const char* update_key;
    int states;
  } bias_cases[] = {{"ekf_bias_predict_0", "ekf_bias_update_range_0", 0},
                    {"ekf_bias_predict_1", "ekf_bias_update_range_1", 1},
                    {"ekf_bias_predict_4", "ekf_bias_update_range_4", 4},
                    {"ekf_bias_predict_8", "ekf_bias_update_range_8", 8}};
  for (const auto& k : bias_cases) {
    b.ekf.reset(Eigen::Vector3f(0.5f, 0.2f, 0.8f), 0.1f, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
    for (int i = 0; i < k.states; ++i) b.ekf.enable_extra(kRangeBias0 + (3 + i) % kMaxBiasAnchors, -0.26f, 0.1f, 0.001f);
    b.fused = 0;
    measure(r, k.predict_key, [](void* c) {
      EkfBiasCase& x = as<EkfBiasCase>(c);
      x.ekf.predict(x.imu, 0.01f);
    }, &b);
    measure(r, k.update_key, [](void* c) {
      EkfBiasCase& x = as<EkfBiasCase>(c);
      const ScalarMeasurement a = with_range_bias(range_model(x.ekf.state(), x.range), x.ekf, x.range.anchor_id, -1);
      x.fused += x.ekf.fuse(a, 16.0f, &x.status, 0) == FuseResult::Fused;
    }, &b);
    r.check(b.fused == 1 && b.ekf.dimension() == kStateDim + k.states, k.update_key);
  }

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
  make_mds_case(16, &m, 0.01f);
  measure(r, "mds_16_noisy", mds_operation, &m);
  r.check(m.result.status == MdsStatus::Ok && m.result.stress < 0.05f, "mds_16_noisy");

  // The survey refinement: 16 anchors on a 4 × 4 floor grid, pair distances with the same ±3 cm
  // pattern, started from their classical MDS.
  static RefineCase rc;
  rc.pairs.n = 16;
  MdsCoordinates grid = MdsCoordinates::Zero(16, 3);
  for (int i = 0; i < 16; ++i) {
    grid(i, 0) = -3.0f + 2.0f * static_cast<float>(i % 4);
    grid(i, 1) = -2.0f + 1.5f * static_cast<float>(i / 4);
  }
  m.d.resize(16, 16);
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 16; ++j) {
      const float e = i == j ? 0.0f : 0.01f * static_cast<float>(((i + 1) * (j + 1)) % 7 - 3);
      m.d(i, j) = (grid.row(i) - grid.row(j)).norm() + e;
      rc.pairs.distance_m[i][j] = m.d(i, j);
      rc.pairs.std_m[i][j] = i == j ? 0.0f : 0.02f;
    }
  }
  const MdsResult start = classical_mds(m.d, 2);
  rc.start = start.coordinates;
  r.check(start.status == MdsStatus::Ok && rc.refiner.begin(rc.pairs, rc.start, rc.config) == ShapeStatus::Ok,
          "refinement begins");
  measure(r, "shape_refinement_iteration_16", [](void* c) { as<RefineCase>(c).moved = as<RefineCase>(c).refiner.iterate(); },
          &rc);
  r.check(rc.moved, "the refinement iteration took a step");
  measure(r, "shape_refinement_covariance_16", [](void* c) { as<RefineCase>(c).result = as<RefineCase>(c).refiner.finish(); },
          &rc);
  r.check(rc.result.status == ShapeStatus::Ok && rc.result.covariance[5].trace() > 0.0f, "refinement covariance");

  static ProcrustesCase pc;
  for (int i = 0; i < 8; ++i) {
    const float a = 0.785398f * static_cast<float>(i);
    pc.points[i].source = Eigen::Vector3f(3.0f * std::cos(a), 3.0f * std::sin(a), 0.0f);
    const float c = std::cos(0.4f), s = std::sin(0.4f);
    pc.points[i].target = Eigen::Vector3f(c * pc.points[i].source.x() - s * pc.points[i].source.y() + 0.5f,
                                          s * pc.points[i].source.x() + c * pc.points[i].source.y() - 0.2f, 0.0f);
    pc.points[i].target.x() += 0.05f * static_cast<float>((i * 3) % 5 - 2);
    pc.points[i].covariance = Eigen::Matrix3f::Identity() * 0.01f;
  }
  pc.points[3].target.x() += 1.0f;
  measure(r, "weighted_procrustes_8", [](void* c) {
    ProcrustesCase& x = as<ProcrustesCase>(c);
    x.result = weighted_procrustes(x.points, 8, x.config);
  }, &pc);
  r.check(pc.result.status == ProcrustesStatus::Ok && pc.result.rejected[3] && pc.result.used == 7,
          "weighted_procrustes_8 rejected the 1 m-wrong anchor");
  return r.failures();
}
