// SPDX-License-Identifier: MIT
// Building, writing and reading logs: bytes as data/README §4 lays them out, bit-exact values,
// write → read → write giving the same bytes, atomic file writes, version-1 timestamps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "io/crc32.hpp"
#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"
#include "usd_log_samples.hpp"

namespace landloc::io {
namespace {

using testing::bits_of;
using testing::encoded;
using testing::expect_same_log;
using testing::sample_log;

void put_u16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v & 0xFF));
  b.push_back(static_cast<uint8_t>(v >> 8));
}
void put_u32(std::vector<uint8_t>& b, uint32_t v) {
  put_u16(b, static_cast<uint16_t>(v & 0xFFFF));
  put_u16(b, static_cast<uint16_t>(v >> 16));
}
void put_str(std::vector<uint8_t>& b, const char* s) {
  for (; *s; ++s) b.push_back(static_cast<uint8_t>(*s));
  b.push_back(0);
}

std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("landloc_io_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(UsdLogWrite, BytesAreTheLayoutOfTheFormat) {
  UsdLog log;
  ASSERT_FALSE(log.add_event({0x0102, "ab", {{"x", VarType::I16}}}));
  ASSERT_FALSE(log.append(0x0102, 0x0807060504030201ull, {-2.0}));
  // Written by hand from data/README §4; the CRC is zlib.crc32 of the 29 bytes before it.
  const std::vector<uint8_t> expected = {
      0xBC, 0x02, 0x00, 0x01, 0x00,                                         // magic, version 2, 1 event
      0x02, 0x01, 'a',  'b',  0,    0x01, 0x00, 'x', '(', 'h', ')',  0,     // definition
      0x02, 0x01, 1,    2,    3,    4,    5,    6,   7,   8,   0xFE, 0xFF,  // record
      0x93, 0xAC, 0x5C, 0x99};                                              // CRC 0x995CAC93
  EXPECT_EQ(encoded(log), expected);
  EXPECT_EQ(log.header_size(), 17u);
  const ReadResult r = read_usd_log(expected);
  ASSERT_TRUE(r.ok()) << r.error.message;
  EXPECT_EQ(r.log.crc(), 0x995CAC93u);
  EXPECT_EQ(r.log.find("ab")->timestamps_us().at(0), 0x0807060504030201ull);
  EXPECT_EQ(r.log.find("ab")->value(0, 0), -2.0);
}

