// The climb's steady state as a periodic orbit of its step-to-step map (docs/paper-notes.md
// §19): the orbit's verdict against the simulation's on random A/B/C stairs, the fixed point
// and multiplier against the simulated crossings of the section, the rest pose against the
// simulated poses, and the orbit's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;
using planar::Vec2;

using wheelleg::test_support::pro3_robot;
namespace {
// The simulation's own verdict: until it repeats over two cycles, at most `steps` steps.
ClimbResult simulated(double L, double H, double x, int steps) {
  StairProfile st;
  st.tread_mm = L, st.riser_mm = H, st.steps = steps;
  ClimbOptions o = pro3_climb_options(pro3_robot(), L, H, ContactModel::Friction, std::nullopt, true);
  o.decide_by_orbit = false;
  o.verdict_only = true;
  return simulate_climb(pro3_wheel_for(pro3_robot(), x), st, o);
}
double x_star(double L, double H) {
  static const SpanInverse inv(*pro3_robot().pro3);
  static const ClimbableStroke stroke = climbable_stroke(pro3_robot());
  RodStatus st;
  return std::clamp(inv.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm);
}
}  // namespace

TEST(ClimbOrbit, OrbitVerdictAgreesWithTheSimulationWhereverItSettles) {
  // 2000 stairs drawn uniformly from the A, B and C boxes (a third each), at x* like the rod
  // table; the simulation's cap is 60 steps. Wherever the simulation settles within it, the
  // orbit must say ok: a stable orbit the approach reaches.
  constexpr int kStairs = 2000;
  struct Stair {
    double L, H;
  };
  std::vector<Stair> stairs;
  std::mt19937_64 rng(2121);
  std::uniform_real_distribution<double> ac_tread(240, 300), b_tread(300.5, 450), ab_riser(135, 165), c_riser(80, 134.5);
  for (int i = 0; i < kStairs; ++i) {
    const int box = i % 3;
    stairs.push_back({box == 1 ? b_tread(rng) : ac_tread(rng), box == 2 ? c_riser(rng) : ab_riser(rng)});
  }
  struct Outcome {
    std::string orbit, sim;
  };
  const std::vector<Outcome> out = parallel_map<Outcome>(
      stairs.size(),
      [&](std::size_t i) {
        const double x = x_star(stairs[i].L, stairs[i].H);
        const ClimbResult o = climb_at(pro3_robot(), stairs[i].L, stairs[i].H, x, ContactModel::Friction, std::nullopt,
                                       ClimbDetail::Verdict);
        return Outcome{o.verdict(), simulated(stairs[i].L, stairs[i].H, x, 60).verdict()};
      },
      2);
  int settled = 0, mismatches = 0, agree = 0, orbit_ok_sim_jams = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    agree += out[i].orbit == out[i].sim;
    orbit_ok_sim_jams += out[i].orbit == "ok" && out[i].sim == "cannot_climb";
    if (out[i].sim != "ok") continue;
    ++settled;
    if (out[i].orbit != "ok") {
      ++mismatches;
      ADD_FAILURE() << stairs[i].L << " x " << stairs[i].H << ": the simulation settles, the orbit says " << out[i].orbit;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(settled, kStairs / 5);  // the comparison is not empty
  RecordProperty("settled_in_the_simulation", settled);
  RecordProperty("same_verdict", agree);
  RecordProperty("orbit_ok_where_the_simulation_jams", orbit_ok_sim_jams);
  // The converse direction, where the map decides: a climb the orbit calls ok does not jam in
  // the simulation's 60 steps (the map is checked against the climb before it decides).
  EXPECT_LE(orbit_ok_sim_jams, kStairs / 100);
}

TEST(ClimbOrbit, MapThatDoesNotContinueTheClimbLeavesTheVerdictToTheSimulation) {
  // 290 x 96 fully opened (pivoted reading): the restart from rest at the section does not
  // continue the simulated climb (one pitch after the section the simulation's hub is 371.33 mm
  // along, the map's 262.25 mm): the orbit does not decide, and the verdict is the simulation's.
  // (Under the chain reading the same stair showed it at its x*, paper-notes 19.)
  const double x = climbable_stroke(pro3_robot()).hi_mm;
  const ClimbResult c = climb_at(pro3_robot(), 290, 96, x);
  ASSERT_TRUE(c.orbit.analysed);
  EXPECT_FALSE(c.orbit.decides);
  EXPECT_FALSE(c.orbit.not_deciding.empty());
  EXPECT_EQ(c.verdict(), simulated(290, 96, x, kClimbStepCap).verdict());
  EXPECT_EQ(climb_at(pro3_robot(), 290, 96, x, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).verdict(), c.verdict());
  // Where it decides, it says so.
  EXPECT_TRUE(climb_at(pro3_robot(), 300, 160, 50).orbit.decides);
}

TEST(ClimbOrbit, FixedPointAndMultiplierAreThoseOfTheSimulatedCrossings) {
  // Simulated long enough to settle, the section's crossings converge on the orbit's fixed
  // point at the rate of its multiplier.
  for (auto [L, H, x] : {std::tuple{300.0, 160.0, 50.0}, std::tuple{315.0, 138.0, 50.0}, std::tuple{260.0, 165.0, 50.0}}) {
    const ClimbResult c = climb_at(pro3_robot(), L, H, x);
    ASSERT_TRUE(c.orbit.analysed) << L << " x " << H;
    ASSERT_TRUE(c.orbit.found) << L << " x " << H << ": " << no_steady_state_reason(c);
    StairProfile st;
    st.tread_mm = L, st.riser_mm = H, st.steps = kClimbStepCap;
    ClimbOptions o = pro3_climb_options(pro3_robot(), L, H, ContactModel::Friction, std::nullopt, false);
    const ClimbResult sim = simulate_climb(pro3_wheel_for(pro3_robot(), x), st, o);
    const double pitch = c.wheel.spoke_pitch_rad();
    std::vector<double> s;  // the simulated crossings' states, measured on the section's step
    for (int k = 0; k < 140; ++k) {
      const double phi = c.orbit.phi_section_rad + k * pitch;
      if (phi > sim.phases.back().phi_end_rad) break;
      s.push_back(sim.hub_at(phi).x - (c.orbit.section_step - 1 + k) * L);
    }
    ASSERT_GT(s.size(), 40u);
    EXPECT_NEAR(s.back(), c.orbit.fixed_point_mm, 1e-6) << L << " x " << H;
    // The multiplier: successive distances from the fixed point shrink by it.
    int compared = 0;
    for (std::size_t k = 1; k + 1 < s.size(); ++k) {
      const double d0 = s[k] - c.orbit.fixed_point_mm, d1 = s[k + 1] - c.orbit.fixed_point_mm;
      if (std::fabs(d0) < 1e-2 && std::fabs(d0) > 1e-5) {
        EXPECT_NEAR(d1 / d0, c.orbit.multiplier, 2e-2) << L << " x " << H << " at crossing " << k;
        ++compared;
      }
    }
    if (std::fabs(c.orbit.multiplier) > 0.05) {
      EXPECT_GT(compared, 0) << L << " x " << H;
    }
    // Steps to settle: the first crossing within 1 um, against the multiplier's count.
    int first = -1;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::fabs(s[k] - c.orbit.fixed_point_mm) <= kSteadyTolerance_mm) {
        first = static_cast<int>(k);
        break;
      }
    ASSERT_GE(first, 0);
    EXPECT_NEAR(c.orbit.section_step + first, c.orbit.steps_to_settle, 2) << L << " x " << H;
  }
}

