// SPDX-License-Identifier: MIT
// `landloc view`'s input side: a run or replay output is read whole and exactly, and every kind
// of broken output directory is an error naming the file (and line) — through the library and
// through the CLI (exit 2, nothing written).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "apps/landloc/view/view_inputs.hpp"
#include "apps/landloc/view/view_page.hpp"

namespace fs = std::filesystem;
using landloc::app::view::read_inputs;

namespace {

const char* kHeader = "t,truth_x,truth_y,truth_z,est_x,est_y,est_z,sp_x,sp_y,sp_z\n";
const char* kRangesHeader = "t,md,anchor,range_m,anchor_x,anchor_y,anchor_z,md_truth_x,md_truth_y,md_truth_z\n";

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landloc_view_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A two-MD run output in the format of apps/landloc/experiment.cpp; anchor 5 is known only from
// ranges.csv, as LPS anchors would be.
fs::path make_run(const std::string& name) {
  const fs::path d = fresh_dir(name);
  write(d / "summary.json", R"({"system": "automatic-landing", "mission_drones": 2, "round_period_s": 0.048,
    "evaluation_window_s": [0.01, 0.03], "l_rmse_m": 0.1,
    "anchors": [{"announced": [1.0, 2.0, 0.01], "landed": [1.1, 2.05, 0.0], "target": [1.0, 2.0, 0.0], "failed": false}],
    "mission_drones_detail": [{"joined_late": false, "evaluation_window_s": [0.01, 0.03]},
                              {"joined_late": true, "evaluation_window_s": [0.02, 0.03]}]})");
  write(d / "md0.csv", std::string(kHeader) +
                           "0.010000,1.500000,0.000000,0.032000,1.400000,0.100000,0.031000,1.5,0,0.8\n"
                           "0.020000,1.510000,0.010000,0.132000,1.410000,0.110000,0.130000,1.5,0,0.8\n"
                           "0.030000,1.520000,0.020000,0.232000,1.420000,0.120000,0.230000,1.5,0,0.8\n");
  write(d / "md1.csv", std::string(kHeader) +
                           "0.020000,-1.000000,0.000000,0.032000,-1.0,0.0,0.03,-1,0,0.8\n"
                           "0.030000,-1.000000,0.000000,0.132000,nan,nan,nan,-1,0,0.8\n");
  write(d / "ranges.csv", std::string(kRangesHeader) +
                              "0.015000,0,0,2.100000,1.000000,2.000000,0.010000,1.500000,0.000000,0.000000\n"
                              "0.025000,1,5,3.000000,-2.000000,-2.000000,2.130000,-1.000000,0.000000,0.000000\n");
  return d;
}

fs::path make_replay(const std::string& name) {
  const fs::path d = fresh_dir(name);
  write(d / "summary.json", R"({"log": "/data/log00", "mode": "twr", "rmse_m": {"3d": 0.2, "xy": 0.17, "z": 0.1},
    "anchors_m": {"0": [0.0, 0.0, 0.1], "7": [3.0, 0.0, 2.0]}})");
  write(d / "replay.csv", std::string(kHeader) +
                              "0.000000,1.0,2.0,0.5,1.1,2.1,0.6,,,\n"
                              "0.010000,,,,1.2,2.2,0.7,,,\n");
  return d;
}

std::string run_cli(const fs::path& dir, int* exit_code) {
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string cmd = std::string(LANDLOC_CLI) + " view '" + dir.string() + "' >/dev/null 2>'" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  *exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return read(err);
}

TEST(ViewInputs, ARunIsReadWholeAndExactly) {
  const fs::path d = make_run("run");
  std::string error;
  const auto in = read_inputs(d.string(), &error);
  ASSERT_TRUE(in) << error;
  EXPECT_EQ(in->kind, "run");
  EXPECT_EQ(in->drones, 2u);
  EXPECT_EQ(in->anchors, 2u);  // AD0 from summary.json, anchor 5 from ranges.csv
  EXPECT_EQ(in->samples, 5u);
  EXPECT_EQ(in->ranges, 2u);
  EXPECT_DOUBLE_EQ(in->t_begin_s, 0.01);
  EXPECT_DOUBLE_EQ(in->t_end_s, 0.03);
  EXPECT_EQ(in->description, "automatic-landing, 2 MDs");
  const auto j = nlohmann::json::parse(in->data_json);
  ASSERT_EQ(j["drones"].size(), 2u);
  EXPECT_EQ(j["drones"][0]["name"], "MD0");
  EXPECT_EQ(j["drones"][0]["t"], nlohmann::json({0.01, 0.02, 0.03}));
  EXPECT_EQ(j["drones"][0]["truth"].size(), 9u);
  EXPECT_EQ(j["drones"][0]["truth"][4].get<double>(), 0.01);  // every sample, every digit: no decimation in the file
  EXPECT_EQ(j["drones"][0]["setpoint"][2].get<double>(), 0.8);
  EXPECT_TRUE(j["drones"][1]["joined_late"].get<bool>());
  EXPECT_TRUE(j["drones"][1]["estimate"][3].is_null());  // a diverged (NaN) estimate
  EXPECT_EQ(j["summary"]["l_rmse_m"].get<double>(), 0.1);
  ASSERT_EQ(j["anchors"].size(), 2u);
  EXPECT_EQ(j["anchors"][0]["landed"], nlohmann::json({1.1, 2.05, 0.0}));
  EXPECT_EQ(j["anchors"][1]["id"], 5);
  EXPECT_TRUE(j["anchors"][1]["landed"].is_null());
  EXPECT_EQ(j["anchors"][1]["announced"], nlohmann::json({-2.0, -2.0, 2.13}));
  EXPECT_EQ(j["ranges"]["md"], nlohmann::json({0, 1}));
  EXPECT_EQ(j["ranges"]["md_pos"].size(), 6u);
}

