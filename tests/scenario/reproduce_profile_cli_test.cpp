// SPDX-License-Identifier: MIT
// `landloc reproduce --profile` (issue 16 item 2): every drone on the named estimator profile, each
// results.json row says which; an unknown profile is refused (exit 2) before anything is written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landloc_reproduce_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

int run(const std::string& args) {
  const std::string cmd = std::string(LANDLOC_CLI) + " reproduce " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json results(const fs::path& dir) {
  std::ifstream in(dir / "results.json");
  return nlohmann::json::parse(in);
}

TEST(ReproduceProfile, EveryRowNamesItsEstimatorProfile) {
  const fs::path stock = scratch("stock"), plain = scratch("default");
  const std::string common = " --systems lps --repetitions 1 --circle-s 6 --jobs 1 --no-figures --out ";
  ASSERT_EQ(run("--profile crazyflie-stock" + common + stock.string()), 0);
  ASSERT_EQ(run(common.substr(1) + plain.string()), 0);
  const nlohmann::json s = results(stock), d = results(plain);
  EXPECT_EQ(s["estimator_profile"], "crazyflie-stock");
  EXPECT_EQ(d["estimator_profile"], "landloc");  // the default
  ASSERT_EQ(s["rows"].size(), 2u);  // 4 and 8 MDs
  for (const auto& row : s["rows"]) EXPECT_EQ(row["estimator_profile"], "crazyflie-stock");
  for (const auto& row : d["rows"]) EXPECT_EQ(row["estimator_profile"], "landloc");
  // Another filter, other figures (the same seeds and channel).
  EXPECT_NE(s["rows"][0]["l_rmse_m"]["mean"], d["rows"][0]["l_rmse_m"]["mean"]);
  fs::remove_all(stock);
  fs::remove_all(plain);
}

TEST(ReproduceProfile, AnUnknownProfileIsRefused) {
  const fs::path dir = scratch("bad");
  EXPECT_EQ(run("--profile kalman --systems lps --repetitions 1 --no-figures --out " + dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
