// SPDX-License-Identifier: MIT
#include "io/sim_log/sim_usd_log.hpp"

#include <algorithm>
#include <cmath>

namespace landloc::io {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kGravity = 9.81;
// Event ids as in the UTIL logs' header.
constexpr uint16_t kAccelId = 1, kDistanceId = 3, kFlowId = 4, kGyroId = 5, kPoseId = 6, kTofId = 10;
// Not in the UTIL logs: the supervisor's flying state as the estimator saw it (the firmware's log
// variable sys.isFlying), written when it changes, so a replay switches the motion model when the
// drone did.
constexpr uint16_t kFlyingId = 20;

uint64_t us(double t_s) { return static_cast<uint64_t>(std::llround(t_s * 1e6)); }

struct Rec {
  uint64_t t;
  int order;  // within one µs: accelerometer before gyro (the replay pairs a gyro with the latest accel)
  uint16_t id;
  std::vector<double> v;
};

}  // namespace

UsdLog usd_log_of(const sim::SensorRecord& s, const std::vector<sim::RangeSample>& ranges) {
  UsdLog log;
  const auto f = VarType::F32;
  log.add_event({kAccelId, "estAcceleration", {{"acc.x", f}, {"acc.y", f}, {"acc.z", f}}});
  log.add_event({kDistanceId, "estDistance", {{"id", VarType::U8}, {"distance", f}}});
  log.add_event({kFlowId, "estFlow", {{"motion.deltaX", VarType::I16}, {"motion.deltaY", VarType::I16}}});
  log.add_event({kGyroId, "estGyroscope", {{"gyro.x", f}, {"gyro.y", f}, {"gyro.z", f}}});
  log.add_event({kPoseId, "estPose",
                 {{"locSrv.x", f}, {"locSrv.y", f}, {"locSrv.z", f}, {"locSrv.qx", f}, {"locSrv.qy", f}, {"locSrv.qz", f},
                  {"locSrv.qw", f}}});
  log.add_event({kTofId, "estTOF", {{"range.zrange", VarType::U16}}});
  if (!s.flying.empty()) log.add_event({kFlyingId, "supervisor", {{"sys.isFlying", VarType::U8}}});
  std::vector<Rec> recs;
  for (const auto& [t, m] : s.imu) {
    recs.push_back({us(t), 0, kAccelId, {m.accel_mps2[0] / kGravity, m.accel_mps2[1] / kGravity, m.accel_mps2[2] / kGravity}});
    recs.push_back({us(t), 1, kGyroId, {m.gyro_rad_s[0] * kRadToDeg, m.gyro_rad_s[1] * kRadToDeg, m.gyro_rad_s[2] * kRadToDeg}});
  }
  for (const auto& [t, m] : s.flow) {
    const auto clamp16 = [](double v) { return std::clamp(std::round(v), -32768.0, 32767.0); };
    recs.push_back({us(t), 2, kFlowId, {clamp16(-m.dpixel_y / 0.1), clamp16(-m.dpixel_x / 0.1)}});
  }
  for (const auto& [t, m] : s.tof) recs.push_back({us(t), 3, kTofId, {std::clamp(std::round(m.distance_m * 1e3), 0.0, 65535.0)}});
  // Within one µs, as the drone's step ran: sensors, then the supervisor's verdict, then ranges.
  for (const auto& [t, flying] : s.flying) recs.push_back({us(t), 4, kFlyingId, {flying ? 1.0 : 0.0}});
  for (const auto& r : ranges) recs.push_back({us(r.t_s), 5, kDistanceId, {static_cast<double>(r.anchor_id), r.range_m}});
  for (const auto& p : s.pose) {
    recs.push_back({us(p.t_s), 6, kPoseId,
                    {p.position.x(), p.position.y(), p.position.z(), p.attitude.x(), p.attitude.y(), p.attitude.z(),
                     p.attitude.w()}});
  }
  std::stable_sort(recs.begin(), recs.end(), [](const Rec& a, const Rec& b) { return a.t != b.t ? a.t < b.t : a.order < b.order; });
  for (const auto& r : recs) log.append(r.id, r.t, r.v);
  return log;
}

}  // namespace landloc::io
