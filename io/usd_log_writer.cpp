// SPDX-License-Identifier: MIT
#include "io/usd_log_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <string>

#include "io/crc32.hpp"
#include "io/little_endian.hpp"
#include "io/usd_log_format.hpp"

namespace landloc::io {
namespace {

uint8_t* put_cstring(uint8_t* p, std::string_view s) {
  std::memcpy(p, s.data(), s.size());
  p[s.size()] = 0;
  return p + s.size() + 1;
}

void encode_into(const UsdLog& log, std::vector<uint8_t>& out) {
  constexpr uint16_t version = UsdLog::kWrittenVersion;
  const std::vector<EventLog>& events = log.events();
  size_t total = log.header_size() + kUsdCrcBytes;
  for (const EventLog& e : events) total += e.size() * e.def().record_size(version);
  out.assign(total, 0);

  uint8_t* p = out.data();
  *p++ = kUsdMagic;
  p = store_le(version, p, 2);
  p = store_le(events.size(), p, 2);
  for (const EventLog& e : events) {
    p = store_le(e.id(), p, kUsdIdBytes);
    p = put_cstring(p, e.name());
    p = store_le(e.def().variables.size(), p, 2);
    for (const VariableDef& v : e.def().variables) {
      std::memcpy(p, v.name.data(), v.name.size());
      p += v.name.size();
      const char suffix[] = {'(', var_type_char(v.type), ')'};
      std::memcpy(p, suffix, sizeof suffix);
      p[sizeof suffix] = 0;
      p += sizeof suffix + 1;
    }
  }
  std::vector<size_t> next_row(events.size(), 0);
  for (const uint16_t index : log.record_order()) {
    const EventLog& e = events[index];
    const size_t row = next_row[index]++;
    p = store_le(e.id(), p, kUsdIdBytes);
    p = store_le(e.timestamps_us()[row], p, usd_timestamp_bytes(version));
    const std::vector<VariableDef>& variables = e.def().variables;
    for (size_t v = 0; v < variables.size(); ++v) {
      encode_value(variables[v].type, e.value(row, v), p);
      p += var_type_size(variables[v].type);
    }
  }
  const size_t data_end = static_cast<size_t>(p - out.data());
  store_le(crc32(std::span<const uint8_t>(out.data(), data_end)), p, kUsdCrcBytes);
}

Error io_error(const std::string& what) { return Error{ErrorCode::Io, 0, what + ": " + std::strerror(errno)}; }

Error write_all_and_sync(int fd, const std::vector<uint8_t>& bytes, const std::string& name) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return io_error("writing " + name);
    done += static_cast<size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) return io_error("setting the mode of " + name);
  if (::fsync(fd) != 0) return io_error("flushing " + name);
  return {};
}

}  // namespace

Error encode_usd_log(const UsdLog& log, std::vector<uint8_t>& out) {
  try {
    encode_into(log, out);
  } catch (const std::bad_alloc&) {
    out.clear();
    return Error{ErrorCode::OutOfMemory, 0,
                 "out of memory encoding a log of " + std::to_string(log.record_count()) + " records"};
  }
  return {};
}

Error write_usd_log_file(const UsdLog& log, const std::filesystem::path& path) {
  std::vector<uint8_t> bytes;
  if (Error e = encode_usd_log(log, bytes)) return e;
  try {
    std::string temp = path.string() + ".tmp.XXXXXX";
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return io_error("creating a temporary file beside " + path.string());
    Error e = write_all_and_sync(fd, bytes, temp);
    if (::close(fd) != 0 && !e) e = io_error("closing " + temp);
    if (!e && std::rename(temp.c_str(), path.c_str()) != 0) e = io_error("renaming " + temp + " to " + path.string());
    if (e) ::unlink(temp.c_str());
    return e;
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::OutOfMemory, 0, "out of memory writing " + path.string()};
  }
}

}  // namespace landloc::io
