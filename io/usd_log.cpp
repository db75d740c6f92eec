// SPDX-License-Identifier: MIT
#include "io/usd_log.hpp"

#include <algorithm>
#include <cstdio>
#include <new>
#include <utility>

#include "io/usd_log_format.hpp"

namespace landloc::io {
namespace {

bool has_nul(std::string_view s) { return s.find('\0') != std::string_view::npos; }

Error build_error(ErrorCode code, std::string message) { return Error{code, 0, std::move(message)}; }

}  // namespace

std::string_view error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::None: return "None";
    case ErrorCode::Io: return "Io";
    case ErrorCode::TooShort: return "TooShort";
    case ErrorCode::BadMagic: return "BadMagic";
    case ErrorCode::UnsupportedVersion: return "UnsupportedVersion";
    case ErrorCode::TruncatedHeader: return "TruncatedHeader";
    case ErrorCode::BadVariableSpec: return "BadVariableSpec";
    case ErrorCode::UnknownType: return "UnknownType";
    case ErrorCode::DuplicateEventId: return "DuplicateEventId";
    case ErrorCode::UnknownEventId: return "UnknownEventId";
    case ErrorCode::RecordOverrun: return "RecordOverrun";
    case ErrorCode::MissingCrc: return "MissingCrc";
    case ErrorCode::BadCrc: return "BadCrc";
    case ErrorCode::WrongValueCount: return "WrongValueCount";
    case ErrorCode::ValueOutOfRange: return "ValueOutOfRange";
    case ErrorCode::BadName: return "BadName";
    case ErrorCode::TooMany: return "TooMany";
    case ErrorCode::OutOfMemory: return "OutOfMemory";
  }
  return "?";
}

size_t EventDef::payload_size() const {
  size_t n = 0;
  for (const VariableDef& v : variables) n += var_type_size(v.type);
  return n;
}

size_t EventDef::record_size(uint16_t version) const {
  return kUsdIdBytes + usd_timestamp_bytes(version) + payload_size();
}

std::optional<size_t> EventDef::variable_index(std::string_view variable) const {
  for (size_t i = 0; i < variables.size(); ++i)
    if (variables[i].name == variable) return i;
  return std::nullopt;
}

const std::vector<double>* EventLog::column(std::string_view variable) const {
  const std::optional<size_t> i = def_.variable_index(variable);
  return i ? &columns_[*i] : nullptr;
}

size_t UsdLog::header_size() const {
  size_t n = kUsdFixedHeaderBytes;
  for (const EventLog& e : events_) {
    n += kUsdIdBytes + e.def_.name.size() + 1 + 2;
    for (const VariableDef& v : e.def_.variables) n += v.name.size() + 4;  // "(t)" and NUL
  }
  return n;
}

std::optional<size_t> UsdLog::index_of(uint16_t event_id) const {
  if (event_id >= index_of_id_.size() || index_of_id_[event_id] < 0) return std::nullopt;
  return static_cast<size_t>(index_of_id_[event_id]);
}

const EventLog* UsdLog::find(std::string_view event_name) const {
  for (const EventLog& e : events_)
    if (e.name() == event_name) return &e;
  return nullptr;
}

const EventLog* UsdLog::find(uint16_t event_id) const {
  const std::optional<size_t> i = index_of(event_id);
  return i ? &events_[*i] : nullptr;
}

const std::vector<double>* UsdLog::column(std::string_view event_name, std::string_view variable) const {
  const EventLog* e = find(event_name);
  return e ? e->column(variable) : nullptr;
}

const std::vector<double>* UsdLog::column(std::string_view variable) const {
  const std::vector<double>* found = nullptr;
  for (const EventLog& e : events_) {
    if (const std::vector<double>* c = e.column(variable)) {
      if (found) return nullptr;  // ambiguous
      found = c;
    }
  }
  return found;
}

const std::vector<uint64_t>* UsdLog::timestamps_us(std::string_view event_name) const {
  const EventLog* e = find(event_name);
  return e ? &e->timestamps_us() : nullptr;
}

Error UsdLog::add_event(EventDef def) {
  if (events_.size() >= kMaxEvents) return build_error(ErrorCode::TooMany, "a log holds at most 65535 event types");
  if (def.variables.size() > 0xFFFF)
    return build_error(ErrorCode::TooMany, "event '" + def.name + "' has more than 65535 variables");
  if (index_of(def.id))
    return build_error(ErrorCode::DuplicateEventId, "event id " + std::to_string(def.id) + " ('" + def.name +
                                                        "') is already defined as '" + find(def.id)->name() + "'");
  if (has_nul(def.name)) return build_error(ErrorCode::BadName, "an event name holds a NUL byte");
  for (const VariableDef& v : def.variables)
    if (has_nul(v.name)) return build_error(ErrorCode::BadName, "a variable of '" + def.name + "' holds a NUL byte");
  const uint16_t id = def.id;
  try {
    if (id >= index_of_id_.size()) index_of_id_.resize(size_t{id} + 1, -1);
    EventLog e;
    e.columns_.resize(def.variables.size());
    e.def_ = std::move(def);
    events_.push_back(std::move(e));
  } catch (const std::bad_alloc&) {
    return build_error(ErrorCode::OutOfMemory, "out of memory adding an event");
  }
  index_of_id_[id] = static_cast<int32_t>(events_.size() - 1);
  return {};
}

Error UsdLog::append(uint16_t event_id, uint64_t timestamp_us, std::span<const double> values) {
  const std::optional<size_t> index = index_of(event_id);
  if (!index) return build_error(ErrorCode::UnknownEventId, "no event with id " + std::to_string(event_id));
  EventLog& e = events_[*index];
  const std::vector<VariableDef>& vars = e.def_.variables;
  if (values.size() != vars.size())
    return build_error(ErrorCode::WrongValueCount, "event '" + e.name() + "' has " + std::to_string(vars.size()) +
                                                       " variables, got " + std::to_string(values.size()) + " values");
  for (size_t i = 0; i < vars.size(); ++i) {
    if (!representable(vars[i].type, values[i])) {
      char value[32];
      std::snprintf(value, sizeof value, "%.17g", values[i]);
      return build_error(ErrorCode::ValueOutOfRange, "event '" + e.name() + "', variable '" + vars[i].name + "' (" +
                                                         var_type_char(vars[i].type) + "): " + value +
                                                         " is not a value of its type");
    }
  }
  const size_t records = e.size(), total = record_order_.size();
  try {
    for (size_t i = 0; i < vars.size(); ++i) e.columns_[i].push_back(quantize(vars[i].type, values[i]));
    e.timestamps_us_.push_back(timestamp_us);
    record_order_.push_back(static_cast<uint16_t>(*index));
  } catch (const std::bad_alloc&) {  // undo the part that went in: the columns stay equally long
    for (std::vector<double>& c : e.columns_) c.resize(std::min(c.size(), records));
    e.timestamps_us_.resize(records);
    record_order_.resize(total);
    return build_error(ErrorCode::OutOfMemory, "out of memory appending a record");
  }
  return {};
}

}  // namespace landloc::io