TEST(UsdLogRoundTrip, EveryTypeCharacterBitExactAndWriteReadWriteIsIdentical) {
  const UsdLog log = sample_log();
  const std::vector<uint8_t> bytes = encoded(log);
  const ReadResult r = read_usd_log(bytes);
  ASSERT_TRUE(r.ok()) << r.error.message;
  EXPECT_EQ(r.log.version(), 2);
  EXPECT_EQ(r.log.header_size(), log.header_size());
  EXPECT_EQ(bytes.size(), testing::record_offsets(log).back() + 4);
  expect_same_log(r.log, log);
  EXPECT_EQ(encoded(r.log), bytes);

  const EventLog& ints = *r.log.find(uint16_t{300});
  EXPECT_EQ(ints.value(1, 0), 255.0);
  EXPECT_EQ(ints.value(1, 1), -128.0);
  EXPECT_EQ(ints.value(1, 2), 65535.0);
  EXPECT_EQ(ints.value(1, 3), -32768.0);
  EXPECT_EQ(ints.value(1, 4), 4294967295.0);
  EXPECT_EQ(ints.value(1, 5), -2147483648.0);
  EXPECT_EQ(ints.value(0, 5), 2147483647.0);
  const EventLog& floats = *r.log.find("floats");
  EXPECT_EQ(bits_of(floats.value(0, 1)), bits_of(-0.0));
  EXPECT_EQ(floats.value(2, 0), 65504.0);
  EXPECT_EQ(floats.value(3, 1), std::ldexp(1.0, -149));
  EXPECT_EQ(double_to_float_bits(floats.value(4, 1)), 0xFF800001u);  // signalling NaN kept
  EXPECT_EQ(floats.timestamps_us().back(), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(r.log.find("empty")->size(), 4u);
  EXPECT_TRUE(r.log.find("empty")->def().variables.empty());
}

TEST(UsdLogRoundTrip, FloatsAreStoredAsTheFileHoldsThem) {
  UsdLog log;
  ASSERT_FALSE(log.add_event({1, "e", {{"h", VarType::F16}, {"f", VarType::F32}}}));
  ASSERT_FALSE(log.append(1, 5, {0.1, 0.1}));
  EXPECT_EQ(log.find(uint16_t{1})->value(0, 0), 0.0999755859375);  // nearest half
  EXPECT_EQ(log.find(uint16_t{1})->value(0, 1), static_cast<double>(0.1f));
  const ReadResult r = read_usd_log(encoded(log));
  ASSERT_TRUE(r.ok());
  expect_same_log(r.log, log);
}

TEST(UsdLogBuild, InvalidDefinitionsAndRecordsAreRefusedAndLeaveTheLogAsItWas) {
  UsdLog log;
  ASSERT_FALSE(log.add_event({5, "estGyroscope", {{"gyro.x", VarType::F32}, {"n", VarType::U8}}}));
  EXPECT_EQ(log.add_event({5, "other", {}}).code, ErrorCode::DuplicateEventId);
  EXPECT_EQ(log.add_event({6, std::string("a\0b", 3), {}}).code, ErrorCode::BadName);
  EXPECT_EQ(log.add_event({6, "ok", {{std::string("x\0", 2), VarType::U8}}}).code, ErrorCode::BadName);
  EXPECT_EQ(log.events().size(), 1u);
  EXPECT_EQ(log.append(4, 0, {1.0, 2.0}).code, ErrorCode::UnknownEventId);
  EXPECT_EQ(log.append(5, 0, {1.0}).code, ErrorCode::WrongValueCount);
  const Error e = log.append(5, 0, {1.0, 256.0});
  EXPECT_EQ(e.code, ErrorCode::ValueOutOfRange);
  EXPECT_NE(e.message.find("'n'"), std::string::npos) << e.message;
  EXPECT_EQ(log.append(5, 0, {1.0, 0.5}).code, ErrorCode::ValueOutOfRange);
  EXPECT_EQ(log.append(5, 0, {1.0, std::nan("")}).code, ErrorCode::ValueOutOfRange);
  EXPECT_EQ(log.record_count(), 0u);
  EXPECT_EQ(log.find("estGyroscope")->column(0).size(), 0u);
  EXPECT_FALSE(log.append(5, 0, {std::nan(""), 255.0}));
  EXPECT_EQ(log.record_count(), 1u);
}

TEST(UsdLogAccessors, LookUpByNameIdAndVariable) {
  const UsdLog log = sample_log();
  EXPECT_EQ(log.find("estTDOA")->id(), 9);
  EXPECT_EQ(log.find(uint16_t{7})->name(), "floats");
  EXPECT_EQ(log.find("nope"), nullptr);
  EXPECT_EQ(log.find(uint16_t{8}), nullptr);
  EXPECT_EQ(log.find(uint16_t{301}), nullptr);
  ASSERT_NE(log.column("estTDOA", "idB"), nullptr);
  EXPECT_EQ(log.column("estTDOA", "idB")->at(2), 5.0);
  EXPECT_EQ(log.column("distanceDiff"), log.column("estTDOA", "distanceDiff"));
  EXPECT_EQ(log.column("estTDOA", "u8"), nullptr);
  EXPECT_EQ(log.column("missing"), nullptr);
  EXPECT_EQ(log.timestamps_us("estTDOA")->size(), 10u);
  EXPECT_EQ(log.timestamps_us("nope"), nullptr);
  EXPECT_EQ(log.find("allInts")->def().variable_index("s16"), 3u);
  EXPECT_EQ(log.find("allInts")->def().record_size(), 2u + 8 + 1 + 1 + 2 + 2 + 4 + 4);
  EXPECT_EQ(log.find("allInts")->def().record_size(1), 2u + 4 + 14);

  UsdLog two;  // the same variable name in two events is ambiguous without the event
  ASSERT_FALSE(two.add_event({1, "a", {{"x", VarType::U8}}}));
  ASSERT_FALSE(two.add_event({2, "b", {{"x", VarType::U8}}}));
  EXPECT_EQ(two.column("x"), nullptr);
  EXPECT_NE(two.column("b", "x"), nullptr);
}

TEST(UsdLogRoundTrip, FileIsWrittenAtomicallyAndReadsBack) {
  const std::filesystem::path dir = scratch_dir();
  const std::filesystem::path path = dir / "log.bin";
  {
    std::ofstream old(path, std::ios::binary);
    old << "previous content";
  }
  const UsdLog log = sample_log();
  ASSERT_FALSE(write_usd_log_file(log, path));
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // the temporary file was renamed, none left behind
  EXPECT_EQ(std::filesystem::file_size(path), encoded(log).size());
  const ReadResult r = read_usd_log_file(path);
  ASSERT_TRUE(r.ok()) << r.error.message;
  expect_same_log(r.log, log);

  const Error e = write_usd_log_file(log, dir / "no_such_dir" / "log.bin");
  EXPECT_EQ(e.code, ErrorCode::Io);
  EXPECT_NE(e.message.find("no_such_dir"), std::string::npos) << e.message;
  const ReadResult missing = read_usd_log_file(dir / "absent.bin");
  EXPECT_EQ(missing.error.code, ErrorCode::Io);
  EXPECT_NE(missing.error.message.find("absent.bin"), std::string::npos) << missing.error.message;
  std::filesystem::remove_all(dir);
}

TEST(UsdLogVersion1, MillisecondTimestampsBecomeMicroseconds) {
  // Built by hand: records have a uint32 millisecond timestamp (data/README §4).
  std::vector<uint8_t> b = {0xBC};
  put_u16(b, 1);
  put_u16(b, 2);
  put_u16(b, 5);
  put_str(b, "estGyroscope");
  put_u16(b, 1);
  put_str(b, "gyro.x(f)");
  put_u16(b, 4);
  put_str(b, "estFlow");
  put_u16(b, 1);
  put_str(b, "motion.deltaX(h)");
  const size_t header = b.size();
  const uint32_t times_ms[] = {0, 16'956, 4'294'967'295u};
  for (const uint32_t t : times_ms) {
    put_u16(b, 5);
    put_u32(b, t);
    put_u32(b, std::bit_cast<uint32_t>(1.5f));
    put_u16(b, 4);
    put_u32(b, t + 1);
    put_u16(b, static_cast<uint16_t>(-3));
  }
  put_u32(b, crc32(b));

  const ReadResult r = read_usd_log(b);
  ASSERT_TRUE(r.ok()) << r.error.message;
  EXPECT_EQ(r.log.version(), 1);
  EXPECT_EQ(r.log.header_size(), header);
  EXPECT_EQ(r.log.find("estGyroscope")->def().record_size(1), 10u);
  const std::vector<uint64_t> gyro_us = {0, 16'956'000, 4'294'967'295'000ull};
  EXPECT_EQ(*r.log.timestamps_us("estGyroscope"), gyro_us);
  EXPECT_EQ(r.log.timestamps_us("estFlow")->at(1), 16'957'000u);
  EXPECT_EQ(r.log.column("gyro.x")->at(2), 1.5);
  EXPECT_EQ(r.log.column("motion.deltaX")->at(0), -3.0);
  EXPECT_EQ(r.log.timestamps_us("estFlow")->at(2), 0u);  // the uint32 itself wrapped: 2^32 - 1 + 1

  // Writing it gives version 2 with the same microseconds.
  const ReadResult v2 = read_usd_log(encoded(r.log));
  ASSERT_TRUE(v2.ok());
  EXPECT_EQ(v2.log.version(), 2);
  expect_same_log(v2.log, r.log);
}

}  // namespace
}  // namespace landloc::io
