// SPDX-License-Identifier: MIT
#include "io/usd_log_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include "io/crc32.hpp"
#include "io/little_endian.hpp"
#include "io/usd_log_format.hpp"

namespace landloc::io {

// The reader fills a log's columns directly (sizes known from a first pass), bypassing append().
struct UsdLogAccess {
  static void set_version(UsdLog& log, uint16_t version) { log.version_ = version; }
  static void set_crc(UsdLog& log, uint32_t crc) { log.crc_ = crc; }
  static std::optional<size_t> index_of(const UsdLog& log, uint16_t id) { return log.index_of(id); }
  static std::vector<uint16_t>& record_order(UsdLog& log) { return log.record_order_; }
  static std::vector<uint64_t>& timestamps(UsdLog& log, size_t event) { return log.events_[event].timestamps_us_; }
  static std::vector<std::vector<double>>& columns(UsdLog& log, size_t event) { return log.events_[event].columns_; }
};

namespace {

using Bytes = std::span<const uint8_t>;

uint16_t u16(Bytes b, size_t pos) { return static_cast<uint16_t>(load_le(b.data() + pos, 2)); }
uint32_t u32(Bytes b, size_t pos) { return static_cast<uint32_t>(load_le(b.data() + pos, 4)); }

Error error_at(ErrorCode code, uint64_t offset, const std::string& what) {
  return Error{code, offset, "byte " + std::to_string(offset) + ": " + what};
}

std::string hex(uint64_t v, int digits) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return s;
}

std::string describe_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 0x20 && u < 0x7F) ? "'" + std::string(1, c) + "'" : hex(u, 2);
}

// The NUL-terminated string at `pos`, or nullopt when the data ends before its NUL.
std::optional<std::string_view> cstring(Bytes b, size_t pos) {
  if (pos >= b.size()) return std::nullopt;
  const void* nul = std::memchr(b.data() + pos, 0, b.size() - pos);
  if (!nul) return std::nullopt;
  const size_t len = static_cast<size_t>(static_cast<const uint8_t*>(nul) - (b.data() + pos));
  return std::string_view(reinterpret_cast<const char*>(b.data() + pos), len);
}

// Reads the event definitions from byte 5 on; `pos` ends at the first record.
Error parse_definitions(Bytes b, UsdLog& log, size_t& pos) {
  const uint16_t count = u16(b, 3);
  pos = kUsdFixedHeaderBytes;
  for (size_t k = 0; k < count; ++k) {
    const size_t def_start = pos;
    const std::string which = "event definition " + std::to_string(k + 1) + " of " + std::to_string(count);
    if (b.size() - pos < kUsdIdBytes)
      return error_at(ErrorCode::TruncatedHeader, pos, "the file ends inside the id of " + which);
    EventDef def;
    def.id = u16(b, pos);
    pos += kUsdIdBytes;
    const std::optional<std::string_view> name = cstring(b, pos);
    if (!name) return error_at(ErrorCode::TruncatedHeader, pos, "the file ends inside the name of " + which);
    def.name = *name;
    pos += name->size() + 1;
    if (b.size() - pos < 2)
      return error_at(ErrorCode::TruncatedHeader, pos,
                      "the file ends inside the variable count of event '" + def.name + "'");
    const uint16_t variables = u16(b, pos);
    pos += 2;
    def.variables.reserve(variables);
    for (size_t j = 0; j < variables; ++j) {
      const std::optional<std::string_view> spec = cstring(b, pos);
      if (!spec)
        return error_at(ErrorCode::TruncatedHeader, pos,
                        "the file ends inside variable " + std::to_string(j + 1) + " of " + std::to_string(variables) +
                            " of event '" + def.name + "'");
      const size_t n = spec->size();
      if (n < 3 || (*spec)[n - 1] != ')' || (*spec)[n - 3] != '(')
        return error_at(ErrorCode::BadVariableSpec, pos,
                        "variable \"" + std::string(*spec) + "\" of event '" + def.name + "' is not written name(t)");
      const std::optional<VarType> type = var_type_from_char((*spec)[n - 2]);
      if (!type)
        return error_at(ErrorCode::UnknownType, pos + n - 2,
                        "variable \"" + std::string(*spec) + "\" of event '" + def.name +
                            "' has the unknown type character " + describe_char((*spec)[n - 2]));
      def.variables.push_back(VariableDef{std::string(spec->substr(0, n - 3)), *type});
      pos += n + 1;
    }
    if (Error e = log.add_event(std::move(def))) return error_at(e.code, def_start, e.message);
  }
  return {};
}

