// SPDX-License-Identifier: MIT
// In-memory Crazyflie uSD event log (format of data/README §4): the header's event definitions in
// file order and, per event, a column store of its records (timestamps in µs, one column of
// doubles per variable), plus the order in which the records stood in the file so a log read
// from disk is written back byte for byte. A log is also how one is built for writing:
// add_event() the definitions, append() the records, then io/usd_log_writer.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/usd_var_type.hpp"

namespace landloc::io {

enum class ErrorCode : uint8_t {
  None,
  // reading
  Io,                  // the file cannot be opened, read or written
  TooShort,            // fewer than the 5 bytes of magic, version and event count
  BadMagic,            // byte 0 is not 0xBC
  UnsupportedVersion,  // the version is neither 1 nor 2
  TruncatedHeader,     // the file ends inside an event definition
  BadVariableSpec,     // a variable is not written "name(t)"
  UnknownType,         // t is none of B b H h I i f e
  DuplicateEventId,    // two definitions share an id (also when building a log)
  UnknownEventId,      // a record's id is not in the header: the file is corrupt from there
  RecordOverrun,       // a record runs past the end of the data (4 bytes before the end)
  MissingCrc,          // the records end where the file ends: no CRC was written
  BadCrc,              // the stored CRC is not the CRC-32 of bytes [0, L-4)
  // building a log
  WrongValueCount,  // append() got a number of values other than the event's variable count
  ValueOutOfRange,  // an integer variable got a fraction, NaN or a value outside its type
  BadName,          // a name holds a NUL byte, which the format uses as terminator
  TooMany,          // more than 65535 events or variables per event
  // either
  OutOfMemory,
};

std::string_view error_code_name(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::None;
  uint64_t offset = 0;  // reading: the byte offset in the file where the problem is; building: 0
  std::string message;  // what is wrong, with the offset when reading
  explicit operator bool() const { return code != ErrorCode::None; }
};

struct VariableDef {
  std::string name;  // e.g. "gyro.x" (the type is written after it as "(f)")
  VarType type = VarType::F32;
};

struct EventDef {
  uint16_t id = 0;   // the firmware's event-trigger id
  std::string name;  // e.g. "estGyroscope"
  std::vector<VariableDef> variables;

  size_t payload_size() const;                     // Σ variable sizes
  size_t record_size(uint16_t version = 2) const;  // 2 (id) + 8 (timestamp; 4 in version 1) + payload
  std::optional<size_t> variable_index(std::string_view variable) const;
};

class EventLog {
 public:
  const EventDef& def() const { return def_; }
  uint16_t id() const { return def_.id; }
  const std::string& name() const { return def_.name; }
  size_t size() const { return timestamps_us_.size(); }  // records
  const std::vector<uint64_t>& timestamps_us() const { return timestamps_us_; }
  const std::vector<double>& column(size_t variable) const { return columns_[variable]; }
  const std::vector<double>* column(std::string_view variable) const;  // nullptr when not a variable
  double value(size_t record, size_t variable) const { return columns_[variable][record]; }

 private:
  friend class UsdLog;
  friend struct UsdLogAccess;
  EventDef def_;
  std::vector<uint64_t> timestamps_us_;
  std::vector<std::vector<double>> columns_;  // columns_[variable][record]
};

class UsdLog {
 public:
  static constexpr uint16_t kWrittenVersion = 2;
  static constexpr size_t kMaxEvents = 0xFFFF;  // count and variable counts are uint16

  uint16_t version() const { return version_; }                    // of the file read; 2 for a log built here
  std::optional<uint32_t> crc() const { return crc_; }             // as stored in the file read
  const std::vector<EventLog>& events() const { return events_; }  // header order
  size_t header_size() const;  // bytes the definitions take in a file (614 for the UTIL logs)
  size_t record_count() const { return record_order_.size(); }
  // The index into events() of every record, in file (append) order.
  const std::vector<uint16_t>& record_order() const { return record_order_; }

  const EventLog* find(std::string_view event_name) const;
  const EventLog* find(uint16_t event_id) const;
  const std::vector<double>* column(std::string_view event_name, std::string_view variable) const;
  // By variable name alone ("gyro.x"): nullptr when no event, or more than one, has it.
  const std::vector<double>* column(std::string_view variable) const;
  const std::vector<uint64_t>* timestamps_us(std::string_view event_name) const;

  // Definitions go into the header in the order they are added.
  Error add_event(EventDef def);
  // One record. Values in header order; integer variables must be representable(); float ones
  // are stored rounded to their type (quantize()), so the log holds what a reader gets back.
  Error append(uint16_t event_id, uint64_t timestamp_us, std::span<const double> values);
  Error append(uint16_t event_id, uint64_t timestamp_us, std::initializer_list<double> values) {
    return append(event_id, timestamp_us, std::span<const double>(values.begin(), values.size()));
  }

 private:
  friend struct UsdLogAccess;
  std::optional<size_t> index_of(uint16_t event_id) const;

  uint16_t version_ = kWrittenVersion;
  std::optional<uint32_t> crc_;
  std::vector<EventLog> events_;
  std::vector<int32_t> index_of_id_;  // event id -> index into events_, -1 when undefined
  std::vector<uint16_t> record_order_;
};

}  // namespace landloc::io