TEST(ViewInputs, AReplayHasOneDroneNoSetpointAndItsAnchors) {
  const fs::path d = make_replay("replay");
  std::string error;
  const auto in = read_inputs(d.string(), &error);
  ASSERT_TRUE(in) << error;
  EXPECT_EQ(in->kind, "replay");
  EXPECT_EQ(in->drones, 1u);
  EXPECT_EQ(in->anchors, 2u);
  EXPECT_EQ(in->description, "replay of log00 (twr)");
  const auto j = nlohmann::json::parse(in->data_json);
  EXPECT_TRUE(j["drones"][0]["setpoint"].is_null());
  EXPECT_TRUE(j["drones"][0]["truth"][3].is_null());  // no mocap at that sample
  EXPECT_TRUE(j["ranges"].is_null());
  EXPECT_EQ(j["anchors"][1]["id"], 7);
}

struct Broken {
  const char* name;
  std::function<fs::path()> make;  // a broken output directory
  const char* error;  // what the message must say
};

void patch(const fs::path& file, const std::string& from, const std::string& to) {
  std::string s = read(file);
  const size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  write(file, s.replace(at, from.size(), to));
}

const Broken kBroken[] = {
    {"not_a_directory", [] { const fs::path d = make_run("file"); return d / "md0.csv"; }, "not a directory"},
    {"empty_directory", [] { return fresh_dir("empty"); }, "neither a `landloc run` output"},
    {"missing_summary", [] { const fs::path d = make_run("s0"); fs::remove(d / "summary.json"); return d; }, "summary.json: missing"},
    {"summary_not_json", [] { const fs::path d = make_run("s1"); write(d / "summary.json", "{\"system\": "); return d; },
     "summary.json: not valid JSON"},
    {"summary_not_an_object", [] { const fs::path d = make_run("s2"); write(d / "summary.json", "[1, 2]"); return d; },
     "summary.json: not a JSON object"},
    {"summary_without_mission_drones", [] { const fs::path d = make_run("s3"); patch(d / "summary.json", "\"mission_drones\": 2", "\"mds\": 2"); return d; },
     "summary.json: mission_drones"},
    {"summary_zero_mission_drones", [] { const fs::path d = make_run("s4"); patch(d / "summary.json", "\"mission_drones\": 2", "\"mission_drones\": 0"); return d; },
     "summary.json: mission_drones"},
    {"summary_anchor_not_a_point", [] { const fs::path d = make_run("s5"); patch(d / "summary.json", "[1.0, 2.0, 0.01]", "[1.0, 2.0]"); return d; },
     "summary.json: anchors[0]"},
    {"summary_anchor_failed_not_bool", [] { const fs::path d = make_run("s6"); patch(d / "summary.json", "\"failed\": false", "\"failed\": 0"); return d; },
     "summary.json: anchors[0]"},
    {"missing_md_csv", [] { const fs::path d = make_run("m0"); fs::remove(d / "md1.csv"); return d; }, "md1.csv: missing"},
    {"md_csv_wrong_header", [] { const fs::path d = make_run("m1"); patch(d / "md0.csv", "est_x", "estx"); return d; },
     "md0.csv:1: header is"},
    {"md_csv_short_row", [] { const fs::path d = make_run("m2"); patch(d / "md0.csv", ",1.5,0,0.8\n0.020000", ",1.5,0\n0.020000"); return d; },
     "md0.csv:2: 9 fields, expected 10"},
    {"md_csv_not_a_number", [] { const fs::path d = make_run("m3"); patch(d / "md0.csv", "1.510000", "1.5x"); return d; },
     "md0.csv:3: truth_x: '1.5x' is not a number"},
    {"md_csv_time_backwards", [] { const fs::path d = make_run("m4"); patch(d / "md0.csv", "0.030000", "0.015000"); return d; },
     "md0.csv:4: t goes back in time"},
    {"md_csv_empty_field", [] { const fs::path d = make_run("m5"); patch(d / "md0.csv", ",1.5,0,0.8\n0.020000", ",,0,0.8\n0.020000"); return d; },
     "md0.csv:2: sp_x is empty"},
    {"md_csv_setpoint_nan", [] { const fs::path d = make_run("m6"); patch(d / "md0.csv", ",1.5,0,0.8\n0.020000", ",nan,0,0.8\n0.020000"); return d; },
     "md0.csv:2: sp_x is not finite"},
    {"md_csv_no_samples", [] { const fs::path d = make_run("m7"); write(d / "md1.csv", kHeader); return d; }, "md1.csv: no samples"},
    {"md_csv_empty_file", [] { const fs::path d = make_run("m8"); write(d / "md1.csv", ""); return d; }, "md1.csv: empty"},
    {"missing_ranges", [] { const fs::path d = make_run("r0"); fs::remove(d / "ranges.csv"); return d; }, "ranges.csv: missing"},
    {"ranges_md_out_of_range", [] { const fs::path d = make_run("r1"); patch(d / "ranges.csv", "0.025000,1,5", "0.025000,7,5"); return d; },
     "ranges.csv:3: md 7"},
    {"ranges_not_finite", [] { const fs::path d = make_run("r2"); patch(d / "ranges.csv", "3.000000", "inf"); return d; },
     "ranges.csv:3: range_m is not finite"},
    {"both_run_and_replay", [] { const fs::path d = make_run("b0"); write(d / "replay.csv", kHeader); return d; }, "holds both"},
    {"replay_without_mode", [] { const fs::path d = make_replay("p0"); patch(d / "summary.json", "\"mode\"", "\"mood\""); return d; },
     "summary.json: mode"},
    {"replay_bad_anchor", [] { const fs::path d = make_replay("p1"); patch(d / "summary.json", "\"7\"", "\"x7\""); return d; },
     "summary.json: anchors_m: 'x7'"},
    {"replay_time_not_finite", [] { const fs::path d = make_replay("p2"); patch(d / "replay.csv", "0.010000,", "nan,"); return d; },
     "replay.csv:3: t is not finite"},
};

