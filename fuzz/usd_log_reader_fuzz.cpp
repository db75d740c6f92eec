// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes through the Crazyflie uSD log reader (io/usd_log_reader.hpp), with
// and without keep_partial.
//
// Properties checked besides "no crash, no UB, no escaping exception" (each traps on violation):
// - An error has a code, a message starting "byte <offset>: " and an offset within the input
//   (≤ its size: a missing CRC is reported at the end), so a user can look at the bytes.
// - keep_partial changes only what is returned, not the verdict: same code, offset and message;
//   without it a failed read returns an empty log.
// - Whatever comes back (complete or partial) is consistent: every event's columns are as long as
//   its timestamps, and record_order() counts exactly the records the events hold.
// - A version-2 log that reads without error writes back to the very same bytes (the reader's and
//   the writer's documented promise, which the real logs rely on); a version-1 log, rewritten as
//   version 2, reads back with the same records.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/usd_log_reader.hpp"
#include "io/usd_log_writer.hpp"

namespace {

using namespace landloc::io;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_consistent(const UsdLog& log) {
  size_t records = 0;
  for (const EventLog& e : log.events()) {
    for (size_t v = 0; v < e.def().variables.size(); ++v) check(e.column(v).size() == e.size());
    records += e.size();
  }
  check(records == log.record_count());
  for (const uint16_t index : log.record_order()) check(index < log.events().size());
}

void check_error(const Error& e, size_t size) {
  check(e.code != ErrorCode::None && !e.message.empty());
  if (e.code == ErrorCode::OutOfMemory) return;  // not about a place in the file
  check(e.offset <= size);
  const std::string prefix = "byte " + std::to_string(e.offset) + ": ";
  check(e.message.compare(0, prefix.size(), prefix) == 0 && e.message.size() > prefix.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  const ReadResult whole = read_usd_log(bytes);
  const ReadResult partial = read_usd_log(bytes, ReadOptions{.keep_partial = true});

  check(whole.error.code == partial.error.code && whole.error.offset == partial.error.offset &&
        whole.error.message == partial.error.message);
  check_consistent(whole.log);
  check_consistent(partial.log);
  if (!whole.ok()) {
    check_error(whole.error, size);
    check(whole.log.events().empty() && whole.log.record_count() == 0);
    return 0;
  }
  check(whole.log.record_count() == partial.log.record_count());

  std::vector<uint8_t> written;
  check(!encode_usd_log(whole.log, written));
  if (whole.log.version() == 2) {
    check(written.size() == size && std::equal(written.begin(), written.end(), data));
  } else {
    check(whole.log.version() == 1);
    const ReadResult again = read_usd_log(written);
    check(again.ok() && again.log.version() == 2 && again.log.record_count() == whole.log.record_count());
  }
  return 0;
}
