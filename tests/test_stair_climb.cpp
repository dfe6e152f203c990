// No-slip stair climb of the SWhegPro3 wheel: no penetration, exact contacts, periodicity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

namespace {
// The chain-triangle reading (centre_line) the rigid-model findings of docs/paper-notes.md
// §10 were made with; the general properties (no penetration, exact contacts, closed forms
// against the root search) are checked under the pivoted reading (§17) too.
const Pro3Linkage& linkage() { return *wheelleg::test_support::pro3_chain_robot().pro3; }
const Pro3Linkage& pivoted() { return *wheelleg::test_support::pro3_robot().pro3; }
// The rigid (paper's no-slip) model with the settings these tests were written for.
ClimbOptions rigid_options() {
  ClimbOptions o;
  o.steady_tol_mm = 1e-6;
  return o;
}
ClimbResult climb_rigid(double L, double H, int steps = 48, double ext = -1, const Pro3Linkage& k = linkage()) {
  const Pro3Wheel w = make_pro3_wheel(k, ext < 0 ? k.stroke_max_mm : ext);
  StairProfile st;
  st.tread_mm = L;
  st.riser_mm = H;
  st.steps = steps;
  return simulate_climb(w, st, rigid_options());
}

// Deepest penetration of the wheel into the stair solid at one pose, mm (<= 0: none).
double penetration_mm(const ClimbResult& c, const ClimbSample& s) {
  const WorldWheel ww = wheel_in_world(c.wheel, s.hub, s.theta_rad);
  double worst = -1e300;
  auto check = [&](planar::Vec2 p) {
    // Solid below the surface; at a riser face take the lower side.
    const double h = std::min(stair_height_mm(c.stair, p.x - 1e-7), stair_height_mm(c.stair, p.x + 1e-7));
    const bool on_stair = p.x >= -c.stair.approach_mm && p.x <= (c.stair.steps - 1) * c.stair.tread_mm + c.stair.landing_mm;
    if (on_stair) worst = std::max(worst, h - p.y);
  };
  for (const auto& a : ww.arcs)
    for (int i = 0; i <= 200; ++i) check(a.point_at(a.start_rad + a.sweep_rad * i / 200.0));
  for (const auto& l : ww.links)
    for (int i = 0; i <= 50; ++i) check(l.a + (i / 50.0) * (l.b - l.a));
  return worst;
}
}  // namespace

TEST(StairClimb, TypicalStairIsClimbedAndSettles) {
  const ClimbResult c = climb_rigid(300, 160);
  ASSERT_EQ(c.status, "ok") << c.reason;
  EXPECT_TRUE(c.steady);
  EXPECT_GT(c.samples.size(), 1000u);
  EXPECT_FALSE(c.riser_hit);
  EXPECT_GT(c.riser_clearance_mm, 0.0);
}

TEST(StairClimb, NoPenetrationAtEveryOutputStep) {
  struct Case { double L, H, ext; const Pro3Linkage* k; };
  for (const Case& k : {Case{300, 160, -1, &linkage()}, Case{260, 165, -1, &linkage()}, Case{340, 165, -1, &linkage()},
                        Case{300, 120, -1, &linkage()}, Case{200, 200, 30, &linkage()}, Case{1000, 50, 10, &linkage()},
                        Case{300, 160, -1, &pivoted()}, Case{260, 165, -1, &pivoted()}, Case{340, 165, -1, &pivoted()},
                        Case{300, 120, 41.73, &pivoted()}, Case{200, 200, 30, &pivoted()}, Case{1000, 50, 10, &pivoted()},
                        Case{300, 80, 0, &pivoted()}}) {
    const ClimbResult c = climb_rigid(k.L, k.H, 12, k.ext, *k.k);
    ASSERT_FALSE(c.samples.empty());
    double worst = -1e300, off_wheel = 0, off_stair = 0;
    for (const auto& s : c.samples) {
      worst = std::max(worst, penetration_mm(c, s));
      // ... and it never floats: the contact point lies on the wheel and on the stair.
      const WorldWheel ww = wheel_in_world(c.wheel, s.hub, s.theta_rad);
      double d = 1e300;
      for (const auto& a : ww.arcs) d = std::min(d, planar::distance(s.contact, a));
      for (const auto& l : ww.links) d = std::min(d, planar::distance(s.contact, l));
      if (planar::norm(s.contact - s.hub) < 1e-9) d = 0;  // the hub itself (chain reading: a vertex)
      off_wheel = std::max(off_wheel, d);
      const double h = s.info.step * c.stair.riser_mm;  // tread, landing or nosing height
      off_stair = std::max(off_stair, std::fabs(s.contact.y - h));
    }
    EXPECT_LE(worst, 1e-6) << k.L << " x " << k.H << " at " << k.ext;
    EXPECT_LE(off_wheel, 1e-6) << k.L << " x " << k.H << " at " << k.ext;
    EXPECT_LE(off_stair, 1e-6) << k.L << " x " << k.H << " at " << k.ext;
  }
}

