// SWhegPro3 push-rod extension: the paper's five stairs, the domain of the chain, the Ceres
// solve against the bracketed cross-check, and the sensitivities against finite differences.
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/rod_length_study.hpp"
#include "wheelleg/studies/study.hpp"

using namespace wheelleg;

namespace {
const Pro3Linkage& pro3() { return *wheelleg::test_support::pro3_robot().pro3; }
double T(double x) { return pro3_chain(pro3(), x).span_mm; }
}  // namespace

TEST(Pro3Domain, StrokeIsAssembledAndSingularPointJustBelowIt) {
  const Pro3Interval iv = pro3_assembled_interval(pro3());
  EXPECT_TRUE(iv.whole_stroke);
  EXPECT_DOUBLE_EQ(iv.lo_mm, pro3().stroke_min_mm);
  EXPECT_DOUBLE_EQ(iv.hi_mm, pro3().stroke_max_mm);
  EXPECT_NEAR(iv.span_hi_mm, 164.9078, 1e-4);
  EXPECT_TRUE(pro3_chain_assembled(pro3_chain(pro3(), 0.0)));
  EXPECT_TRUE(pro3_chain_assembled(pro3_chain(pro3(), 50.0)));
  // Below x ~ -0.0024 mm alpha2 < 0: L5 passes through 0 and acos() leaves the branch.
  const auto below = pro3_chain(pro3(), -0.01);
  EXPECT_LT(below.alpha2_rad, 0.0);
  EXPECT_FALSE(pro3_chain_assembled(below));
  EXPECT_TRUE(pro3_chain_valid(below));  // the raw formulas still give numbers there

  // With a stroke reaching below zero, the interval stops at the edge of the domain: at
  // x = -0.000808 mm the triangle (r1, L5, L4) degenerates (L4 = r1 + L5, acos argument of
  // Eq. (alpha3) = -1), just above the singular point alpha2 = 0 (L5 = 0) at x = -0.0024 mm.
  Pro3Linkage k = pro3();
  k.stroke_min_mm = -5;
  const Pro3Interval iv2 = pro3_assembled_interval(k);
  EXPECT_FALSE(iv2.whole_stroke);
  EXPECT_NEAR(iv2.lo_mm, -0.000808289, 1e-8);
  const auto at_lo = pro3_chain(k, iv2.lo_mm), past_lo = pro3_chain(k, iv2.lo_mm - 1e-9);
  EXPECT_TRUE(pro3_chain_assembled(at_lo));
  EXPECT_GT(at_lo.alpha2_rad, 0.0);
  EXPECT_NEAR(at_lo.cos_alpha3_arg, -1.0, 1e-6);
  EXPECT_FALSE(pro3_chain_valid(past_lo));
  EXPECT_LT(past_lo.cos_alpha3_arg, -1.0);
  EXPECT_NEAR(iv2.span_lo_mm, 0.00475, 1e-5);
  EXPECT_DOUBLE_EQ(iv2.hi_mm, 50.0);

  // Past the top of the first triangle (105 + x > L1 + L2) nothing assembles.
  k.stroke_min_mm = 80;
  k.stroke_max_mm = 90;
  EXPECT_THROW(pro3_assembled_interval(k), std::invalid_argument);
}

TEST(Pro3Domain, StrictlyMonotoneOnTheInterval) {
  const Pro3Interval iv = pro3_assembled_interval(pro3());
  const int n = 20000;
  double prev = -1;
  double min_slope = 1e300;
  for (int i = 0; i <= n; ++i) {
    const double x = iv.lo_mm + (iv.hi_mm - iv.lo_mm) * i / n;
    const double t = T(x);
    ASSERT_GT(t, prev) << "x = " << x;
    prev = t;
    const double d = pro3_span_derivative(pro3(), x);
    ASSERT_GT(d, 0.0) << "x = " << x;
    min_slope = std::min(min_slope, d);
  }
  EXPECT_GT(min_slope, 2.0);  // T' stays well away from 0: the inverse is well conditioned
}

TEST(Pro3Domain, SpanIsSqrt3TimesL5) {
  // Eqs. (alpha3)..(T) are the law of cosines of one triangle: T = sqrt(3) L5 on the branch.
  for (double x = 0.0; x <= 50.0; x += 0.25) {
    const auto s = pro3_chain(pro3(), x);
    EXPECT_NEAR(s.span_mm, std::sqrt(3.0) * s.L5_mm, 1e-12 * 200 + (x < 1 ? 1e-8 : 0)) << x;
  }
  // ... and the closed-form inverse recovers x.
  for (double x = 0.5; x <= 50.0; x += 0.5)
    EXPECT_NEAR(pro3_extension_from_span_identity(pro3(), T(x)), x, 1e-10) << x;
}

