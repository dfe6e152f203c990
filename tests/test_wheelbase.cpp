// Wheelbase identification: sweep vs NLopt, the paper's claims, metric properties.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/wheelbase.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/study.hpp"

using namespace wheelleg;

namespace {
struct Fixture {
  Pro3Wheel wheel;
  ClimbResult climb;
  Fixture() {
    const Robot r = io::load_robot("swhegpro3");
    wheel = make_pro3_wheel(*r.pro3, r.pro3->stroke_max_mm);
    StairProfile st;
    st.tread_mm = 300;
    st.riser_mm = 160;
    st.steps = kClimbStepCap;
    climb = simulate_climb(wheel, st, pro3_climb_options(r, st.tread_mm, st.riser_mm));
  }
};
const Fixture& fx() {
  static const Fixture f;
  return f;
}
}  // namespace

TEST(Wheelbase, SweepMinimumAndNloptOptimumAgree) {
  ASSERT_TRUE(fx().climb.steady);
  const PeriodicTrajectory t(fx().climb);
  const WheelbaseStudy s = solve_wheelbase(t, fx().wheel);
  ASSERT_GE(s.sweep.size(), 50u);
  EXPECT_NEAR(s.lo_mm, 2 * fx().wheel.max_radius_mm, 1e-9);
  EXPECT_TRUE(s.solver.converged) << s.solver.status;
  EXPECT_EQ(s.solver.status, "XTOL_REACHED");
  EXPECT_GT(s.solver.evaluations, 0);
  EXPECT_NEAR(s.optimum.wheelbase_mm, s.sweep_best.wheelbase_mm, s.step_mm);
  EXPECT_LE(s.optimum.rmse_mm, s.sweep_best.rmse_mm + 1e-12);
  // The refined optimum is a local minimum at sub-step resolution.
  EXPECT_LE(s.optimum.rmse_mm, evaluate_wheelbase(t, s.optimum.wheelbase_mm - 0.05).rmse_mm);
  EXPECT_LE(s.optimum.rmse_mm, evaluate_wheelbase(t, s.optimum.wheelbase_mm + 0.05).rmse_mm);
}

TEST(Wheelbase, MetricIsPeriodicAndSamplingConverged) {
  const PeriodicTrajectory t(fx().climb);
  const double a = evaluate_wheelbase(t, 510, 360).rmse_mm;
  const double b = evaluate_wheelbase(t, 510, 1440).rmse_mm;
  EXPECT_NEAR(a, b, 0.01 * b);
  // The periodic extension is exact: hub(phi + 120 deg) = hub(phi) + (L, H).
  for (double phi = 0; phi < 10; phi += 0.37) {
    const planar::Vec2 d = t.hub(phi + t.period_rad()) - t.hub(phi);
    EXPECT_NEAR(d.x, 300, 1e-9);
    EXPECT_NEAR(d.y, 160, 1e-9);
  }
  // The rear hub is exactly W behind the front hub.
  std::vector<BodySample> ser;
  evaluate_wheelbase(t, 510, 60, &ser);
  for (const auto& s : ser) {
    EXPECT_NEAR(planar::norm(s.front_hub - s.rear_hub), 510, 1e-6);
    EXPECT_LT(s.rear_phi_rad, s.front_phi_rad);
  }
}

TEST(Wheelbase, RejectsBadRanges) {
  const PeriodicTrajectory t(fx().climb);
  WheelbaseSweepOptions o;
  o.min_mm = 600;
  o.max_mm = 500;
  EXPECT_THROW(solve_wheelbase(t, fx().wheel, o), std::invalid_argument);
  o.max_mm = 600;
  EXPECT_THROW(solve_wheelbase(t, fx().wheel, o), std::invalid_argument);  // empty
  o.max_mm = 700;
  o.step_mm = 0;
  EXPECT_THROW(solve_wheelbase(t, fx().wheel, o), std::invalid_argument);
  o.step_mm = 1;
  o.min_mm = 100;  // wheels would interfere
  EXPECT_THROW(solve_wheelbase(t, fx().wheel, o), std::invalid_argument);
  EXPECT_THROW(evaluate_wheelbase(t, -1), std::invalid_argument);
}

TEST(Wheelbase, PaperClaimsFromTheProblemFile) {
  const StudyOutput out = run_problem_file("swhegpro3_wheelbase", "");
  ASSERT_EQ(out.result.at("status"), "ok");
  int found = 0;
  for (const auto& c : out.claims) {
    if (c.id == "wheelbase.optimum.300x160" || c.id == "wheelbase.worse.460" ||
        c.id == "wheelbase.worse.560") {
      ++found;
      EXPECT_TRUE(c.pass) << c.id << ": " << c.computed_value.dump();
    }
  }
  EXPECT_EQ(found, 3);
  const double w = out.result.at("optimum").at("wheelbase_mm").get<double>();
  EXPECT_NEAR(w, 510.0, 5.0);
  // The phase-difference time series covers one cycle.
  EXPECT_EQ(out.result.at("phase_difference").at("series").size(), 120u);
  EXPECT_GE(out.result.at("spoke_riser_check").size(), 5u);
}

TEST(Wheelbase, TwoWheelsOnTheActualClimb) {
  const auto rows = climb_two_wheel(fx().climb, 510);
  ASSERT_EQ(rows.size(), fx().climb.samples.size());
  EXPECT_FALSE(rows.front().has_value());
  std::size_t n = 0;
  for (const auto& r : rows) {
    if (!r) continue;
    ++n;
    EXPECT_NEAR(planar::norm(r->front_hub - r->rear_hub), 510, 1e-6);
  }
  EXPECT_GT(n, rows.size() / 2);
}