TEST(StairClimb, ContactsLieExactlyOnTheStair) {
  for (const Pro3Linkage* k : {&linkage(), &pivoted()}) {
  const ClimbResult c = climb_rigid(300, 160, 16, -1, *k);
  for (const auto& p : c.phases) {
    if (p.contact.rolling) {
      // The rolling arc's centre is its radius above its tread (step s is at height s H):
      // r2 for a spoke arc, r1 for the hub plate.
      const double h = p.contact.step * c.stair.riser_mm;
      EXPECT_NEAR(p.roll_centre_start.y - h, p.roll_radius_mm, 1e-6);
      EXPECT_EQ(p.roll_radius_mm, p.contact.wheel_part == WheelPart::Hub ? k->r1_mm : c.wheel.r2_mm);
      EXPECT_GE(p.roll_centre_start.x, (p.contact.step - 1) * c.stair.tread_mm - 1e-6);
    } else if (p.contact.stair_part == StairPart::Nosing) {
      EXPECT_NEAR(std::remainder(p.pivot.x, c.stair.tread_mm), 0.0, 1e-9);
      EXPECT_NEAR(std::remainder(p.pivot.y, c.stair.riser_mm), 0.0, 1e-9);
    } else {
      EXPECT_NEAR(p.pivot.y, p.contact.step * c.stair.riser_mm, 1e-6);
    }
  }
  }
}

TEST(StairClimb, PeriodicAdvancePerThirdOfARevolution) {
  const ClimbResult c = climb_rigid(300, 160);
  ASSERT_TRUE(c.steady);
  const double third = 2 * kPi / 3;
  ASSERT_GE(c.steady_phi_end_rad - c.steady_phi_start_rad, 2 * third);
  for (double phi = c.steady_phi_start_rad; phi + third <= c.steady_phi_end_rad; phi += 0.01) {
    const planar::Vec2 d = c.hub_at(phi + third) - c.hub_at(phi);
    EXPECT_NEAR(d.x, 300.0, 1e-5) << rad_to_deg(phi);
    EXPECT_NEAR(d.y, 160.0, 1e-5) << rad_to_deg(phi);
  }
  // The same contact sequence repeats each third: count events in two consecutive cycles.
  auto events = [&](double a, double b) {
    int n = 0;
    for (const auto& p : c.phases) n += (p.phi_start_rad >= a && p.phi_start_rad < b) ? 1 : 0;
    return n;
  };
  const double a = c.steady_phi_start_rad;
  EXPECT_EQ(events(a, a + third), events(a + third, a + 2 * third));
}

TEST(StairClimb, TooLowAndTooLongStairsCannotBeClimbedFullyOpened) {
  // C1 (300 x 120): the paper needs a shorter rod for C-type stairs.
  const ClimbResult c1 = climb_rigid(300, 120, 16);
  EXPECT_EQ(c1.status, "cannot_climb");
  EXPECT_NE(c1.reason.find("riser face"), std::string::npos) << c1.reason;
  EXPECT_TRUE(c1.riser_hit);
  // A riser far above what any spoke reaches.
  const ClimbResult tall = climb_rigid(300, 450, 4);
  EXPECT_EQ(tall.status, "cannot_climb");
  EXPECT_FALSE(tall.reason.empty());
}