// Pass 1: the record structure over [pos, end): record_order and per-event counts, up to the first
// record that is not one. `pos` ends at that record (or at `end`).
Error walk_records(Bytes b, UsdLog& log, const std::vector<size_t>& record_size, size_t end, size_t& pos,
                   std::vector<size_t>& counts) {
  std::vector<uint16_t>& order = UsdLogAccess::record_order(log);
  while (pos < end) {
    if (end - pos < kUsdIdBytes)
      return error_at(ErrorCode::RecordOverrun, pos,
                      "a record starts 1 byte before the end of the data (byte " + std::to_string(end) + ")");
    const uint16_t id = u16(b, pos);
    const std::optional<size_t> index = UsdLogAccess::index_of(log, id);
    if (!index)
      return error_at(ErrorCode::UnknownEventId, pos,
                      "record with the unknown event id " + std::to_string(id) + " (" + hex(id, 4) +
                          "): the file is corrupt from here");
    const size_t size = record_size[*index];
    if (size > end - pos)
      return error_at(ErrorCode::RecordOverrun, pos,
                      "record of '" + log.events()[*index].name() + "' (" + std::to_string(size) + " bytes) runs " +
                          std::to_string(size - (end - pos)) + " bytes past the end of the data (byte " +
                          std::to_string(end) + ", where the 4-byte CRC starts)");
    order.push_back(static_cast<uint16_t>(*index));
    ++counts[*index];
    pos += size;
  }
  return {};
}

// Pass 2: decodes the records pass 1 accepted, straight into pre-sized columns.
void decode_records(Bytes b, UsdLog& log, uint16_t version, const std::vector<size_t>& record_size,
                    const std::vector<size_t>& counts, size_t pos) {
  const size_t n_events = log.events().size();
  for (size_t i = 0; i < n_events; ++i) {
    UsdLogAccess::timestamps(log, i).reserve(counts[i]);
    for (std::vector<double>& c : UsdLogAccess::columns(log, i)) c.reserve(counts[i]);
  }
  const size_t timestamp_bytes = usd_timestamp_bytes(version);
  for (const uint16_t index : log.record_order()) {
    const uint64_t raw_time = load_le(b.data() + pos + kUsdIdBytes, timestamp_bytes);
    UsdLogAccess::timestamps(log, index).push_back(version == 1 ? raw_time * 1000 : raw_time);  // v1: ms
    std::vector<std::vector<double>>& columns = UsdLogAccess::columns(log, index);
    const std::vector<VariableDef>& variables = log.events()[index].def().variables;
    const uint8_t* value = b.data() + pos + kUsdIdBytes + timestamp_bytes;
    for (size_t v = 0; v < variables.size(); ++v) {
      columns[v].push_back(decode_value(variables[v].type, value));
      value += var_type_size(variables[v].type);
    }
    pos += record_size[index];
  }
}

