// SPDX-License-Identifier: MIT
// `landloc replay` on a log cut short (a battery pulled at landing): refused with the cut named and
// the flag offered; with --keep-partial the intact prefix is replayed, a warning printed and the cut
// stated in summary.json. The truncated copy is made here from a shared log.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/eval/replay_cli.hpp"

namespace landloc {
namespace {

namespace fs = std::filesystem;
const std::string& kUtil = test::kUtilLogs;

using test::slurp;
using test::run_replay;

TEST(ReplayKeepPartial, TruncatedLogIsRefusedOrReplayedUpToTheCut) {
  const fs::path dir = fs::temp_directory_path() / ("landloc_keep_partial_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string whole = slurp(kUtil + "/twr-static-0607-log00/log00");
  ASSERT_GT(whole.size(), 100000u);
  const fs::path cut = dir / "log00_cut";
  // 60 % of the bytes, 7 bytes into a record: neither the CRC nor the last record is intact.
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() * 6 / 10 + 7);
  const std::string anchors = " --anchors '" + kUtil + "/surveys/anchors_0607.csv'";
  const fs::path err = dir / "stderr.txt";
  // Built by append: GCC 12 warns (-Wstringop-overflow, a false positive) on "'" + std::string.
  const std::string cut_args = std::string("'").append(cut.string()).append("'").append(anchors);

  EXPECT_EQ(run_replay(cut_args + " --out '" + (dir / "refused").string() + "'", err), 2);
  EXPECT_NE(slurp(err).find("--keep-partial"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "refused" / "summary.json"));

  const fs::path out = dir / "kept";
  EXPECT_EQ(run_replay(cut_args + " --keep-partial --out '" + out.string() + "'", err), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("WARNING"), std::string::npos) << slurp(err);
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"truncated\": {"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"records_kept\""), std::string::npos);
  EXPECT_NE(summary.find("\"xy\""), std::string::npos);  // an RMSE over the kept part

  // The whole log with the flag: nothing is cut.
  const fs::path full = dir / "full";
  EXPECT_EQ(run_replay("'" + kUtil + "/twr-static-0607-log00/log00'" + anchors + " --keep-partial --out '" + full.string() + "'", err), 0);
  EXPECT_NE(slurp(full / "summary.json").find("\"truncated\": null"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace landloc
