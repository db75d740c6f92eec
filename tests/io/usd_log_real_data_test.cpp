// SPDX-License-Identifier: MIT
// The three UTIL Crazyflie logs in shared/data (data/README §2, §4, §7) through the reader.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>

#include "io/crc32.hpp"
#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"

namespace landloc::io {
namespace {

const std::string kData = LANDLOC_SHARED_DATA;
const std::string kLog00 = kData + "/util/twr-static-0607-log00/log00";
const std::string kTraj13 = kData + "/util/tdoa3-flight-0425-traj13/0425-traj13";
const std::string kTraj1 = kData + "/util/tdoa2-flight-0425-traj1/0425-traj1";

std::vector<uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Records per second of one stream over its own span.
double rate_hz(const UsdLog& log, const char* event) {
  const std::vector<uint64_t>& t = log.find(event)->timestamps_us();
  return static_cast<double>(t.size() - 1) / (static_cast<double>(t.back() - t.front()) * 1e-6);
}

double log_duration_s(const UsdLog& log) {
  uint64_t lo = UINT64_MAX, hi = 0;
  for (const EventLog& e : log.events()) {
    if (e.size() == 0) continue;
    lo = std::min(lo, e.timestamps_us().front());
    hi = std::max(hi, e.timestamps_us().back());
  }
  return static_cast<double>(hi - lo) * 1e-6;
}

TEST(UsdLogRealData, AllThreeAreValidVersion2WithTheSameHeaderAndWriteBackByteForByte) {
  // Header order of data/README §2's table as the files hold it (config order, not id order).
  const std::vector<std::pair<uint16_t, std::string>> events = {
      {9, "estTDOA"},       {7, "estPosition"},       {6, "estPose"},         {3, "estDistance"},
      {10, "estTOF"},       {0, "estAbsoluteHeight"}, {4, "estFlow"},         {11, "estYawError"},
      {8, "estSweepAngle"}, {5, "estGyroscope"},      {1, "estAcceleration"}, {2, "estBarometer"}};
  std::vector<uint8_t> first_header;
  for (const std::string& path : {kLog00, kTraj13, kTraj1}) {
    SCOPED_TRACE(path);
    const std::vector<uint8_t> bytes = file_bytes(path);
    ASSERT_GT(bytes.size(), 3'000'000u) << "shared data missing";
    const ReadResult r = read_usd_log_file(path);
    ASSERT_TRUE(r.ok()) << r.error.message;
    const UsdLog& log = r.log;
    EXPECT_EQ(log.version(), 2);
    EXPECT_EQ(log.crc(), crc32(std::span<const uint8_t>(bytes).first(bytes.size() - 4)));
    ASSERT_EQ(log.events().size(), 12u);
    for (size_t k = 0; k < events.size(); ++k) {
      EXPECT_EQ(log.events()[k].id(), events[k].first);
      EXPECT_EQ(log.events()[k].name(), events[k].second);
    }
    EXPECT_EQ(log.header_size(), 614u);
    const std::vector<uint8_t> header(bytes.begin(), bytes.begin() + 614);
    if (first_header.empty()) first_header = header;
    EXPECT_EQ(header, first_header);
    EXPECT_EQ(log.find("estGyroscope")->def().record_size(), 22u);
    EXPECT_EQ(log.find("estTDOA")->def().record_size(), 16u);
    EXPECT_EQ(log.find("estPose")->def().record_size(), 38u);
    EXPECT_EQ(log.find("estPose")->def().variable_index("locSrv.qw"), 6u);
    EXPECT_EQ(log.find("estFlow")->def().variables.at(1).type, VarType::I16);
    EXPECT_EQ(log.find("estTOF")->def().variables.at(0).type, VarType::U16);
    for (const char* empty : {"estAbsoluteHeight", "estPosition", "estSweepAngle", "estYawError"})
      EXPECT_EQ(log.find(empty)->size(), 0u) << empty;
    for (const EventLog& e : log.events())
      EXPECT_TRUE(std::is_sorted(e.timestamps_us().begin(), e.timestamps_us().end())) << e.name();
    std::vector<uint8_t> again;
    ASSERT_FALSE(encode_usd_log(log, again));
    EXPECT_TRUE(again == bytes);
  }
}

TEST(UsdLogRealData, Log00FirstRecordRangesAndPoseGap) {
  const ReadResult r = read_usd_log_file(kLog00);
  ASSERT_TRUE(r.ok()) << r.error.message;
  const UsdLog& log = r.log;
  // README §4: the first record, at byte 614, is estGyroscope at 16 956 877 µs.
  EXPECT_EQ(log.events()[log.record_order().at(0)].name(), "estGyroscope");
  EXPECT_EQ(log.timestamps_us("estGyroscope")->at(0), 16'956'877u);
  EXPECT_LT(log.timestamps_us("estGyroscope")->at(0), log.timestamps_us("estAcceleration")->at(0));

  // TWR to anchors 0,1,3,4,6,7 only, ≈ 5–6.7 m away (the drone sits near the centre).
  const EventLog& ranges = *log.find("estDistance");
  EXPECT_EQ(ranges.size(), 5837u);
  std::set<double> anchors(ranges.column(0).begin(), ranges.column(0).end());
  EXPECT_EQ(anchors, (std::set<double>{0, 1, 3, 4, 6, 7}));
  const auto [lo, hi] = std::minmax_element(ranges.column(1).begin(), ranges.column(1).end());
  EXPECT_GT(*lo, 5.0);
  EXPECT_LT(*hi, 6.7);

  // README §7 counts "all 5 813 ranges": those with a pose on both sides less than 50 ms apart
  // (compute_stats.py interpolates no further). The other 24 fall in gaps of the pose stream,
  // 20 of them in its one 248 ms gap (README §4).
  const std::vector<uint64_t>& pose = *log.timestamps_us("estPose");
  size_t with_pose = 0, in_big_gap = 0;
  uint64_t max_gap = 0;
  for (size_t i = 1; i < pose.size(); ++i) max_gap = std::max(max_gap, pose[i] - pose[i - 1]);
  for (const uint64_t t : ranges.timestamps_us()) {
    if (t <= pose.front() || t >= pose.back()) continue;
    const size_t i = static_cast<size_t>(std::lower_bound(pose.begin(), pose.end(), t) - pose.begin());
    if (pose[i] - pose[i - 1] < 50'000) ++with_pose;
    if (pose[i] - pose[i - 1] == max_gap) ++in_big_gap;
  }
  EXPECT_EQ(with_pose, 5813u);
  EXPECT_NEAR(static_cast<double>(max_gap), 248'158.0, 1.0);
  EXPECT_EQ(in_big_gap, 20u);

  // At rest the accelerometer reads ≈ +1 g on z (README §2).
  std::vector<double> acc_z = *log.column("acc.z");
  std::nth_element(acc_z.begin(), acc_z.begin() + static_cast<std::ptrdiff_t>(acc_z.size() / 2), acc_z.end());
  EXPECT_NEAR(acc_z[acc_z.size() / 2], 1.0, 0.02);
}

TEST(UsdLogRealData, StreamRatesAndDurationsAsTheReadmeStates) {
  struct Expect {
    const std::string* path;
    double duration_s;
    std::vector<std::pair<const char*, double>> rates_hz;  // README §2 table
  };
  const Expect logs[] = {
      {&kLog00,
       73.3,
       {{"estDistance", 79.7},
        {"estPose", 200},
        {"estGyroscope", 1006},
        {"estAcceleration", 1006},
        {"estFlow", 79},
        {"estTOF", 23},
        {"estBarometer", 50}}},
      {&kTraj13,
       46.5,
       {{"estTDOA", 202},
        {"estPose", 278},
        {"estGyroscope", 951},
        {"estAcceleration", 951},
        {"estFlow", 79},
        {"estTOF", 24},
        {"estBarometer", 951}}},
      {&kTraj1,
       45.4,
       {{"estTDOA", 365},
        {"estPose", 276},
        {"estGyroscope", 955},
        {"estAcceleration", 955},
        {"estFlow", 80},
        {"estTOF", 24},
        {"estBarometer", 955}}},
  };
  for (const Expect& e : logs) {
    SCOPED_TRACE(*e.path);
    const ReadResult r = read_usd_log_file(*e.path);
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_NEAR(log_duration_s(r.log), e.duration_s, 0.06);
    for (const auto& [event, hz] : e.rates_hz) EXPECT_NEAR(rate_hz(r.log, event), hz, 0.025 * hz) << event;
  }
}

TEST(UsdLogRealData, TdoaPairsAsTheReadmeStates) {
  for (const std::string* path : {&kTraj13, &kTraj1}) {
    SCOPED_TRACE(*path);
    const ReadResult r = read_usd_log_file(*path);
    ASSERT_TRUE(r.ok()) << r.error.message;
    const std::vector<double>& a = *r.log.column("idA");
    const std::vector<double>& b = *r.log.column("idB");
    std::set<std::pair<double, double>> pairs;
    size_t neighbours = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i] >= 0 && a[i] <= 7 && b[i] >= 0 && b[i] <= 7 && a[i] != b[i]) << i;
      pairs.insert({a[i], b[i]});
      if (static_cast<int>(b[i]) == (static_cast<int>(a[i]) + 1) % 8) ++neighbours;
    }
    const double neighbour_share = static_cast<double>(neighbours) / static_cast<double>(a.size());
    if (path == &kTraj13) {
      EXPECT_EQ(pairs.size(), 56u);  // TDoA3: all ordered pairs of 8 anchors
    } else {
      EXPECT_NEAR(neighbour_share, 0.98, 0.01);  // TDoA2: slot neighbours i -> i+1
    }
  }
}

TEST(UsdLogRealData, ParsingLog00TakesWellUnderASecond) {
  const std::vector<uint8_t> bytes = file_bytes(kLog00);
  ASSERT_EQ(bytes.size(), 4'043'529u);
  double best_s = 1e9;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const ReadResult r = read_usd_log(bytes);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.log.record_count(), 179'175u);
    best_s = std::min(best_s, s);
  }
  std::printf("log00: %zu bytes parsed in %.2f ms (%.0f MB/s)\n", bytes.size(), best_s * 1e3,
              static_cast<double>(bytes.size()) / best_s * 1e-6);
  RecordProperty("parse_MB_per_s", std::to_string(static_cast<int>(static_cast<double>(bytes.size()) / best_s * 1e-6)));
  EXPECT_LT(best_s, 1.0);
}

}  // namespace
}  // namespace landloc::io