Error parse(Bytes b, UsdLog& log) {
  if (b.size() < kUsdFixedHeaderBytes)
    return error_at(ErrorCode::TooShort, b.size(),
                    "the file is " + std::to_string(b.size()) + " bytes, shorter than the 5-byte start of the header");
  if (b[0] != kUsdMagic) return error_at(ErrorCode::BadMagic, 0, "magic byte is " + hex(b[0], 2) + ", not 0xBC");
  const uint16_t version = u16(b, 1);
  if (version != 1 && version != 2)
    return error_at(ErrorCode::UnsupportedVersion, 1,
                    "format version " + std::to_string(version) + " (this reader knows 1 and 2)");
  UsdLogAccess::set_version(log, version);

  size_t pos = 0;
  if (Error e = parse_definitions(b, log, pos)) return e;
  const size_t header_end = pos;
  if (b.size() - header_end < kUsdCrcBytes)
    return error_at(ErrorCode::MissingCrc, b.size(),
                    "the file ends " + std::to_string(b.size() - header_end) +
                        " bytes after the header, no room for the 4-byte CRC");
  const size_t data_end = b.size() - kUsdCrcBytes;
  const uint32_t stored_crc = u32(b, data_end);
  const uint32_t computed_crc = crc32(b.first(data_end));

  std::vector<size_t> record_size, counts(log.events().size(), 0);
  size_t smallest = SIZE_MAX;
  for (const EventLog& e : log.events()) {
    record_size.push_back(e.def().record_size(version));
    smallest = std::min(smallest, record_size.back());
  }
  if (!log.events().empty()) UsdLogAccess::record_order(log).reserve((data_end - header_end) / smallest);
  Error error = walk_records(b, log, record_size, data_end, pos, counts);
  if (stored_crc != computed_crc) {
    if (!error) {
      error = error_at(ErrorCode::BadCrc, data_end,
                       "stored CRC " + hex(stored_crc, 8) + ", but bytes [0, " + std::to_string(data_end) + ") give " +
                           hex(computed_crc, 8));
    } else if (b.size() - pos >= kUsdIdBytes) {
      // A file cut after its last record: that record reaches exactly to the end of the file.
      const std::optional<size_t> index = UsdLogAccess::index_of(log, u16(b, pos));
      if (index && b.size() - pos == record_size[*index]) {
        UsdLogAccess::record_order(log).push_back(static_cast<uint16_t>(*index));
        ++counts[*index];
        error = error_at(ErrorCode::MissingCrc, b.size(), "the records end where the file ends: it has no CRC");
      }
    }
    if (error.code != ErrorCode::BadCrc && error.code != ErrorCode::MissingCrc)
      error.message += " (and the CRC does not match)";
  }
  if (error.code != ErrorCode::MissingCrc) UsdLogAccess::set_crc(log, stored_crc);
  decode_records(b, log, version, record_size, counts, header_end);
  return error;
}

Error read_whole_file(const std::filesystem::path& path, std::vector<uint8_t>& out) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return Error{ErrorCode::Io, 0, "cannot open " + path.string() + ": " + std::strerror(errno)};
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) out.reserve(static_cast<size_t>(size));
  uint8_t chunk[1 << 16];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    out.insert(out.end(), chunk, chunk + n);
    if (n < sizeof chunk) break;
  }
  if (std::ferror(f.get()))
    return Error{ErrorCode::Io, out.size(),
                 "reading " + path.string() + " failed at byte " + std::to_string(out.size())};
  return {};
}

ReadResult finish(ReadResult r, const ReadOptions& options) {
  if (r.error && !options.keep_partial) r.log = UsdLog{};
  return r;
}

}  // namespace

ReadResult read_usd_log(std::span<const uint8_t> bytes, const ReadOptions& options) {
  ReadResult r;
  try {
    r.error = parse(bytes, r.log);
  } catch (const std::bad_alloc&) {
    r.log = UsdLog{};  // may be half filled
    r.error =
        Error{ErrorCode::OutOfMemory, 0, "out of memory reading a log of " + std::to_string(bytes.size()) + " bytes"};
  }
  return finish(std::move(r), options);
}

ReadResult read_usd_log_file(const std::filesystem::path& path, const ReadOptions& options) {
  ReadResult r;
  std::vector<uint8_t> bytes;
  try {
    r.error = read_whole_file(path, bytes);
  } catch (const std::bad_alloc&) {
    r.error = Error{ErrorCode::OutOfMemory, 0, "out of memory reading " + path.string()};
  }
  if (r.error) return finish(std::move(r), options);
  return read_usd_log(bytes, options);
}

}  // namespace landloc::io
