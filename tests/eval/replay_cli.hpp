// SPDX-License-Identifier: MIT
// For the tests that run `landloc replay` as a user does (LANDLOC_CLI, the shared logs).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace landloc::test {

inline const std::string kUtilLogs = std::string(LANDLOC_SHARED_DATA) + "/util";

// A whole file as bytes.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `landloc replay ARGS --no-figures`, stderr into `err`; the exit code (−1: not exited).
inline int run_replay(const std::string& args, const std::filesystem::path& err) {
  const std::string cmd = std::string(LANDLOC_CLI) + " replay " + args + " --no-figures >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace landloc::test
