// SPDX-License-Identifier: MIT
// Every way a log can be broken, applied to a valid buffer: the error code, the byte offset it
// names and, with keep_partial, the records before it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "io/crc32.hpp"
#include "io/usd_log_reader.hpp"
#include "usd_log_samples.hpp"

namespace landloc::io {
namespace {

using testing::encoded;
using testing::expect_prefix;
using testing::record_offsets;
using testing::sample_log;

constexpr ReadOptions kPartial{.keep_partial = true};

class UsdLogCorrupt : public ::testing::Test {
 protected:
  const UsdLog log_ = sample_log();
  const std::vector<uint8_t> bytes_ = encoded(log_);
  const std::vector<size_t> offsets_ = record_offsets(log_);  // records, then the end of the data
  const size_t header_ = log_.header_size();

  // Reads `b` both ways; checks the code and offset, that the message names the offset, that a
  // plain read returns no log and a partial one the first `records` records.
  void expect_error(const std::vector<uint8_t>& b, ErrorCode code, uint64_t offset, size_t records) const {
    const ReadResult plain = read_usd_log(b);
    EXPECT_EQ(plain.error.code, code) << error_code_name(plain.error.code) << ": " << plain.error.message;
    EXPECT_EQ(plain.error.offset, offset) << plain.error.message;
    EXPECT_NE(plain.error.message.find("byte " + std::to_string(offset)), std::string::npos) << plain.error.message;
    EXPECT_TRUE(plain.log.events().empty());
    EXPECT_EQ(plain.log.record_count(), 0u);
    const ReadResult part = read_usd_log(b, kPartial);
    EXPECT_EQ(part.error.code, code);
    EXPECT_EQ(part.error.offset, offset);
    if (offset >= header_) expect_prefix(part.log, log_, records);
  }