TEST(RodLength, PaperStairs) {
  struct Case {
    const char* id;
    double tread, riser;
    RodStatus status;
    double target;  // sqrt(H^2 + (L - 240)^2), by hand
  };
  const Case cases[] = {
      {"A1", 260, 165, RodStatus::BeyondMaxExtension, std::sqrt(165.0 * 165 + 20 * 20)},
      {"A2", 300, 150, RodStatus::Ok, std::sqrt(150.0 * 150 + 60 * 60)},
      {"B1", 340, 165, RodStatus::BeyondMaxExtension, std::sqrt(165.0 * 165 + 100 * 100)},
      {"C1", 300, 120, RodStatus::Ok, std::sqrt(120.0 * 120 + 60 * 60)},
      {"C2", 300, 80, RodStatus::Ok, 100.0},
  };
  const Pro3Interval iv = pro3_assembled_interval(pro3());
  for (const auto& c : cases) {
    SCOPED_TRACE(c.id);
    const RodLengthResult r = solve_rod_length(pro3(), iv, c.tread, c.riser);
    EXPECT_NEAR(r.target_span_mm, c.target, 1e-12);
    EXPECT_EQ(r.status, c.status);
    EXPECT_TRUE(r.solver.converged);
    EXPECT_EQ(r.solver.termination, "CONVERGENCE");
    EXPECT_DOUBLE_EQ(r.rod_length_mm, 105.0 + r.extension_mm);
    EXPECT_NEAR(r.achieved_span_mm, T(r.extension_mm), 0.0);
    if (c.status == RodStatus::Ok) {
      EXPECT_NEAR(r.residual_mm, 0.0, 1e-9);
      EXPECT_GT(r.extension_mm, iv.lo_mm);
      EXPECT_LT(r.extension_mm, iv.hi_mm);
    } else {
      EXPECT_DOUBLE_EQ(r.extension_mm, iv.hi_mm);
      EXPECT_NEAR(r.residual_mm, T(50.0) - c.target, 1e-12);
      EXPECT_LT(r.residual_mm, 0.0);
      EXPECT_EQ(r.d_extension_d_tread, 0.0);
      EXPECT_EQ(r.d_extension_d_riser, 0.0);
    }
  }
  // The values, with tolerances (regression against the model, 1e-6 mm).
  EXPECT_NEAR(solve_rod_length(pro3(), iv, 300, 150).extension_mm, 49.1283789, 1e-6);
  EXPECT_NEAR(solve_rod_length(pro3(), iv, 300, 120).extension_mm, 41.7300169, 1e-6);
  EXPECT_NEAR(solve_rod_length(pro3(), iv, 300, 80).extension_mm, 31.8764653, 1e-6);
  EXPECT_NEAR(solve_rod_length(pro3(), iv, 260, 165).residual_mm, -1.2999115, 1e-6);
  EXPECT_NEAR(solve_rod_length(pro3(), iv, 340, 165).residual_mm, -28.0300239, 1e-6);
}

TEST(RodLength, CeresAgreesWithBracketedAndFastInverse) {
  const Pro3Interval iv = pro3_assembled_interval(pro3());
  const SpanInverse inv(pro3(), iv);
  int ok = 0, beyond = 0;
  for (double tread = 200; tread <= 460; tread += 13) {
    for (double riser = 20; riser <= 175; riser += 7) {
      const RodLengthResult r = solve_rod_length(pro3(), iv, tread, riser);
      const BracketedRoot b = solve_span_bracketed(pro3(), iv, r.target_span_mm);
      RodStatus fs;
      const double xf = inv.extension(r.target_span_mm, fs);
      ASSERT_TRUE(r.solver.converged) << tread << " " << riser;
      ASSERT_EQ(r.status, b.status);
      ASSERT_EQ(fs, b.status);
      ASSERT_NEAR(r.extension_mm, b.extension_mm, 1e-9) << tread << " " << riser;
      ASSERT_NEAR(xf, b.extension_mm, 1e-9) << tread << " " << riser;
      (r.status == RodStatus::Ok ? ok : beyond)++;
    }
  }
  EXPECT_GT(ok, 100);
  EXPECT_GT(beyond, 50);
  EXPECT_EQ(inv.fallbacks(), 0);
  // Targets at and next to the ends of the interval.
  for (double target : {iv.span_lo_mm, iv.span_lo_mm + 1e-6, 0.5, iv.span_hi_mm - 1e-9, iv.span_hi_mm}) {
    const BracketedRoot b = solve_span_bracketed(pro3(), iv, target);
    RodStatus fs;
    EXPECT_EQ(b.status, RodStatus::Ok) << target;
    EXPECT_NEAR(inv.extension(target, fs), b.extension_mm, 1e-9) << target;
    EXPECT_NEAR(T(b.extension_mm), target, 1e-9) << target;
  }
}