TEST(StairClimb, Deterministic) {
  const ClimbResult a = climb_rigid(300, 160, 12), b = climb_rigid(300, 160, 12);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].hub.x, b.samples[i].hub.x);
    EXPECT_EQ(a.samples[i].hub.y, b.samples[i].hub.y);
  }
}

TEST(StairClimb, RejectsBadStairs) {
  const Pro3Wheel w = make_pro3_wheel(linkage(), linkage().stroke_max_mm);
  StairProfile st;
  st.tread_mm = std::nan("");
  EXPECT_THROW(simulate_climb(w, st), std::invalid_argument);
  st.tread_mm = 300;
  st.riser_mm = -1;
  EXPECT_THROW(simulate_climb(w, st), std::invalid_argument);
  st.riser_mm = 160;
  st.steps = 0;
  EXPECT_THROW(simulate_climb(w, st), std::invalid_argument);
}

TEST(StairClimb, ClosedFormPivotEventsMatchTheRootSearch) {
  for (const Pro3Linkage* k : {&linkage(), &pivoted()})
  for (auto [L, H] : {std::pair{300.0, 160.0}, std::pair{340.0, 165.0}, std::pair{300.0, 120.0}}) {
    const Pro3Wheel w = make_pro3_wheel(*k, k->stroke_max_mm);
    StairProfile st;
    st.tread_mm = L;
    st.riser_mm = H;
    st.steps = 14;
    ClimbOptions closed = rigid_options(), search = rigid_options();
    search.closed_form_pivots = false;
    const ClimbResult a = simulate_climb(w, st, closed), b = simulate_climb(w, st, search);
    EXPECT_EQ(a.status, b.status);
    ASSERT_EQ(a.phases.size(), b.phases.size()) << L << " x " << H;
    for (std::size_t i = 0; i < a.phases.size(); ++i) {
      EXPECT_EQ(a.phases[i].contact.kind(), b.phases[i].contact.kind()) << i;
      EXPECT_EQ(a.phases[i].contact.spoke, b.phases[i].contact.spoke) << i;
      EXPECT_NEAR(a.phases[i].phi_end_rad, b.phases[i].phi_end_rad, 1e-9) << i;
    }
  }
}

TEST(StairClimb, MirroredHandJamsOnTheTypicalStair) {
  // docs/paper-notes.md: the other spoke hand is rejected because it cannot climb 300 x 160.
  const Pro3Wheel w = make_pro3_wheel(linkage(), linkage().stroke_max_mm, /*mirrored=*/true);
  StairProfile st;
  st.steps = 12;
  const ClimbResult c = simulate_climb(w, st, rigid_options());
  EXPECT_EQ(c.status, "cannot_climb");
  EXPECT_NE(c.reason.find("riser face"), std::string::npos) << c.reason;
}

TEST(StairClimb, PartlyOpenedWheelDriftsWithoutSteadyState) {
  // At x = 10 mm the stride per 120 deg differs from the tread: no periodic cycle.
  const ClimbResult c = climb_rigid(300, 160, 48, 10);
  EXPECT_EQ(c.status, "ok");
  EXPECT_FALSE(c.steady);
  EXPECT_GT(c.drift_mm, 0.1);
}