TEST(ClimbOrbit, RestPoseIsTheSimulatedPoseWhileTheWheelIsCarried) {
  // Wherever the simulated wheel sticks on one contact that pushes it up (a pivot or a roll on
  // a tread or a nosing), the lowest hub height without entering the stair is its own.
  for (auto [L, H, x] : {std::tuple{300.0, 160.0, 50.0}, std::tuple{300.0, 120.0, 41.73}, std::tuple{340.0, 150.0, 50.0},
                         std::tuple{320.0, 140.0, 50.0}}) {
    const ClimbResult c = climb_at(pro3_robot(), L, H, x);
    int checked = 0;
    for (const auto& s : c.samples) {
      if (s.motion != MotionKind::Pivot && s.motion != MotionKind::Roll) continue;
      if (s.info.stair_part != StairPart::Tread && s.info.stair_part != StairPart::Nosing) continue;
      if (s.hub.x < 2 * c.wheel.max_radius_mm) continue;  // on the stair proper
      // A tip balanced on a nosing corner (a sliding tip stopped at the tread's end) is let down
      // the riser face by the rest pose (docs/paper-notes.md §19): not a carried pose there.
      if (std::fabs(s.contact.x - L * std::round(s.contact.x / L)) < 1e-6) continue;
      EXPECT_NEAR(climb_rest_height(c.wheel, c.stair, s.hub.x, s.theta_rad), s.hub.y, 1e-6)
          << L << " x " << H << " at phi " << rad_to_deg(s.phi_rad) << " deg, " << s.info.kind();
      ++checked;
    }
    EXPECT_GT(checked, 50) << L << " x " << H;
  }
}

