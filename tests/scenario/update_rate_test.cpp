// SPDX-License-Identifier: MIT
// What the mission-drones' update rate costs (README "Where the paper is not reproduced"; `landloc
// rates` gives the full table). Whole ideal-landing missions with 4 and 16 MDs (ranging rate per
// anchor 21 Hz vs 5 Hz): with the calibrated channel the rate costs next to nothing, because the
// range error the EKF cannot average is the slow in-flight part, whatever the rate; with a white
// error six times the measured one, a lower rate does cost.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "apps/landloc/experiment.hpp"
#include "sim/mission.hpp"

namespace landloc {
namespace {

double mean_l_rmse(int mds, double white_scale) {
  double sum = 0.0;
  constexpr int kSeeds = 3;
  for (int s = 1; s <= kSeeds; ++s) {
    sim::MissionConfig c;
    c.system = sim::System::IdealLanding;
    c.mission_drones = mds;
    c.seed = static_cast<uint64_t>(s);
    c.circle_duration_s = 20.0;
    c.channel.rx_noise_sigma_m *= white_scale;
    std::string error;
    const auto m = app::measure(sim::run_mission(c), &error);
    EXPECT_TRUE(m) << error;
    if (m) sum += m->l_rmse_m;
  }
  return sum / kSeeds;
}

TEST(UpdateRate, QuarteringTheRateCostsLittleWithTheCalibratedChannel) {
  const double l4 = mean_l_rmse(4, 1.0), l16 = mean_l_rmse(16, 1.0);
  ::testing::Test::RecordProperty("ratio_16_to_4", std::to_string(l16 / l4));
  EXPECT_LT(l16 / l4, 1.12);  // `landloc rates`, 6 seeds: 1.00 (8 MDs: 0.99); the paper's 4 → 8: 1.21–1.31
  EXPECT_LT(l4, 0.14);
}

TEST(UpdateRate, ItCostsWhenTheRangeErrorIsMostlyWhite) {
  const double l4 = mean_l_rmse(4, 6.0), l16 = mean_l_rmse(16, 6.0);
  ::testing::Test::RecordProperty("ratio_16_to_4", std::to_string(l16 / l4));
  EXPECT_GT(l16 / l4, 1.12);  // `landloc rates`, 6 seeds: 1.27
}

TEST(UpdateRate, TheCliRejectsImpossibleRepetitionsAndWritesNothing) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("landloc_rates_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(LANDLOC_CLI) + " rates --repetitions 0 --out '" + out.string() + "' 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace landloc