// paper-notes §10-11 cross-check: the push-rod optimum x* (T(x*) = T_Aim) does not keep the
// spokes off the riser faces of the C stairs in this model, while A1 climbs fully opened.
// x* is solved here by bisection on the paper's chain, independently of the rod-length solver.
TEST(StairClimb, RodOptimumCrossCheckOnThePaperStairs) {
  auto x_star = [](double tread, double riser) {
    const double target = pro3_target_span_mm(linkage(), tread, riser);
    double lo = 1.0, hi = linkage().stroke_max_mm;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (pro3_chain(linkage(), mid).span_mm < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  auto climb_x = [](double tread, double riser, double x) {
    StairProfile st;
    st.tread_mm = tread;
    st.riser_mm = riser;
    st.steps = 12;
    return simulate_climb(make_pro3_wheel(linkage(), x), st, rigid_options());
  };
  EXPECT_EQ(climb_x(260, 165, linkage().stroke_max_mm).status, "ok");
  for (auto [tread, riser] : {std::pair{300.0, 120.0}, std::pair{300.0, 80.0}}) {
    const double x = x_star(tread, riser);
    EXPECT_GT(x, 30.0);
    EXPECT_LT(x, 45.0);
    const ClimbResult c = climb_x(tread, riser, x);
    EXPECT_EQ(c.status, "cannot_climb") << tread << "x" << riser;
    EXPECT_NE(c.reason.find("riser face"), std::string::npos) << c.reason;
  }
}

// The climb machinery in the general case (issue 18): links that start off the hub centre, a
// hub plate (a whole circle, an arc of its own radius) and arcs of different radii. A wheel
// built by hand from the fully opened chain wheel: each link now starts on a 90 mm hub plate,
// 0.3 rad clockwise of its root's direction. The closed forms (pivot events) and the root
// search (Lipschitz branch-and-bound with the general bound V = 3 R + 2) must give the same
// events, and nothing may penetrate the stair, in both contact models.
namespace {
Pro3Wheel plate_wheel() {
  Pro3Wheel w = make_pro3_wheel(linkage(), linkage().stroke_max_mm);
  w.hub_radius_mm = 90;
  for (auto& s : w.spokes) s.link.a = 90.0 * planar::unit(std::atan2(s.root.y, s.root.x) - 0.3);
  return w;
}
}  // namespace

TEST(StairClimb, GeneralFeaturesClosedFormsMatchTheRootSearch) {
  const Pro3Wheel w = plate_wheel();
  const climb::WheelFeatures f = climb::wheel_features(w);
  ASSERT_EQ(f.arcs.size(), 4u);  // three spokes and the plate
  EXPECT_EQ(f.arc_owner.back().part, WheelPart::Hub);
  EXPECT_TRUE(f.closed_arc(3));
  EXPECT_EQ(f.vertices.size(), 6u);  // no hub vertex: the plate covers it
  int hub_contacts = 0;
  for (ContactModel m : {ContactModel::Rigid, ContactModel::Friction}) {
    for (auto [L, H] : {std::pair{300.0, 160.0}, std::pair{340.0, 165.0}, std::pair{300.0, 120.0}, std::pair{450.0, 80.0}}) {
      // With friction on 450 x 80 a contact grazes for 5.5e-5 rad after a double slide, less
      // than the root search's leaf (1e-4 rad), which misses it (docs/paper-notes.md §11,
      // "Rolling events"); the chain wheel does the same there. Not a difference of the forms.
      if (m == ContactModel::Friction && L == 450.0) continue;
      StairProfile st;
      st.tread_mm = L;
      st.riser_mm = H;
      st.steps = 10;
      Robot r = io::load_robot("swhegpro3");
      ClimbOptions closed = rigid_options();
      if (m == ContactModel::Friction) {
        closed.contact = m;
        closed.loads = climb::pro3_wheel_loads(r, std::atan2(H, L), r.specs.hip_to_hip_mm);
      }
      ClimbOptions search = closed;
      search.closed_form_pivots = false;
      const ClimbResult a = simulate_climb(w, st, closed), b = simulate_climb(w, st, search);
      EXPECT_EQ(a.status, b.status) << L << " x " << H << " " << to_string(m);
      ASSERT_EQ(a.phases.size(), b.phases.size()) << L << " x " << H << " " << to_string(m);
      for (std::size_t i = 0; i < a.phases.size(); ++i) {
        EXPECT_EQ(a.phases[i].contact.kind(), b.phases[i].contact.kind()) << i;
        EXPECT_EQ(a.phases[i].contact.spoke, b.phases[i].contact.spoke) << i;
        EXPECT_NEAR(a.phases[i].phi_end_rad, b.phases[i].phi_end_rad, 1e-9) << i;
        hub_contacts += a.phases[i].contact.wheel_part == WheelPart::Hub;
      }
      double worst = -1e300;
      for (const auto& s : a.samples) worst = std::max(worst, penetration_mm(a, s));
      EXPECT_LE(worst, 1e-6) << L << " x " << H << " " << to_string(m);
    }
  }
  // The plate is a real contact part of this wheel: some nosing rests on it.
  EXPECT_GT(hub_contacts, 0);
}