TEST(ClimbOrbit, VerdictIsTheSameAtEveryDetailAndDeterministic) {
  for (auto [L, H, x] : {std::tuple{300.0, 160.0, 50.0}, std::tuple{300.0, 120.0, 41.73}, std::tuple{340.0, 165.0, 50.0},
                         std::tuple{300.0, 80.0, 31.88}, std::tuple{350.0, 140.0, 50.0}}) {
    const ClimbResult v = climb_at(pro3_robot(), L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict);
    const ClimbResult s = climb_at(pro3_robot(), L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Steady);
    const ClimbResult f = climb_at(pro3_robot(), L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Full);
    EXPECT_EQ(v.verdict(), s.verdict()) << L << " x " << H;
    EXPECT_EQ(s.verdict(), f.verdict()) << L << " x " << H;
    EXPECT_EQ(s.orbit.fixed_point_mm, f.orbit.fixed_point_mm);
    const ClimbResult again = climb_at(pro3_robot(), L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Steady);
    EXPECT_EQ(again.orbit.fixed_point_mm, s.orbit.fixed_point_mm);
    EXPECT_EQ(again.orbit.multiplier, s.orbit.multiplier);
    EXPECT_EQ(again.riser_clearance_mm, s.riser_clearance_mm);
  }
}

TEST(ClimbOrbit, OrbitJsonCarriesTheIssuesKeys) {
  const ClimbResult c = climb_at(pro3_robot(), 300, 160, 50);
  const nlohmann::json j = climb_summary_json(c).at("periodic_orbit");
  for (const char* k : {"found", "stable", "multiplier", "fixed_point", "steps_to_settle", "method"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j.at("found").get<bool>());
  EXPECT_NEAR(j.at("multiplier").get<double>(), c.orbit.multiplier, 0);
  EXPECT_LT(std::fabs(c.orbit.multiplier), 1.0);
  // A climb that drifts has no fixed point to report: nulls, and the drift per step.
  const ClimbResult d = climb_at(pro3_robot(), 340, 165, 50);
  const nlohmann::json jd = climb_summary_json(d);
  if (d.orbit.analysed && !d.orbit.found) {
    EXPECT_FALSE(jd.at("periodic_orbit").at("found").get<bool>());
    EXPECT_TRUE(jd.at("periodic_orbit").at("steps_to_settle").is_null());
  }
}
