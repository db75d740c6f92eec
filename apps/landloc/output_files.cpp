// SPDX-License-Identifier: MIT
#include "apps/landloc/output_files.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace landloc::app {

bool write_file_atomically(const std::string& path, const std::string& contents, std::string* error) {
  // A name of this process and call: two writers of the same file (a sweep's shards writing the
  // same manifest) must not share a temporary, or one would rename the other's away.
  static std::atomic<unsigned> calls{0};
  const std::string tmp = path + "." + std::to_string(::getpid()) + "-" + std::to_string(calls++) + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    if (!out) {
      *error = tmp + ": cannot write";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    *error = path + ": cannot rename into place: " + ec.message();
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

bool make_directory(const std::string& path, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    *error = path + ": cannot create the output directory: " + ec.message();
    return false;
  }
  return true;
}

}  // namespace landloc::app
