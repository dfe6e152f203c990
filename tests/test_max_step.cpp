#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/solvers/max_step.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro3_chain_robot;
namespace {
bool climbs(const Pro3Wheel& w, double riser_mm) {
  StairProfile st;
  st.tread_mm = 600;
  st.riser_mm = riser_mm;
  st.steps = 1;
  return simulate_climb(w, st).status == "ok";
}

}  // namespace

TEST(MaxStep, BracketIsTightAndCorrectUnderBothReadings) {
  for (const Robot& r : {io::load_robot("swhegpro3"), pro3_chain_robot()}) {
    const Pro3Wheel w = make_pro3_wheel(*r.pro3, r.pro3->stroke_max_mm);
    MaxStepOptions o;
    o.resolution_mm = 0.5;
    const MaxStepResult m = max_single_step(w, o);
    ASSERT_EQ(m.status, "ok");
    EXPECT_LE(m.first_failing_riser_mm - m.max_riser_mm, 0.5 + 1e-12);
    EXPECT_TRUE(climbs(w, m.max_riser_mm));
    EXPECT_FALSE(climbs(w, m.first_failing_riser_mm));
    EXPECT_FALSE(m.limiting_reason.empty());
    for (double h = 12.5; h < m.max_riser_mm; h += 25) EXPECT_TRUE(climbs(w, h)) << h << " " << w.reading;
  }
}

TEST(MaxStep, ChainReadingLimitLiesBetweenTheWheelsRadiusAndDiameter) {
  // The chain reading's rigid limit is geometric: above the wheel's radius, below its
  // diameter (the bracket itself is checked above under both readings). The pivoted wheel's
  // rigid limit lies below its radius: its arc root meets the nosing first (paper-notes §17).
  const Robot r = pro3_chain_robot();
  const Pro3Wheel w = make_pro3_wheel(*r.pro3, r.pro3->stroke_max_mm);
  MaxStepOptions o;
  o.resolution_mm = 0.5;
  const MaxStepResult m = max_single_step(w, o);
  EXPECT_GT(m.max_riser_mm, w.max_radius_mm);
  EXPECT_LT(m.max_riser_mm, 2 * w.max_radius_mm);
}

TEST(MaxStep, EveryExtensionReachesThePaperStepAndOptionsAreChecked) {
  const Robot r = pro3_chain_robot();
  MaxStepOptions o;
  o.resolution_mm = 1.0;
  for (double x : {10.0, 30.0, 50.0}) {
    const auto m = max_single_step(make_pro3_wheel(*r.pro3, x), o);
    EXPECT_EQ(m.status, "ok") << x;
    EXPECT_GT(m.max_riser_mm, 200.0) << x;
  }
  EXPECT_THROW(max_single_step(make_pro3_wheel(*r.pro3, 50.0), MaxStepOptions{600, 0, 10, 0.1}),
               std::invalid_argument);
}