  std::vector<uint8_t> with_crc_fixed(std::vector<uint8_t> b) const {
    const uint32_t c = crc32(std::span<const uint8_t>(b).first(b.size() - 4));
    for (size_t k = 0; k < 4; ++k) b[b.size() - 4 + k] = static_cast<uint8_t>(c >> (8 * k));
    return b;
  }
};

TEST_F(UsdLogCorrupt, TheValidBufferReads) {
  const ReadResult r = read_usd_log(bytes_);
  ASSERT_TRUE(r.ok()) << r.error.message;
  EXPECT_EQ(r.log.record_count(), log_.record_count());
}

TEST_F(UsdLogCorrupt, ShorterThanTheHeaderStart) {
  for (size_t n = 0; n < 5; ++n) {
    const std::vector<uint8_t> b(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(n));
    expect_error(b, ErrorCode::TooShort, n, 0);
  }
}

TEST_F(UsdLogCorrupt, BadMagicAndUnsupportedVersions) {
  std::vector<uint8_t> b = bytes_;
  b[0] = 0xBD;
  expect_error(b, ErrorCode::BadMagic, 0, 0);
  for (const int version : {0, 3, 0x0200}) {
    b = bytes_;
    b[1] = static_cast<uint8_t>(version & 0xFF);
    b[2] = static_cast<uint8_t>(version >> 8);
    expect_error(b, ErrorCode::UnsupportedVersion, 1, 0);
  }
}

TEST_F(UsdLogCorrupt, TruncatedAtEveryOffset) {
  for (size_t cut = 5; cut < bytes_.size(); ++cut) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    const std::vector<uint8_t> b(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(cut));
    if (cut < header_) {
      const ReadResult r = read_usd_log(b, kPartial);
      EXPECT_EQ(r.error.code, ErrorCode::TruncatedHeader) << r.error.message;
      EXPECT_GE(r.error.offset, 5u);
      EXPECT_LE(r.error.offset, cut);
      EXPECT_LT(r.log.events().size(), log_.events().size());
      continue;
    }
    if (cut < header_ + 4) {
      expect_error(b, ErrorCode::MissingCrc, cut, 0);
      continue;
    }
    // The file cut at a record boundary reads as all records before it, without a CRC.
    const auto boundary = std::find(offsets_.begin(), offsets_.end(), cut);
    if (boundary != offsets_.end()) {
      expect_error(b, ErrorCode::MissingCrc, cut, static_cast<size_t>(boundary - offsets_.begin()));
      continue;
    }
    // Otherwise the last 4 bytes are taken for a CRC: the first record reaching past them
    // overruns, or, when a record ends right there, the CRC is wrong.
    const size_t data_end = cut - 4;
    size_t k = 0;
    while (offsets_[k + 1] <= data_end) ++k;
    if (offsets_[k] == data_end)
      expect_error(b, ErrorCode::BadCrc, data_end, k);
    else
      expect_error(b, ErrorCode::RecordOverrun, offsets_[k], k);
  }
}

TEST_F(UsdLogCorrupt, FlippedCrcOrDataByteIsABadCrcWithAllRecords) {
  for (size_t k = 0; k < 4; ++k) {
    std::vector<uint8_t> b = bytes_;
    b[b.size() - 4 + k] ^= 0x01;
    expect_error(b, ErrorCode::BadCrc, b.size() - 4, log_.record_count());
    const ReadResult r = read_usd_log(b, kPartial);
    EXPECT_NE(r.log.crc(), crc32(std::span<const uint8_t>(b).first(b.size() - 4)));
  }
  std::vector<uint8_t> b = bytes_;
  b[offsets_[3] + 12] ^= 0x40;  // a value byte: the structure holds, only the CRC tells
  const ReadResult r = read_usd_log(b, kPartial);
  EXPECT_EQ(r.error.code, ErrorCode::BadCrc);
  EXPECT_EQ(r.log.record_count(), log_.record_count());
}

TEST_F(UsdLogCorrupt, UnknownEventIdStopsTheParseThere) {
  for (const size_t k : {size_t{0}, size_t{5}, log_.record_count() - 1}) {
    std::vector<uint8_t> b = bytes_;
    b[offsets_[k]] = 0x77;
    b[offsets_[k] + 1] = 0x77;
    expect_error(b, ErrorCode::UnknownEventId, offsets_[k], k);
    expect_error(with_crc_fixed(b), ErrorCode::UnknownEventId, offsets_[k], k);
  }
  std::vector<uint8_t> b = bytes_;
  b[offsets_[1]] = 0x77;  // record 1 is of id 300 = 0x012C: now 0x0177
  const ReadResult r = read_usd_log(b);
  EXPECT_NE(r.error.message.find("375 (0x0177)"), std::string::npos) << r.error.message;
}

TEST_F(UsdLogCorrupt, RecordOverrunningTheDataEvenWithAValidCrc) {
  const size_t last = log_.record_count() - 1;
  for (const size_t dropped : {1, 3, 9}) {
    std::vector<uint8_t> b(bytes_.begin(), bytes_.end() - 4 - dropped);
    b.insert(b.end(), 4, 0);
    expect_error(with_crc_fixed(b), ErrorCode::RecordOverrun, offsets_[last], last);
  }
  std::vector<uint8_t> b(bytes_.begin(), bytes_.end() - 4);  // one stray byte before the CRC
  b.push_back(0x09);
  b.insert(b.end(), 4, 0);
  expect_error(with_crc_fixed(b), ErrorCode::RecordOverrun, offsets_.back(), log_.record_count());
}

TEST_F(UsdLogCorrupt, MissingCrcKeepsEveryRecord) {
  const std::vector<uint8_t> b(bytes_.begin(), bytes_.end() - 4);
  expect_error(b, ErrorCode::MissingCrc, b.size(), log_.record_count());
  EXPECT_FALSE(read_usd_log(b, kPartial).log.crc().has_value());
}

TEST_F(UsdLogCorrupt, BadDefinitionsNameTheirOffset) {
  const std::string header(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(header_));
  const size_t spec = header.find("distanceDiff(f)");
  ASSERT_NE(spec, std::string::npos);
  std::vector<uint8_t> b = bytes_;
  b[spec + 13] = 'q';
  expect_error(b, ErrorCode::UnknownType, spec + 13, 0);
  b = bytes_;
  b[spec + 14] = ']';
  expect_error(b, ErrorCode::BadVariableSpec, spec, 0);
  // The second definition ("allInts", id 300) given the first one's id 9.
  const size_t second = header.find("allInts") - 2;
  b = bytes_;
  b[second] = 9;
  b[second + 1] = 0;
  expect_error(b, ErrorCode::DuplicateEventId, second, 0);
  const ReadResult r = read_usd_log(b, kPartial);
  ASSERT_EQ(r.log.events().size(), 1u);  // the definitions before it
  EXPECT_EQ(r.log.events()[0].name(), "estTDOA");
}

TEST_F(UsdLogCorrupt, RandomDamageNeverCrashesAndPartialLogsStayConsistent) {
  std::mt19937 rng(20240607);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<uint8_t> b = bytes_;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) b[rng() % b.size()] = static_cast<uint8_t>(rng());
    if (trial % 3 == 0) b.resize(rng() % b.size());
    const ReadResult r = read_usd_log(b, kPartial);
    if (r.ok()) continue;  // e.g. a flip inside an unused byte pattern that also fixed the CRC: unlikely
    EXPECT_LE(r.error.offset, b.size());
    EXPECT_FALSE(r.error.message.empty());
    size_t records = 0;
    for (const EventLog& e : r.log.events()) {
      for (size_t v = 0; v < e.def().variables.size(); ++v) ASSERT_EQ(e.column(v).size(), e.size());
      records += e.size();
    }
    EXPECT_EQ(records, r.log.record_count());
  }
}

}  // namespace
}  // namespace landloc::io
