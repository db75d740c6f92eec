// SPDX-License-Identifier: MIT
// `landloc replay` on a log cut short (a battery pulled at landing): refused with the cut named and
// the flag offered; with --keep-partial the intact prefix is replayed, a warning printed and the cut
// stated in summary.json. The truncated copy is made here from a shared log.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;
const std::string kUtil = std::string(LANDLOC_SHARED_DATA) + "/util";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string(LANDLOC_CLI) + " replay " + args + " --no-figures >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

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

  EXPECT_EQ(run("'" + cut.string() + "'" + anchors + " --out '" + (dir / "refused").string() + "'", err), 2);
  EXPECT_NE(slurp(err).find("--keep-partial"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(dir / "refused" / "summary.json"));

  const fs::path out = dir / "kept";
  EXPECT_EQ(run("'" + cut.string() + "'" + anchors + " --keep-partial --out '" + out.string() + "'", err), 0) << slurp(err);
  EXPECT_NE(slurp(err).find("WARNING"), std::string::npos) << slurp(err);
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"truncated\": {"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"records_kept\""), std::string::npos);
  EXPECT_NE(summary.find("\"xy\""), std::string::npos);  // an RMSE over the kept part

  // The whole log with the flag: nothing is cut.
  const fs::path full = dir / "full";
  EXPECT_EQ(run("'" + kUtil + "/twr-static-0607-log00/log00'" + anchors + " --keep-partial --out '" + full.string() + "'", err), 0);
  EXPECT_NE(slurp(full / "summary.json").find("\"truncated\": null"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
