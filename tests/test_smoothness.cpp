#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

namespace {
// Pitch oscillating about the stair slope: J = pitch, D_bar = 0, DeltaJ_bar = 2 A.
std::vector<AttitudeSample> climbing(std::size_t n, std::size_t period, double slope, double amp) {
  std::vector<AttitudeSample> s(n);
  for (std::size_t i = 0; i < n; ++i)
    s[i].pitch_rad = slope + amp * std::sin(2 * kPi * static_cast<double>(i) / static_cast<double>(period) + 0.3);
  return s;
}
}  // namespace

TEST(Smoothness, CostJHandValues) {
  EXPECT_DOUBLE_EQ(cost_J(3.0, 4.0, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(cost_J(0.0, -0.2, 0.0), 0.2);
}

TEST(Smoothness, DeviationAndGapOfASyntheticClimb) {
  const double slope = deg_to_rad(26.57), amp = deg_to_rad(3.0);
  auto s = climbing(500, 50, slope, amp);
  auto J = cost_series_rad(s, YawReference::Ignore);
  EXPECT_NEAR(mean_deviation_rad(J, slope), 0.0, 1e-12);
  auto g = mean_cycle_gap(J, 50);
  EXPECT_EQ(g.cycles, 10u);
  EXPECT_NEAR(g.mean_gap_rad, 2 * amp, 2 * amp * 0.01);  // 50 samples per cycle resolve the peaks to 1 %
  auto p = estimate_period_samples(J, 5, 250);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, 50u);
  EXPECT_EQ(mean_cycle_gap(J, 600).cycles, 0u);  // no whole cycle
}

TEST(Smoothness, YawHeadingIsReferencedAndUnwrapped) {
  std::vector<AttitudeSample> s(100);
  for (std::size_t i = 0; i < s.size(); ++i) s[i].yaw_rad = std::remainder(3.1 + 0.001 * static_cast<double>(i), 2 * kPi);
  // A slow, steady turn across +-pi: with the linear trend removed J is ~0.
  for (double j : cost_series_rad(s, YawReference::LinearTrend)) EXPECT_NEAR(j, 0.0, 1e-9);
  // Against the mean heading, J is the distance from the middle of the turn: at most 0.05 rad.
  auto J = cost_series_rad(s, YawReference::Mean);
  EXPECT_NEAR(*std::max_element(J.begin(), J.end()), 0.0495, 1e-9);
}

TEST(Smoothness, ConstantSeriesHasNoPeriod) {
  EXPECT_FALSE(estimate_period_samples(std::vector<double>(100, 1.0), 2, 50).has_value());
}

TEST(AttitudeLog, ErrorsNameLineAndColumn) {
  auto path = (std::filesystem::temp_directory_path() / "wheelleg_bad_log.csv").string();
  { std::ofstream(path) << "cost,yaw,pitch,roll\n0,0,0,0\n0,0,abc,0\n"; }
  try {
    io::read_attitude_log(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: column 'pitch': expected a finite number, got \"abc\""), std::string::npos) << e.what();
  }
  { std::ofstream(path) << "yaw,roll\n0,0\n"; }
  EXPECT_THROW(io::read_attitude_log(path), InputError);
  std::filesystem::remove(path);
}

// The real SWheg logs stay in ../shared; a fresh clone without them skips.
// The name carries the skip reason: ctest prints only the name and "***Skipped".
TEST(AttitudeLog, RealSwhegLogs_SkippedWhenSharedSwhegLogsFolderIsAbsent) {
  const std::string dir = std::string(WHEELLEG_SHARED_DIR) + "/data/swheg-logs";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent (fresh clone): skipping the real-log checks";
  const std::pair<const char*, std::size_t> files[] = {
      {"HexapodStair.csv", 1617}, {"HexapodWalk.csv", 659}, {"QuadrupedTrot.csv", 3595}, {"sim-SWhegTripod.csv", 120}};
  for (const auto& [name, rows] : files) {
    auto log = io::read_attitude_log(dir + "/" + name);
    EXPECT_EQ(log.samples.size(), rows) << name;
    ASSERT_EQ(log.logged_cost.size(), rows);
    // The README's cost definition, 1000 (pitch^2 + roll^2), holds on every row.
    for (std::size_t i = 0; i < rows; ++i) {
      const auto& s = log.samples[i];
      EXPECT_NEAR(log.logged_cost[i], 1000 * (s.pitch_rad * s.pitch_rad + s.roll_rad * s.roll_rad), 1e-12) << name << ":" << i;
    }
  }
  // Legged walking is periodic: an autocorrelation period is found and many cycles fit.
  auto walk = io::read_attitude_log(dir + "/HexapodWalk.csv");
  std::vector<AttitudeSample> w(walk.samples.begin(), walk.samples.begin() + 600);
  auto J = cost_series_rad(w, YawReference::Mean);
  auto p = estimate_period_samples(J, 5, 300);
  ASSERT_TRUE(p.has_value());
  EXPECT_GE(mean_cycle_gap(J, *p).cycles, 3u);
}
