// SWhegPro3 wheel shape against the paper's ROBOT SPECIFICATIONS radii and the linkage: the
// pivoted-spoke reading (docs/paper-notes.md §17, the default) and the chain-triangle readings
// (§10, §15) side by side.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "test_support.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/units.hpp"

using namespace wheelleg;

using wheelleg::test_support::pro3_robot;
namespace {
const Pro3Linkage& linkage() { return *pro3_robot().pro3; }
Pro3Linkage reading(const std::string& name) {
  Pro3Linkage k = linkage();
  select_spoke_reading(k, name);
  return k;
}
const Pro3Linkage& chain() {
  static const Pro3Linkage k = reading("centre_line");
  return k;
}
double angle_between(planar::Vec2 a, planar::Vec2 b) {
  return std::acos(std::clamp(planar::dot(a, b) / (planar::norm(a) * planar::norm(b)), -1.0, 1.0));
}
// Extension at which alpha2 = target, by bisection on Eq. (alpha2) (increasing in x).
double extension_at_alpha2(double target_rad) {
  double lo = 0, hi = 78;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (pro3_chain(linkage(), m).alpha2_rad < target_rad ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

// ---------------------------------------------------------------- the pivoted reading (§17)

TEST(Pro3Wheel, DefaultReadingIsThePivotedSpokes) {
  EXPECT_EQ(linkage().reading.name, "pivoted_arc");
  EXPECT_EQ(linkage().reading.kind, SpokeReadingKind::PivotedArc);
  EXPECT_NEAR(rad_to_deg(linkage().reading.arc_root_from_pivot_rad), 21.53, 1e-12);  // theta3
  ASSERT_EQ(linkage().spoke_readings.size(), 3u);
  EXPECT_NE(linkage().find_reading("centre_line"), nullptr);
  EXPECT_NE(linkage().find_reading("outer_edge_0p22m"), nullptr);
  Pro3Linkage k = linkage();
  EXPECT_THROW(select_spoke_reading(k, "nope"), std::invalid_argument);
}

TEST(Pro3Wheel, EveryPrintedConstantIsReproduced) {
  const Pro3Linkage& k = linkage();
  // L2 from theta4: the hub link P-B is the chord of theta4 on the r1 circle.
  EXPECT_NEAR(2 * k.r1_mm * std::sin(k.theta4_rad / 2), 66.756, 5e-4);
  EXPECT_NEAR(2 * k.r1_mm * std::sin(k.theta4_rad / 2), k.L2_mm, 0.005);  // printed to 0.01 mm
  // L1 and theta2 from l and theta1: the rod's spoke end A lies l from F at angle P-F-A = theta1.
  const double L1 = std::sqrt(k.L3_mm * k.L3_mm + k.l_mm * k.l_mm - 2 * k.L3_mm * k.l_mm * std::cos(k.theta1_rad));
  EXPECT_NEAR(L1, 116.672, 5e-4);
  EXPECT_NEAR(L1, k.L1_mm, 0.005);
  const double th2 = std::asin(k.l_mm * std::sin(k.theta1_rad) / L1);
  EXPECT_NEAR(rad_to_deg(th2), 9.859, 5e-4);
  EXPECT_NEAR(rad_to_deg(th2), rad_to_deg(k.theta2_rad), 0.005);
  // alpha2(0) ~ 0: the closed wheel is the bottom of the stroke.
  EXPECT_NEAR(rad_to_deg(pro3_chain(k, 0.0).alpha2_rad), 0.0021, 5e-5);
  // theta0 is the opening stop: alpha2 = theta0 at x = 50.51 mm, past the 50 mm stroke.
  EXPECT_NEAR(extension_at_alpha2(k.theta0_rad), 50.51, 0.005);
  EXPECT_NEAR(rad_to_deg(pro3_chain(k, 50.0).alpha2_rad), 49.36, 0.005);
  // L_Arc is the arc's length: 110.9 deg of r2.
  EXPECT_NEAR(rad_to_deg(k.L_arc_mm / k.r2_mm), 110.895, 5e-4);
  // The built mechanism: |F A| = l and angle P-F-A = theta1 (to the printed precision of L1 and
  // theta2), |A B| = 105 + x (Eq. alpha1), |P F| = L3, |P B| = L2, root link 45.53 mm.
  for (double x : {0.0, 20.0, 41.73, 50.0}) {
    const Pro3Wheel w = make_pro3_wheel(k, x);
    for (const auto& s : w.spokes) {
      const planar::Vec2 F = s.arc.centre;
      EXPECT_NEAR(planar::norm(s.rod_end - F), k.l_mm, 0.01) << x;
      EXPECT_NEAR(rad_to_deg(angle_between(s.pivot - F, s.rod_end - F)), rad_to_deg(k.theta1_rad), 0.05) << x;
      // |A B| = 105 + x to 0.005 mm: B sits on the hub circle at theta4 from P, so |P B| is the
      // chord 66.7559 mm where Eq. (alpha1) uses the printed L2 = 66.76.
      EXPECT_NEAR(planar::norm(s.rod_end - s.rod_base), k.rod_base_length_mm + x, 0.005) << x;
      EXPECT_NEAR(planar::norm(F - s.pivot), k.L3_mm, 1e-9) << x;
      EXPECT_NEAR(planar::norm(s.rod_base - s.pivot), k.L2_mm, 0.005) << x;
      EXPECT_NEAR(planar::norm(s.pivot), k.r1_mm, 1e-9) << x;
      EXPECT_NEAR(planar::norm(s.root - s.pivot), 45.527, 5e-4) << x;
      // Angle O-P-F is alpha2, and |O F| = L5 = 2 r1 sin(alpha2 / 2) (Eq. L5 with r1 = L3).
      EXPECT_NEAR(angle_between(-1.0 * s.pivot, F - s.pivot), w.alpha2_rad, 1e-9) << x;
      EXPECT_NEAR(planar::norm(F), pro3_chain(k, x).L5_mm, 1e-9) << x;
    }
  }
}

TEST(Pro3Wheel, ClosedWheelIsTheRimCircle) {
  const Pro3Wheel w = make_pro3_closed_wheel(linkage());
  EXPECT_TRUE(w.closed);
  EXPECT_EQ(w.alpha2_rad, 0.0);
  double worst = 0;
  for (const auto& s : w.spokes) {
    for (int i = 0; i <= 1000; ++i)
      worst = std::max(worst, std::fabs(planar::norm(s.arc.point_at(s.arc.start_rad + s.arc.sweep_rad * i / 1000.0)) -
                                        linkage().r2_mm));
    // The root is theta3 from the pivot, the tip L_Arc further on.
    EXPECT_NEAR(angle_between(s.pivot, s.root), linkage().theta3_rad, 1e-12);
  }
  EXPECT_LE(worst, 1e-9);  // every arc on the 124 mm rim circle
  // Specification: rim radius 0.12 m (two significant digits).
  EXPECT_NEAR(w.max_radius_mm, pro3_robot().specs.rim_radius_mm, 5.0);
  // Gaps of 120 - 110.9 = 9.1 deg between the arcs.
  EXPECT_NEAR(rad_to_deg(angle_between(w.spokes[0].tip, w.spokes[1].root)), 120 - 110.895, 1e-3);
  // x = 0 (alpha2 = 0.0021 deg) is the same wheel within 0.008 mm (the tip, 214 mm from its
  // pivot): continuity, no special case.
  const Pro3Wheel w0 = make_pro3_wheel(linkage(), 0.0);
  for (std::size_t k = 0; k < w.spokes.size(); ++k) {
    EXPECT_LT(planar::norm(w0.spokes[k].tip - w.spokes[k].tip), 0.008);
    EXPECT_LT(planar::norm(w0.spokes[k].root - w.spokes[k].root), 0.004);
    EXPECT_LT(planar::norm(w0.spokes[k].arc.centre), 0.005);
  }
}

TEST(Pro3Wheel, OuterReachAtFullExtensionIsTheSpecMaximum) {
  const Pro3Linkage& k = linkage();
  const Pro3Wheel w = make_pro3_wheel(k, k.stroke_max_mm);
  const double L5 = 2 * k.r1_mm * std::sin(w.alpha2_rad / 2);
  // The arc holds the point farthest from the hub: L5 + r2 = 219.2 mm (spec: 0.22 m).
  EXPECT_NEAR(w.L5_mm, L5, 1e-9);
  EXPECT_NEAR(w.max_radius_mm, L5 + k.r2_mm, 1e-9);
  EXPECT_NEAR(w.max_radius_mm, 219.21, 0.005);
  EXPECT_NEAR(w.max_radius_mm, pro3_robot().specs.max_radius_mm, 5.0);
  EXPECT_NEAR(w.tip_radius_mm, 216.63, 0.005);
  // At the stop theta0: 220.36 mm.
  EXPECT_NEAR(2 * k.r1_mm * std::sin(k.theta0_rad / 2) + k.r2_mm, 220.357, 5e-4);
}

TEST(Pro3Wheel, TipRadiusGrowsMonotonicallyOverTheStroke) {
  // d(tip radius)/dx by Ceres Jets through the templated mechanism (cross-checked against
  // central differences), positive at every point of a 0.01 mm grid over the whole stroke, and
  // the radii themselves increasing on that grid.
  using J = ceres::Jet<double, 1>;
  const Pro3Linkage& k = linkage();
  auto tip_radius = [&](auto x) {
    using T = decltype(x);
    using std::sqrt;
    T a1, a2, c;
    pro3_alpha12(k, x, a1, a2, c);
    const PivotedSpoke<T> s = pivoted_spoke(k, a2, 0.0, 1.0, k.reading.arc_root_from_pivot_rad);
    return sqrt(s.tip.x * s.tip.x + s.tip.y * s.tip.y);
  };
  double last = -1, least_slope = 1e300;
  for (int i = 0; i <= 5000; ++i) {
    const double x = k.stroke_max_mm * i / 5000.0;
    const J r = tip_radius(J(x, 0));
    least_slope = std::min(least_slope, r.v[0]);
    EXPECT_GT(r.a, last) << x;
    last = r.a;
    if (i % 500 == 0) {
      EXPECT_NEAR(r.a, make_pro3_wheel(k, x).tip_radius_mm, 1e-9) << x;
      const double h = 1e-5, xl = std::max(0.0, x - h), xh = std::min(k.stroke_max_mm, x + h);
      EXPECT_NEAR(r.v[0], (tip_radius(xh) - tip_radius(xl)) / (xh - xl), 1e-5) << x;
    }
  }
  EXPECT_GT(least_slope, 0.5);  // mm of tip radius per mm of rod, at least
}

TEST(Pro3Wheel, OutlineMovesContinuouslyWithTheRod) {
  // The largest movement of any outline point (arc points at the same arc fraction, link
  // points at the same link fraction) per 0.1 mm of rod, over the whole stroke: the wheel
  // opens gradually (no jump as in the chain reading's first millimetre).
  const Pro3Linkage& k = linkage();
  auto points = [&](const Pro3Wheel& w) {
    std::vector<planar::Vec2> p;
    for (const auto& s : w.spokes) {
      for (int i = 0; i <= 100; ++i) {
        const double f = i / 100.0;
        p.push_back(s.arc.point_at(s.tip_at_arc_end ? s.arc.start_rad + f * s.arc.sweep_rad : s.arc.start_rad + s.arc.sweep_rad - f * s.arc.sweep_rad));
      }
      for (int i = 0; i <= 20; ++i) p.push_back(s.link.a + (i / 20.0) * (s.link.b - s.link.a));
    }
    return p;
  };
  double worst = 0, worst_x = 0;
  std::vector<planar::Vec2> prev = points(make_pro3_wheel(k, 0.0));
  for (int i = 1; i <= 500; ++i) {
    const double x = 0.1 * i;
    const std::vector<planar::Vec2> cur = points(make_pro3_wheel(k, x));
    for (std::size_t j = 0; j < cur.size(); ++j)
      if (planar::norm(cur[j] - prev[j]) > worst) worst = planar::norm(cur[j] - prev[j]), worst_x = x;
    prev = cur;
  }
  // Stated bound (docs/paper-notes.md §17): 0.469 mm per 0.1 mm of rod at most, at the tips
  // near full extension (alpha2 grows fastest there: 1.23 deg per mm of rod, 0.87 at x = 0).
  EXPECT_LT(worst, 0.5) << "at x = " << worst_x;
  EXPECT_GT(worst, 0.1);
  // The chain reading jumps: 80 mm of tip radius between x = 0 (the closed rim) and 1 mm.
  EXPECT_GT(make_pro3_wheel(chain(), 1.0).tip_radius_mm - make_pro3_closed_wheel(chain()).tip_radius_mm, 75.0);
}

TEST(Pro3Wheel, SpanIsTheArcCentreSpacingAndEqualsTheChain) {
  // T(x) = sqrt(3) L5 is the distance between neighbouring arc centres F; equal to the chain's
  // T(x) (Eqs. alpha1 ... T) to 1e-12 relative from x = 5 mm on, and to 1e-9 mm everywhere:
  // below 5 mm the chain's own cancellation in Eqs. alpha3 ... T (L5 -> 0) leaves up to
  // 7e-10 mm at x = 0 (docs/paper-notes.md §11), while |O F| = 2 r1 sin(alpha2 / 2) has none.
  // So x* is unchanged.
  const Pro3Linkage& k = linkage();
  double worst_abs = 0, worst_rel = 0;
  for (int i = 0; i <= 500; ++i) {
    const double x = 0.1 * i;
    const Pro3Wheel w = make_pro3_wheel(k, x);
    const double T = pro3_chain(k, x).span_mm;
    for (std::size_t j = 0; j < w.spokes.size(); ++j) {
      const double d = planar::norm(w.spokes[j].arc.centre - w.spokes[(j + 1) % w.spokes.size()].arc.centre);
      worst_abs = std::max(worst_abs, std::fabs(d - T));
      if (x >= 5.0) worst_rel = std::max(worst_rel, std::fabs(d - T) / T);
    }
    EXPECT_NEAR(w.L5_mm, 2 * k.r1_mm * std::sin(w.alpha2_rad / 2), 1e-12) << x;
  }
  EXPECT_LE(worst_abs, 1e-9);
  EXPECT_LE(worst_rel, 1e-12);
}

TEST(Pro3Wheel, PivotedSpokeDerivativesMatchFiniteDifferences) {
  // Every point of the templated mechanism (P, B, A, F, root, tip) differentiated in alpha2 by
  // Jets against central differences.
  using J = ceres::Jet<double, 1>;
  const Pro3Linkage& k = linkage();
  for (double a2 : {0.001, 0.3, 0.6, 0.86}) {
    for (double phi : {0.0, 2 * kPi / 3}) {
      const auto j = pivoted_spoke(k, J(a2, 0), phi, 1.0, k.reading.arc_root_from_pivot_rad);
      const double h = 1e-6;
      const auto p = pivoted_spoke(k, a2 + h, phi, 1.0, k.reading.arc_root_from_pivot_rad);
      const auto m = pivoted_spoke(k, a2 - h, phi, 1.0, k.reading.arc_root_from_pivot_rad);
      auto check = [&](const Pro3Point<J>& jv, const Pro3Point<double>& pv, const Pro3Point<double>& mv) {
        EXPECT_NEAR(jv.x.v[0], (pv.x - mv.x) / (2 * h), 1e-5);
        EXPECT_NEAR(jv.y.v[0], (pv.y - mv.y) / (2 * h), 1e-5);
      };
      check(j.pivot, p.pivot, m.pivot);
      check(j.rod_base, p.rod_base, m.rod_base);
      check(j.rod_end, p.rod_end, m.rod_end);
      check(j.centre, p.centre, m.centre);
      check(j.root, p.root, m.root);
      check(j.tip, p.tip, m.tip);
    }
  }
}

TEST(Pro3Wheel, HubPlateAndSpokesStayApartOverTheStroke) {
  // The hub plate (radius r1) carries the pivots; the spokes lie outside it and never touch
  // each other: the least distance between two neighbouring spokes grows from the closed
  // wheel's 6.3 mm (a tip over the next spoke's link).
  const Pro3Linkage& k = linkage();
  for (double x : {0.0, 10.0, 25.0, 50.0}) {
    const Pro3Wheel w = make_pro3_wheel(k, x);
    EXPECT_EQ(w.hub_radius_mm, k.r1_mm);
    const auto& a = w.spokes[0];
    const auto& b = w.spokes[1];
    double least = 1e300;
    for (int i = 0; i <= 400; ++i) {
      const planar::Vec2 q = a.arc.point_at(a.arc.start_rad + a.arc.sweep_rad * i / 400.0);
      least = std::min({least, planar::distance(q, b.link), planar::distance(q, b.arc)});
      EXPECT_GE(planar::norm(q), k.r1_mm - 1e-9);
    }
    EXPECT_GT(least, 6.0) << x;
  }
}

// ---------------------------------------------------------------- the chain readings (§10, §15)

TEST(Pro3Wheel, ChainReadingFullyOpenedMaxRadius) {
  const Pro3Wheel w = make_pro3_wheel(chain(), chain().stroke_max_mm);
  EXPECT_EQ(w.kind, SpokeReadingKind::ChainTriangle);
  EXPECT_EQ(w.hub_radius_mm, 0.0);
  // The chain's arc reaches 207.2 mm fully opened, 6 % short of the table's 0.22 m.
  EXPECT_NEAR(w.max_radius_mm, 207.19, 0.01);
  for (double x = 1.0; x <= chain().stroke_max_mm; x += 1.0) {
    const Pro3Wheel wx = make_pro3_wheel(chain(), x);
    EXPECT_LT(wx.max_radius_mm, pro3_robot().specs.max_radius_mm) << x;
    EXPECT_GT(wx.max_radius_mm, 200.0) << x;
  }
  // The outer-edge reading reaches 220 mm.
  const Pro3Linkage outer = reading("outer_edge_0p22m");
  EXPECT_NEAR(make_pro3_wheel(outer, outer.stroke_max_mm).tip_radius_mm, 220.0, 0.01);
}

TEST(Pro3Wheel, ChainReadingClosedWheelIsTheRim) {
  const Pro3Wheel w = make_pro3_closed_wheel(chain());
  EXPECT_NEAR(w.max_radius_mm, pro3_robot().specs.rim_radius_mm, 5.0);
  for (const auto& s : w.spokes) {
    EXPECT_NEAR(planar::norm(s.arc.centre), 0.0, 1e-12);
    EXPECT_NEAR(planar::norm(s.tip), chain().r2_mm, 1e-9);
  }
  EXPECT_NEAR(rad_to_deg(3 * w.arc_sweep_rad), 332.6, 0.1);
  // No links in the chain's closed rim (an assumption, not a limit of the chain).
  EXPECT_EQ(pro3_outline(w, "swhegpro3").segments.size(), 0u);
  EXPECT_EQ(pro3_outline(make_pro3_closed_wheel(linkage()), "swhegpro3").segments.size(), 3u);
}

TEST(Pro3Wheel, ChainReadingSpokesFollowTheLinkageChain) {
  const double x = chain().stroke_max_mm;
  const auto ch = pro3_chain(chain(), x);
  const Pro3Wheel w = make_pro3_wheel(chain(), x);
  for (int k = 0; k < 3; ++k) {
    const auto& s = w.spokes[static_cast<std::size_t>(k)];
    EXPECT_NEAR(planar::norm(s.arc.centre), ch.L0_mm, 1e-9);        // centre at L0
    EXPECT_NEAR(planar::norm(s.root), ch.L5_mm, 1e-9);              // root at L5
    EXPECT_NEAR(s.arc.radius_mm * s.arc.sweep_rad, chain().L_arc_mm, 1e-9);  // length L_Arc
    // Angle hub - C - root is alpha6.
    EXPECT_NEAR(angle_between(-1.0 * s.arc.centre, s.root - s.arc.centre), ch.alpha6_rad, 1e-9);
    // 120 deg apart.
    const auto& n = w.spokes[static_cast<std::size_t>((k + 1) % 3)];
    EXPECT_NEAR(planar::norm(planar::rotate(s.tip, 2 * kPi / 3) - n.tip), 0.0, 1e-9);
  }
  // The chain's span T(x) is the root-to-root distance: T = sqrt(3) L5.
  EXPECT_NEAR(planar::norm(w.spokes[0].root - w.spokes[1].root), ch.span_mm, 1e-9);
}

TEST(Pro3Wheel, RejectsExtensionsOutsideTheStroke) {
  for (const Pro3Linkage* k : {&linkage(), &chain()}) {
    EXPECT_THROW(make_pro3_wheel(*k, -1.0), std::invalid_argument);
    EXPECT_THROW(make_pro3_wheel(*k, k->stroke_max_mm + 1.0), std::invalid_argument);
    EXPECT_THROW(make_pro3_wheel(*k, std::nan("")), std::invalid_argument);
  }
  EXPECT_THROW(make_pro3_wheel(chain(), 0.0), std::invalid_argument);  // L5 = 0, singular
  EXPECT_NO_THROW(make_pro3_wheel(linkage(), 0.0));                     // pivoted: nearly closed
  // Pivoted: past the opening stop theta0 the wheel does not exist.
  Pro3Linkage longer = linkage();
  longer.stroke_max_mm = 60;
  EXPECT_NO_THROW(make_pro3_wheel(longer, 50.5));
  EXPECT_THROW(make_pro3_wheel(longer, 50.6), std::invalid_argument);
}

TEST(Planar, ArcSegmentDistance) {
  planar::Arc a{{0, 0}, 10, 0, kPi};  // upper half circle
  EXPECT_NEAR(planar::distance(planar::Segment{{-20, 15}, {20, 15}}, a), 5.0, 1e-12);
  EXPECT_NEAR(planar::distance(planar::Segment{{-20, -5}, {20, -5}}, a), 5.0, 1e-12);  // ends
  EXPECT_NEAR(planar::distance(planar::Segment{{-20, 5}, {20, 5}}, a), 0.0, 1e-12);
  double mx = 0;
  ASSERT_TRUE(planar::max_x_in_band(a, 5, 20, mx));
  EXPECT_NEAR(mx, std::sqrt(75.0), 1e-12);
  EXPECT_FALSE(planar::max_x_in_band(a, 11, 20, mx));
}