// Readable ctest names and failure messages: the case's name, not a byte dump.
void PrintTo(const Broken& b, std::ostream* os) { *os << b.name; }

class BrokenOutput : public testing::TestWithParam<Broken> {};

TEST_P(BrokenOutput, IsAnErrorNamingWhatIsWrongAndTheCliExits2WritingNothing) {
  const fs::path d = GetParam().make();
  std::string error;
  EXPECT_FALSE(read_inputs(d.string(), &error));
  EXPECT_NE(error.find(GetParam().error), std::string::npos) << error;
  if (!landloc::app::view::unavailable_reason().empty()) GTEST_SKIP() << "this build has no viewer bundle: the CLI exits 3";
  int rc = 0;
  const std::string err = run_cli(d, &rc);
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(GetParam().error), std::string::npos) << err;
  std::error_code ec;
  EXPECT_FALSE(fs::exists(d / "view.html", ec));
  EXPECT_FALSE(fs::exists(d / "view.html.tmp", ec));
}

INSTANTIATE_TEST_SUITE_P(ViewInputs, BrokenOutput, testing::ValuesIn(kBroken),
                         [](const testing::TestParamInfo<Broken>& p) { return std::string(p.param.name); });

TEST(ViewPage, InlinesEverythingAndKeepsTheDataFromEndingTheScript) {
  const std::string data = R"({"format":1,"summary":{"log":"</script><!--x"}})";
  const std::string page = landloc::app::view::page_html("a <b> & c", data);
  EXPECT_EQ(page.find("@LANDLOC_"), std::string::npos);  // every marker filled
  EXPECT_NE(page.find("<title>a &lt;b&gt; &amp; c</title>"), std::string::npos);
  EXPECT_EQ(page.find("</script><!--x"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"landloc-data\">";
  const size_t from = page.find(open);
  ASSERT_NE(from, std::string::npos);
  const size_t to = page.find("</script>", from);
  const auto back = nlohmann::json::parse(page.substr(from + open.size(), to - from - open.size()));
  EXPECT_EQ(back, nlohmann::json::parse(data));  // "<\/" and "\u0021" read back as the same JSON
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing loaded from elsewhere
}

TEST(ViewCommand, WritesOneSelfContainedPageWithTheThreeJsBundle) {
  if (!landloc::app::view::unavailable_reason().empty()) {
    GTEST_SKIP() << "NOTICE: this build has no viewer bundle: " << landloc::app::view::unavailable_reason();
  }
  const fs::path d = make_run("cli");
  int rc = 0;
  const std::string err = run_cli(d, &rc);
  ASSERT_EQ(rc, 0) << err;
  const std::string page = read(d / "view.html");
  EXPECT_NE(page.find("Three.js Authors"), std::string::npos);  // three.js (its MIT notice) is inline
  EXPECT_NE(page.find("landlocView"), std::string::npos);         // and the viewer
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  std::string error;
  const auto in = read_inputs(d.string(), &error);
  ASSERT_TRUE(in) << error;
  EXPECT_NE(page.find(in->data_json.substr(0, 200)), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "view.html.tmp"));
}

}  // namespace
