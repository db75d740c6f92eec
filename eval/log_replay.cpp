// SPDX-License-Identifier: MIT
#include "eval/log_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace landloc::eval {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kGravity = 9.81;  // the logged accelerometer is in g
// The deck's raw PMW3901 counts are 10× the estimator's units (measurements.hpp).
constexpr float kFlowScale = 0.1f;

enum Kind : int { kGyro, kAccel, kFlow, kTof, kRange, kTdoa, kPose, kFlying };

struct Stream {
  const io::EventLog* ev = nullptr;
  Kind kind;
  std::vector<const std::vector<double>*> cols;
};

const std::vector<double>* col(const io::EventLog* ev, const char* name) { return ev ? ev->column(name) : nullptr; }

}  // namespace

double flow_record_interval_s(double gap_s, double median_gap_s) {
  return median_gap_s > 0.0 && gap_s > 1.5 * median_gap_s ? median_gap_s : gap_s;
}

double median_flow_gap_s(const io::EventLog& flow) {
  const auto& t = flow.timestamps_us();
  std::vector<double> gaps;
  for (size_t i = 1; i < t.size(); ++i) gaps.push_back(static_cast<double>(t[i] - t[i - 1]) * 1e-6);
  if (gaps.empty()) return 0.0;
  const auto mid = gaps.begin() + static_cast<long>(gaps.size() / 2);
  std::nth_element(gaps.begin(), mid, gaps.end());
  return *mid;
}

bool load_anchors_csv(const std::string& path, std::map<int, Eigen::Vector3d>* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || (n == 1 && line.rfind("id", 0) == 0)) continue;
    int id = 0;
    double x = 0, y = 0, z = 0;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf%c", &id, &x, &y, &z, &tail) != 4 || !std::isfinite(x + y + z)) {
      *error = path + ":" + std::to_string(n) + ": expected id,x,y,z (metres), got '" + line + "'";
      return false;
    }
    (*out)[id] = {x, y, z};
  }
  if (out->empty()) {
    *error = path + ": no anchors";
    return false;
  }
  return true;
}

void ReplayConfig::use_profile(est::EstimatorProfile p) {
  const est::EstimatorSettings s = est::make_estimator_settings(p);
  profile = p;
  estimator = p == est::EstimatorProfile::Landloc ? replay_estimator_config() : s.estimator;
  if (s.measurements.range_std_m > 0.0f) range_std_m = s.measurements.range_std_m;
  if (s.measurements.tdoa_std_m > 0.0f) tdoa_std_m = s.measurements.tdoa_std_m;
  if (s.measurements.flow_std_px > 0.0f) flow_std_px = s.measurements.flow_std_px;
  if (s.measurements.tdoa_min_tof_height_m >= 0.0f) tdoa_min_height_m = s.measurements.tdoa_min_tof_height_m;
  if (p != est::EstimatorProfile::Landloc) {
    // The stock firmware fuses the ToF reading and the TWR distance as they come.
    tof_from_tag = false;
    twr_offset_m = 0.0f;
  }
}

