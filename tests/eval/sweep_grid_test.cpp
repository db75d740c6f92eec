// SPDX-License-Identifier: MIT
// The study grid (eval/sweep_grid): cells, stable ids, shards, and errors that name the grid's
// file, line and key as a scenario file's would.
#include "eval/sweep_grid.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace landloc::eval {
namespace {

const char* kGrid =
    "base: {system: ideal-landing, mission_drones: 1, circle: {duration_s: 5}}\n"
    "vary:\n"
    "  channel.packet_loss: [0.0, 0.2]\n"
    "  mission_drones: [1, 2, 4]\n"
    "seeds: [1, 2]\n";

SweepGridResult parse(const std::string& text) { return parse_sweep_grid(text, "g.yaml", "."); }

TEST(SweepGrid, IsTheProductOfTheValuesAndSeedsInGridOrder) {
  const SweepGridResult r = parse(kGrid);
  ASSERT_TRUE(r.ok) << r.error;
  const SweepGrid& g = r.grid;
  ASSERT_EQ(g.cells.size(), 2u * 3u * 2u);
  EXPECT_EQ(g.keys, (std::vector<std::string>{"channel.packet_loss", "mission_drones"}));
  // First key outermost, seeds innermost; every cell is the base with its values set.
  EXPECT_EQ(g.cells[0].values, (std::vector<std::string>{"0", "1"}));
  EXPECT_EQ(g.cells[1].seed, 2u);
  EXPECT_EQ(g.cells[2].values, (std::vector<std::string>{"0", "2"}));
  EXPECT_EQ(g.cells[11].values, (std::vector<std::string>{"0.2", "4"}));
  EXPECT_DOUBLE_EQ(g.cells[11].config.channel.packet_loss, 0.2);
  EXPECT_EQ(g.cells[11].config.mission_drones, 4);
  EXPECT_EQ(g.cells[11].config.seed, 2u);
  EXPECT_DOUBLE_EQ(g.cells[11].config.circle_duration_s, 5.0);
  EXPECT_EQ(g.cells[0].config.system, sim::System::IdealLanding);
  std::set<std::string> ids;
  for (const auto& c : g.cells) ids.insert(c.id);
  EXPECT_EQ(ids.size(), g.cells.size());
}

TEST(SweepGrid, CellIdsDependOnlyOnTheCellsValues) {
  const SweepGridResult a = parse(kGrid);
  // Other spellings of the same values, other values around them, other order of seeds.
  const SweepGridResult b = parse(
      "base: {system: ideal-landing, mission_drones: 1, circle: {duration_s: 5}}\n"
      "vary:\n"
      "  channel.packet_loss: [0.20, 0.5]\n"
      "  mission_drones: [4, 2, 8]\n"
      "seeds: {first: 2, count: 1}\n");
  ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
  EXPECT_EQ(b.grid.cells[0].values, (std::vector<std::string>{"0.2", "4"}));
  EXPECT_EQ(b.grid.cells[0].id, a.grid.cells[11].id);  // packet_loss 0.2, 4 MDs, seed 2
  EXPECT_NE(a.grid.fingerprint, b.grid.fingerprint);
  EXPECT_EQ(parse(kGrid).grid.fingerprint, a.grid.fingerprint);
}

TEST(SweepGrid, CanonicalValues) {
  EXPECT_EQ(canonical_value("0.10"), "0.1");
  EXPECT_EQ(canonical_value("1e-2"), "0.01");
  EXPECT_EQ(canonical_value("4"), "4");
  EXPECT_EQ(canonical_value("4.0"), "4");
  EXPECT_EQ(canonical_value("yes"), "true");
  EXPECT_EQ(canonical_value("lps"), "lps");
}

TEST(SweepGrid, ShardsPartitionTheCells) {
  int i = -1, n = -1;
  std::string e;
  EXPECT_TRUE(parse_shard("0/1", &i, &n, &e));
  EXPECT_TRUE(parse_shard("3/4", &i, &n, &e));
  EXPECT_EQ(i, 3);
  EXPECT_EQ(n, 4);
  for (const char* bad : {"4/4", "-1/2", "1", "1/0", "a/2", "1/2x", "", "/2"}) {
    EXPECT_FALSE(parse_shard(bad, &i, &n, &e)) << bad;
    EXPECT_NE(e.find("--shard"), std::string::npos);
  }
}

struct BadGrid {
  const char* yaml;
  const char* where;  // "file:line" the error must start with
  const char* key;    // must be named
};

void PrintTo(const BadGrid& c, std::ostream* out) { *out << c.where << ", " << c.key << ", of: " << c.yaml; }

class MalformedGrid : public ::testing::TestWithParam<BadGrid> {};

TEST_P(MalformedGrid, IsRejectedNamingFileLineAndKey) {
  const BadGrid& c = GetParam();
  const SweepGridResult r = parse(c.yaml);
  ASSERT_FALSE(r.ok) << c.yaml;
  EXPECT_EQ(r.error.rfind(std::string(c.where) + ": ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find(c.key), std::string::npos) << r.error;
}

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedGrid,
    ::testing::Values(
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary: {channel.packet_loss: [0.1, 1.5]}\n", "g.yaml:3", "channel.packet_loss"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  channel.packet_los: [0.1]\n", "g.yaml:4", "channel.packet_los"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  mission_drones: [2, many]\n", "g.yaml:4", "mission_drones"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  system: [lps, perfect]\n", "g.yaml:4", "system"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  sistem: [lps]\n", "g.yaml:4", "sistem"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  circle.radius_m: 2\n", "g.yaml:4", "vary.circle.radius_m"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  circle.radius_m: []\n", "g.yaml:4", "vary.circle.radius_m"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  tdma.slot_us: [3000, 3000.0]\n", "g.yaml:4", "given twice"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  seed: [1, 2]\n", "g.yaml:4", "vary.seed"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  circle: [{radius_m: 1}]\n  circle.radius_m: [1]\n", "g.yaml:5",
                "overlaps"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvary:\n  system.name: [x]\n", "g.yaml:4", "system.name"},
        BadGrid{"base: {system: lps, mission_drones: 1}\nseeds: [1]\nvary:\n  faults.late_md_join_s: [5]\n", "g.yaml:4",
                "needs mission_drones ≥ 2 (the last one joins late) (in the cell faults.late_md_join_s=5, seed=1)"},
        BadGrid{"base: {system: lps, mision_drones: 2}\nseeds: [1]\n", "g.yaml:1", "mision_drones"},
        BadGrid{"base: {system: lps}\n", "g.yaml:1", "seeds"},
        BadGrid{"seeds: [1]\n", "g.yaml:1", "base"},
        BadGrid{"base: {system: lps}\nseeds: [1, -2]\n", "g.yaml:2", "seeds"},
        BadGrid{"base: {system: lps}\nseeds: [1, 1]\n", "g.yaml:2", "given twice"},
        BadGrid{"base: {system: lps}\nseeds: {first: 1}\n", "g.yaml:2", "seeds.count"},
        BadGrid{"base: {system: lps}\nseeds: {first: 1, count: 2, step: 3}\n", "g.yaml:2", "seeds.step"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nvaries: {}\n", "g.yaml:3", "varies"},
        BadGrid{"base: {system: lps}\nseeds: [1]\nseeds: [2]\n", "g.yaml:3", "given twice"},
        BadGrid{"base: no_such_file.yaml\nseeds: [1]\n", "g.yaml:1", "base"},
        BadGrid{"base: [1, 2\n", "g.yaml:2", "not valid YAML"}),
    [](const ::testing::TestParamInfo<BadGrid>& p) {
      std::string name = p.index < 10 ? "0" : "";  // (not "0" + …: GCC 12 warns falsely, -Wrestrict)
      name += std::to_string(p.index) + '_';
      for (const char* k = p.param.key; *k && name.size() < 40; ++k) name += std::isalnum(static_cast<unsigned char>(*k)) ? *k : '_';
      return name;
    });

TEST(SweepGrid, ABaseFileIsReadBesideTheGridAndItsErrorsNameIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("landloc_sweep_grid_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << "# a base\nsystem: automatic-landing\nmission_drones: 1\n";
  std::ofstream(dir / "grid.yaml") << "base: base.yaml\nvary:\n  channel.nlos_probability: [0, 2]\nseeds: [7]\n";
  std::ofstream(dir / "bad_base.yaml") << "system: automatic-landing\n\ncircle: {radius_m: 99}\n";
  std::ofstream(dir / "grid2.yaml") << "base: bad_base.yaml\nseeds: [7]\n";
  const SweepGridResult r = load_sweep_grid((dir / "grid.yaml").string());
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind((dir / "grid.yaml").string() + ":3: channel.nlos_probability: must be within", 0), 0u) << r.error;
  const SweepGridResult r2 = load_sweep_grid((dir / "grid2.yaml").string());
  ASSERT_FALSE(r2.ok);
  EXPECT_EQ(r2.error.rfind((dir / "bad_base.yaml").string() + ":3: circle.radius_m:", 0), 0u) << r2.error;
  std::ofstream(dir / "grid3.yaml") << "base: base.yaml\nvary: {faults.crystal_ppm_max: [0, 20]}\nseeds: [7]\n";
  const SweepGridResult r3 = load_sweep_grid((dir / "grid3.yaml").string());
  ASSERT_TRUE(r3.ok) << r3.error;  // a section the base does not have is created
  EXPECT_DOUBLE_EQ(r3.grid.cells[1].config.faults.crystal_ppm_max, 20.0);
  EXPECT_EQ(r3.grid.cells[1].config.system, sim::System::AutomaticLanding);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace landloc::eval
