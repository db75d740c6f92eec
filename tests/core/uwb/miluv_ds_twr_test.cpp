// SPDX-License-Identifier: MIT
// The DS-TWR maths of core/ on real DW1000 timestamps: MILUV's range_data.csv (data/README §6).
// Its exchanges are poll, response, second response; the timestamps are accumulated nanoseconds
// of whole ticks, so they are turned back into ticks and cut to the 32 bits a frame carries:
// the 13 rows whose intervals cross a 2^32-tick wrap then go through the wrap-safe path.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/uwb/device_time.hpp"
#include "core/uwb/ranging/ds_twr.hpp"

namespace landloc::uwb {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

struct Table {
  std::map<std::string, size_t> column;
  std::vector<std::vector<std::string>> rows;
  double at(size_t row, const std::string& name) const { return std::stod(rows[row][column.at(name)]); }
};

Table load_miluv() {
  Table t;
  std::ifstream in(std::string(LANDLOC_SHARED_DATA) + "/miluv/range_data.csv");
  std::string line;
  if (!std::getline(in, line)) return t;
  const auto header = split_csv_line(line);
  for (size_t i = 0; i < header.size(); ++i) t.column[header[i]] = i;
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(split_csv_line(line));
  }
  return t;
}

constexpr double kTickNs = 1e9 / kTickRateHz;

uint64_t ticks_of(double ns) { return static_cast<uint64_t>(std::llround(ns / kTickNs)); }

struct Replayed {
  double range_m;
  bool wrapped;
};

Replayed replay(const Table& t, size_t row, const std::string& sfx) {
  const uint64_t tx1 = ticks_of(t.at(row, "tx1" + sfx)), rx1 = ticks_of(t.at(row, "rx1" + sfx));
  const uint64_t tx2 = ticks_of(t.at(row, "tx2" + sfx)), rx2 = ticks_of(t.at(row, "rx2" + sfx));
  const uint64_t tx3 = ticks_of(t.at(row, "tx3" + sfx)), rx3 = ticks_of(t.at(row, "rx3" + sfx));
  const uint32_t ra = interval32(low32(rx2), low32(tx1));
  const uint32_t db = interval32(low32(tx2), low32(rx1));
  const uint32_t ra2 = interval32(low32(rx3), low32(rx2));
  const uint32_t db2 = interval32(low32(tx3), low32(tx2));
  // A row "needs the wrap" when some interval of the accumulated values is not the modular one.
  const auto plain = [](uint64_t later, uint64_t earlier) { return static_cast<int64_t>(later) - static_cast<int64_t>(earlier); };
  const bool wrapped = plain(rx2, tx1) != ra || plain(tx2, rx1) != db || plain(rx3, rx2) != ra2 || plain(tx3, tx2) != db2;
  float tof = 0;
  EXPECT_TRUE(ds_twr_ratio_tof_ticks(ra, db, ra2, db2, &tof)) << "row " << row;
  return {static_cast<double>(ticks_to_metres(tof)), wrapped};
}

TEST(MiluvDsTwr, ReproducesRangeRawWithin1mmOnEveryRow) {
  const Table t = load_miluv();
  ASSERT_EQ(t.rows.size(), 185u) << "shared/data/miluv/range_data.csv not found or changed";
  int wrapped = 0;
  double worst = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const Replayed r = replay(t, i, "_raw");
    wrapped += r.wrapped;
    const double err = std::abs(r.range_m - t.at(i, "range_raw"));
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-3) << "row " << i << ": " << r.range_m << " vs " << t.at(i, "range_raw");
  }
  EXPECT_EQ(wrapped, 13) << "data/README §6: 13 of 185 rows need the wrap";
  RecordProperty("worst_error_mm", std::to_string(worst * 1e3));
}

TEST(MiluvDsTwr, CalibratedTimestampsAgreeWithinTickQuantisation) {
  // The calibrated columns carry fractional-tick corrections that a 32-bit tick field cannot
  // hold; rounded to whole ticks they still give MILUV's calibrated range within a tick of light
  // path (4.69 mm), which checks the interval bookkeeping on a second set of timestamps.
  const Table t = load_miluv();
  ASSERT_EQ(t.rows.size(), 185u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_LT(std::abs(replay(t, i, "").range_m - t.at(i, "range")), kMetresPerTickF) << "row " << i;
  }
}

}  // namespace
}  // namespace landloc::uwb