ReplayResult replay_log(const io::UsdLog& log, const ReplayConfig& cfg) {
  ReplayResult r;
  const io::EventLog* gyro = log.find("estGyroscope");
  const io::EventLog* acc = log.find("estAcceleration");
  const io::EventLog* flow = log.find("estFlow");
  const io::EventLog* tof = log.find("estTOF");
  const io::EventLog* dist = log.find("estDistance");
  const io::EventLog* tdoa = log.find("estTDOA");
  const io::EventLog* pose = log.find("estPose");
  const io::EventLog* flying = log.find("supervisor");
  if (!gyro || !acc || gyro->size() == 0 || acc->size() == 0) {
    r.error = "the log has no estGyroscope/estAcceleration records";
    return r;
  }
  const bool has_tdoa = tdoa && tdoa->size() > 0, has_twr = dist && dist->size() > 0;
  if (!has_tdoa && !has_twr) {
    r.error = "the log has neither estDistance (TWR) nor estTDOA records";
    return r;
  }
  r.mode = has_tdoa ? "tdoa" : "twr";
  std::vector<Stream> streams = {
      {gyro, kGyro, {col(gyro, "gyro.x"), col(gyro, "gyro.y"), col(gyro, "gyro.z")}},
      {acc, kAccel, {col(acc, "acc.x"), col(acc, "acc.y"), col(acc, "acc.z")}},
  };
  if (cfg.use_flow && flow) streams.push_back({flow, kFlow, {col(flow, "motion.deltaX"), col(flow, "motion.deltaY")}});
  if (cfg.use_tof && tof) streams.push_back({tof, kTof, {col(tof, "range.zrange")}});
  r.flying_from_log = cfg.flying == ReplayConfig::Flying::FromLog && flying && flying->size() > 0;
  // After the sensors of its µs, before the ranges: the order of the simulated drone's step.
  if (r.flying_from_log) streams.push_back({flying, kFlying, {col(flying, "sys.isFlying")}});
  if (has_tdoa) {
    streams.push_back({tdoa, kTdoa, {col(tdoa, "idA"), col(tdoa, "idB"), col(tdoa, "distanceDiff")}});
  } else {
    streams.push_back({dist, kRange, {col(dist, "id"), col(dist, "distance")}});
  }
  if (pose) {
    streams.push_back({pose, kPose,
                       {col(pose, "locSrv.x"), col(pose, "locSrv.y"), col(pose, "locSrv.z"), col(pose, "locSrv.qx"),
                        col(pose, "locSrv.qy"), col(pose, "locSrv.qz"), col(pose, "locSrv.qw")}});
  }
  for (const auto& s : streams) {
    for (const auto* c : s.cols) {
      if (c == nullptr) {
        r.error = "event " + s.ev->name() + " lacks a variable the replay needs";
        return r;
      }
    }
  }
  // Anchor ids the log uses that the anchors file lacks: named (or, when asked, dropped and counted).
  {
    std::vector<int> missing;
    const auto check = [&](double id) {
      const int i = static_cast<int>(id);
      if (cfg.anchors.count(i) == 0 && std::find(missing.begin(), missing.end(), i) == missing.end()) missing.push_back(i);
    };
    if (has_tdoa) {
      for (double id : *col(tdoa, "idA")) check(id);
      for (double id : *col(tdoa, "idB")) check(id);
    } else {
      for (double id : *col(dist, "id")) check(id);
    }
    std::sort(missing.begin(), missing.end());
    if (!missing.empty() && cfg.use_uwb) {
      if (!cfg.drop_unknown_anchors) {
        std::string ids;
        for (int i : missing) ids += (ids.empty() ? "" : ", ") + std::to_string(i);
        r.error = "the log ranges to anchor id" + std::string(missing.size() > 1 ? "s " : " ") + ids +
                  ", which the anchors file lacks (--drop-unknown-anchors replays without them)";
        return r;
      }
      r.unknown_anchor_ids = missing;
    }
  }
  // Every record in time order (stable: file order breaks ties).
  struct Item {
    uint64_t t;
    int stream;
    size_t index;
  };
  std::vector<Item> items;
  for (int s = 0; s < static_cast<int>(streams.size()); ++s) {
    const auto& ts = streams[s].ev->timestamps_us();
    for (size_t i = 0; i < ts.size(); ++i) items.push_back({ts[i], s, i});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.t < b.t; });
  const uint64_t t0 = items.front().t;

  r.had_truth = pose && pose->size() > 0;
  bool airborne_seen = false;
  if (r.had_truth) {
    for (double z : *col(pose, "locSrv.z")) airborne_seen = airborne_seen || z > cfg.airborne_min_z_m;
  }
  est::Estimator e(cfg.estimator);
  e.set_flying(cfg.flying == ReplayConfig::Flying::Always ||
               (cfg.flying == ReplayConfig::Flying::FromLog && !r.flying_from_log));
  if (cfg.flying == ReplayConfig::Flying::FromTof) {
    if (tof == nullptr || tof->size() == 0) {
      r.error = "the flying state from the ToF needs estTOF records in the log";
      return r;
    }
    r.flying_from_tof = flying_from_tof(*tof);
  }
  size_t next_flying_change = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& [id, p] : cfg.anchors) centroid += p / static_cast<double>(cfg.anchors.size());
  bool initialised = false;
  if (!cfg.init_from_truth) {
    e.reset_unknown_xy(Eigen::Vector3f(static_cast<float>(centroid.x()), static_cast<float>(centroid.y()), 0.0f), 0.0f,
                       static_cast<float>(cfg.initial_xy_std_m));
    initialised = true;
  } else if (!r.had_truth) {
    r.error = "--init-from-truth needs estPose records in the log";
    return r;
  }
  est::ImuSample imu;
  bool have_accel = false;
  uint64_t last_flow_t = 0;
  const double flow_median_gap_s = flow ? median_flow_gap_s(*flow) : 0.0;
  double tof_height_m = 0.0;
  double sq = 0, sq_xy = 0, sq_z = 0;
  std::map<int, std::pair<double, size_t>> fused_sq;  // anchor id → Σ innovation², count
  const auto count_fused = [&](est::Source src, int id_a, int id_b) {
    const double y = e.status(src).innovation;
    for (const int id : {id_a, id_b}) {
      if (id < 0) continue;
      fused_sq[id].first += y * y;
      ++fused_sq[id].second;
    }
  };
  for (const Item& it : items) {
    const double t_log_s = static_cast<double>(it.t - t0) * 1e-6;
    if (t_log_s < cfg.from_s) {
      // The flying state is written on change: one set before the window still holds in it.
      if (streams[it.stream].kind == kFlying) e.set_flying((*streams[it.stream].cols[0])[it.index] != 0.0);
      continue;
    }
    if (t_log_s > cfg.to_s) break;
    while (next_flying_change < r.flying_from_tof.size() && r.flying_from_tof[next_flying_change].t_us <= it.t) {
      e.set_flying(r.flying_from_tof[next_flying_change++].flying);
    }
    const Stream& s = streams[it.stream];
    const auto v = [&](int k) { return (*s.cols[k])[it.index]; };
    const auto t_us = static_cast<uint32_t>(it.t - t0);
    switch (s.kind) {
      case kAccel:
        for (int k = 0; k < 3; ++k) imu.accel_mps2[k] = static_cast<float>(v(k) * kGravity);
        have_accel = true;
        break;
      case kGyro:
        for (int k = 0; k < 3; ++k) imu.gyro_rad_s[k] = static_cast<float>(v(k) * kDegToRad);
        if (have_accel && initialised) e.add_imu(imu, t_us);
        break;
      case kFlow: {
        const uint64_t prev = last_flow_t;
        last_flow_t = it.t;
        if (!initialised || prev == 0 || it.t - prev > 100000) break;  // first sample or a gap: no interval
        est::FlowMeasurement f;
        f.dt_s = static_cast<float>(flow_record_interval_s(static_cast<double>(it.t - prev) * 1e-6, flow_median_gap_s));
        const float dx = static_cast<float>(v(cfg.flow_swap_axes ? 1 : 0));
        const float dy = static_cast<float>(v(cfg.flow_swap_axes ? 0 : 1));
        f.dpixel_x = cfg.flow_x_sign * kFlowScale * dx;
        f.dpixel_y = cfg.flow_y_sign * kFlowScale * dy;
        f.std_px = cfg.flow_std_px;
        e.add_flow(f, t_us);
        break;
      }
      case kTof: {
        if (!initialised) break;
        est::TofMeasurement m;
        m.distance_m = static_cast<float>(v(0) * 1e-3);
        tof_height_m = m.distance_m;
        m.std_m = est::stock_tof_std_m(m.distance_m);  // REFERENCE §4
        // The estimate is the tag antenna, tag_offset_m.z above the body origin along body z: the
        // same reading measured from there is longer by that much (along the ToF's axis).
        if (cfg.tof_from_tag) m.distance_m += static_cast<float>(cfg.tag_offset_m.z() + cfg.tof_below_origin_m);
        e.add_tof(m, t_us);
        break;
      }
      case kRange: {
        const auto a = cfg.anchors.find(static_cast<int>(v(0)));
        if (cfg.use_uwb && a == cfg.anchors.end()) ++r.dropped_unknown_anchor;
        if (!initialised || !cfg.use_uwb || a == cfg.anchors.end()) break;
        est::RangeMeasurement m;
        for (int k = 0; k < 3; ++k) m.anchor_m[k] = static_cast<float>(a->second[k]);
        m.distance_m = static_cast<float>(v(1)) - cfg.twr_offset_m;
        m.std_m = cfg.range_std_m;
        m.anchor_id = static_cast<uint8_t>(a->first);
        if (e.add_range(m, t_us) == est::FuseResult::Fused) count_fused(est::Source::Range, a->first, -1);
        break;
      }
      case kTdoa: {
        const auto a0 = cfg.anchors.find(static_cast<int>(v(0)));
        const auto a1 = cfg.anchors.find(static_cast<int>(v(1)));
        if (cfg.use_uwb && (a0 == cfg.anchors.end() || a1 == cfg.anchors.end())) ++r.dropped_unknown_anchor;
        if (!initialised || !cfg.use_uwb || a0 == cfg.anchors.end() || a1 == cfg.anchors.end()) break;
        if (tof_height_m < cfg.tdoa_min_height_m) break;
        est::TdoaMeasurement m;
        for (int k = 0; k < 3; ++k) {
          m.anchor0_m[k] = static_cast<float>(a0->second[k]);
          m.anchor1_m[k] = static_cast<float>(a1->second[k]);
        }
        m.distance_diff_m = static_cast<float>(v(2));
        m.id0 = static_cast<uint8_t>(a0->first);  // the range-bias states need the anchors' ids
        m.id1 = static_cast<uint8_t>(a1->first);
        m.std_m = cfg.tdoa_std_m;
        if (e.add_tdoa(m, t_us) == est::FuseResult::Fused) count_fused(est::Source::Tdoa, a0->first, a1->first);
        break;
      }
      case kFlying: e.set_flying(v(0) != 0.0); break;
      case kPose: {
        const Eigen::Vector3d p(v(0), v(1), v(2));
        Eigen::Quaterniond q(v(6), v(3), v(4), v(5));
        if (!(q.norm() > 0.5)) break;
        q.normalize();
        const Eigen::Vector3d tag = p + q * cfg.tag_offset_m;
        if (!initialised) {  // --init-from-truth: the first pose gives position and yaw
          const Eigen::Matrix3d R = q.toRotationMatrix();
          e.reset_known(tag.cast<float>(), static_cast<float>(std::atan2(R(1, 0), R(0, 0))), 0.05f);
          initialised = true;
          break;
        }
        ReplaySample smp;
        smp.t_s = static_cast<double>(it.t - t0) * 1e-6;
        smp.estimate = e.state().position.cast<double>();
        smp.truth = tag;
        smp.evaluated = !airborne_seen || p.z() > cfg.airborne_min_z_m;
        if (smp.evaluated) {
          const Eigen::Vector3d d = smp.estimate - smp.truth;
          sq += d.squaredNorm();
          sq_xy += d.head<2>().squaredNorm();
          sq_z += d.z() * d.z();
          ++r.evaluated;
        }
        r.samples.push_back(smp);
        break;
      }
    }
  }
  if (r.evaluated > 0) {
    const double n = static_cast<double>(r.evaluated);
    r.rmse_3d_m = std::sqrt(sq / n);
    r.rmse_xy_m = std::sqrt(sq_xy / n);
    r.rmse_z_m = std::sqrt(sq_z / n);
  }
  r.accel_bias_mps2 = e.accel_bias().cast<double>();
  std::vector<int> used;
  if (has_tdoa) {
    for (const auto* c : {col(tdoa, "idA"), col(tdoa, "idB")}) {
      for (double id : *c) used.push_back(static_cast<int>(id));
    }
  } else {
    for (double id : *col(dist, "id")) used.push_back(static_cast<int>(id));
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (int id : used) {
    if (cfg.anchors.count(id) == 0) continue;
    r.anchor_status[id] = e.anchor_status(id);
    const auto f = fused_sq.find(id);
    if (f != fused_sq.end() && f->second.second > 0) {
      r.fused_innovation_rms_m[id] = std::sqrt(f->second.first / static_cast<double>(f->second.second));
    }
    // The bias of the logged range: the fixed TWR correction plus the state (TDoA: the state).
    if (cfg.estimator.bias.range && id >= 0 && id < est::kMaxBiasAnchors) {
      r.range_bias_m[id] = e.range_bias(id) + (has_tdoa ? 0.0 : cfg.twr_offset_m);
    }
  }
  for (int s = 0; s < est::kSourceCount; ++s) {
    r.fused[s] = e.status(static_cast<est::Source>(s)).fused_count;
    r.rejected[s] = e.status(static_cast<est::Source>(s)).rejected_count;
  }
  return r;
}

}  // namespace landloc::eval
