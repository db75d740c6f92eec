// SPDX-License-Identifier: MIT
// `landloc replay` as a new user runs it: an anchors CSV lacking ids the log ranges to is refused
// with the ids named (exit 2), or with --drop-unknown-anchors replayed without them, the cost in
// summary.json; an intact run's summary.json carries the per-anchor status and the mocap biases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/eval/replay_cli.hpp"

namespace landloc {
namespace {

namespace fs = std::filesystem;
const std::string& kUtil = test::kUtilLogs;

using test::slurp;
using test::run_replay;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("landloc_replay_cli_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(ReplayCliAnchors, MissingAnchorIdsAreNamedOrDroppedWithTheirCost) {
  TempDir dir;
  const fs::path only0 = dir.path / "only0.csv", err = dir.path / "stderr.txt";
  std::ofstream(only0) << "id,x,y,z\n0,-3.0401,-4.0299,0.2086\n";  // anchor 0 of anchors_0607.csv only
  const std::string log = "'" + kUtil + "/twr-static-0607-log00/log00' --anchors '" + only0.string() + "'";
  EXPECT_EQ(run_replay(log + " --out '" + (dir.path / "refused").string() + "'", err), 2);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("anchor ids 1, 3, 4, 6, 7"), std::string::npos) << message;  // log00 ranges to 0,1,3,4,6,7
  EXPECT_NE(message.find("--drop-unknown-anchors"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir.path / "refused" / "summary.json"));

  const fs::path out = dir.path / "dropped";
  ASSERT_EQ(run_replay(log + " --drop-unknown-anchors --out '" + out.string() + "'", err), 0) << slurp(err);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["unknown_anchors"]["ids"], nlohmann::json({1, 3, 4, 6, 7}));
  const size_t dropped = j["unknown_anchors"]["measurements_dropped"].get<size_t>();
  const size_t kept = j["fused"]["range"].get<size_t>() + j["rejected"]["range"].get<size_t>();
  EXPECT_GT(dropped, 4 * kept);  // five of the six anchors' ranges, round robin
  EXPECT_EQ(j["per_anchor"].size(), 1u);  // only anchor 0 was replayed
}

TEST(ReplayCliAnchors, SummaryCarriesThePerAnchorStatusAndTheMocapBiases) {
  TempDir dir;
  const fs::path out = dir.path / "out", err = dir.path / "stderr.txt";
  ASSERT_EQ(run_replay("'" + kUtil + "/twr-static-0607-log00/log00' --anchors '" + kUtil + "/surveys/anchors_0607.csv' --range-bias --out '" +
                    out.string() + "'",
                err),
            0)
      << slurp(err);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(j["per_anchor"].size(), 6u);  // 0, 1, 3, 4, 6, 7 (2 and 5 never answer: data/README §2)
  size_t fused = 0;
  for (const auto& [id, a] : j["per_anchor"].items()) {
    fused += a["fused"].get<size_t>();
    EXPECT_GT(a["innovation_rms_m"].get<double>(), 0.0) << id;
    EXPECT_LE(a["fused_innovation_rms_m"].get<double>(), a["innovation_rms_m"].get<double>() + 1e-6) << id;
    // The mocap median residual of the logged TWR (data/README §7: −0.24 … −0.39 m) and the
    // estimate of the same quantity (TWR offset + state) within 0.12 m of it.
    const double mocap = a["mocap_bias_m"].get<double>(), est = a["estimated_bias_m"].get<double>();
    EXPECT_LT(mocap, -0.2) << id;
    EXPECT_GT(mocap, -0.45) << id;
    EXPECT_NEAR(est, mocap, 0.12) << id;
  }
  EXPECT_EQ(fused, j["fused"]["range"].get<size_t>());
  EXPECT_EQ(j["features"]["tof_from_tag"], true);
  EXPECT_NEAR(j["features"]["twr_offset_m"].get<double>(), -0.26, 1e-6);
}

}  // namespace
}  // namespace landloc