TEST(RodLength, BelowMinimumExtension) {
  Pro3Linkage k = pro3();
  k.stroke_min_mm = 20;  // T(20) = 61.3 mm
  const Pro3Interval iv = pro3_assembled_interval(k);
  const RodLengthResult r = solve_rod_length(k, iv, 250, 30);  // T_Aim = 31.6 mm
  EXPECT_EQ(r.status, RodStatus::BelowMinExtension);
  EXPECT_EQ(to_string(r.status), "below_min_extension");
  EXPECT_DOUBLE_EQ(r.extension_mm, 20.0);
  EXPECT_GT(r.residual_mm, 29.0);
  EXPECT_TRUE(r.solver.converged);
  EXPECT_EQ(solve_span_bracketed(k, iv, r.target_span_mm).status, RodStatus::BelowMinExtension);
  RodStatus fs;
  EXPECT_DOUBLE_EQ(SpanInverse(k, iv).extension(r.target_span_mm, fs), 20.0);
  EXPECT_EQ(fs, RodStatus::BelowMinExtension);
}

TEST(RodLength, SensitivitiesMatchFiniteDifferences) {
  const Pro3Interval iv = pro3_assembled_interval(pro3());
  const double h = 1e-3;
  auto x = [&](double t, double r) { return solve_span_bracketed(pro3(), iv, pro3_target_span_mm(pro3(), t, r)).extension_mm; };
  for (auto [tread, riser] : {std::pair{300.0, 150.0}, {300.0, 120.0}, {300.0, 80.0}, {250.0, 100.0}, {200.0, 60.0}, {280.0, 30.0}}) {
    const RodLengthResult r = solve_rod_length(pro3(), iv, tread, riser);
    ASSERT_EQ(r.status, RodStatus::Ok);
    const double fd_t = (x(tread + h, riser) - x(tread - h, riser)) / (2 * h);
    const double fd_r = (x(tread, riser + h) - x(tread, riser - h)) / (2 * h);
    EXPECT_NEAR(r.d_extension_d_tread, fd_t, 1e-6) << tread << " " << riser;
    EXPECT_NEAR(r.d_extension_d_riser, fd_r, 1e-6) << tread << " " << riser;
    // T'(x*) by autodiff against a central difference of the chain.
    const double fd_T = (T(r.extension_mm + h) - T(r.extension_mm - h)) / (2 * h);
    EXPECT_NEAR(r.d_span_d_extension, fd_T, 1e-5);
  }
  // A tread shorter than L_Arc moves T_Aim the other way.
  EXPECT_LT(solve_rod_length(pro3(), iv, 200, 60).d_extension_d_tread, 0.0);
}

TEST(RodLength, RejectsBadStairsAndIsDeterministic) {
  EXPECT_THROW(solve_rod_length(pro3(), 0.0, 100.0), std::invalid_argument);
  EXPECT_THROW(solve_rod_length(pro3(), 300.0, -1.0), std::invalid_argument);
  EXPECT_THROW(solve_rod_length(pro3(), std::nan(""), 100.0), std::invalid_argument);
  EXPECT_THROW(solve_rod_length(pro3(), 300.0, INFINITY), std::invalid_argument);
  const std::string a = io::dump_json(rod_length_to_json(solve_rod_length(pro3(), 287.5, 133.3)));
  const std::string b = io::dump_json(rod_length_to_json(solve_rod_length(pro3(), 287.5, 133.3)));
  EXPECT_EQ(a, b);
}

TEST(RodLength, StudyClaims) {
  const StudyOutput out = run_problem_file("swhegpro3_rod_length", "");
  std::map<std::string, bool> pass;
  for (const auto& c : out.claims) pass[c.id] = c.pass;
  for (const char* id : {"A1", "A2", "B1", "C1", "C2"}) {
    EXPECT_TRUE(pass.at(std::string("rodlength.status.") + id)) << id;
    EXPECT_TRUE(pass.at(std::string("rodlength.extension.") + id)) << id;
  }
  EXPECT_TRUE(pass.at("rodlength.little_adjustment.paper_stairs"));
  // Honest failure, documented in docs/paper-notes.md: at the low-riser, short-tread corner
  // of the A range (240 x 135 mm) the optimal rod is 8 mm (16 % of the stroke) below full.
  EXPECT_FALSE(pass.at("rodlength.little_adjustment.type_ranges"));
  EXPECT_NEAR(out.result.at("type_range_scan").at("ab_max_retraction_mm").get<double>(), 8.037, 1e-3);
}
