#pragma once
/// @file pro3_linkage.hpp
/// SWhegPro3 wheel-module linkage: the paper's analytic chain from push-rod extension x to
/// the spoke span T(x) (section "Wheel Module Control", Eqs. alpha1 ... T(x)).
///
/// Written once, templated on the scalar, so Ceres Jets differentiate it and double
/// evaluates it. Inputs in mm; angles in radians. The chain is only meaningful where every
/// arccos argument lies in [-1, 1] and every length is positive: check
/// `Pro3ChainState::valid` (double) or use pro3_chain_valid() before trusting a value.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

/// All intermediate quantities of the chain at one extension x. Lengths mm, angles rad.
template <typename T>
struct Pro3ChainState {
  T rod_mm;       ///< 105 + x, the full push-rod length in its triangle
  T alpha1_rad, L4_mm, alpha2_rad, L5_mm, alpha3_rad, alpha4_rad, L0_mm, alpha5_rad, alpha6_rad;
  T span_mm;      ///< T(x)
  // Domain: the raw arccos arguments and lengths squared, for validity checks.
  T cos_alpha1_arg, cos_alpha3_arg, cos_alpha5_arg;
};

/// Evaluates the paper's chain at extension x (mm). No domain check is made: arguments of
/// acos outside [-1, 1] give NaN for double. Use pro3_chain_valid() on the result.
template <typename T>
Pro3ChainState<T> pro3_chain(const Pro3Linkage& k, const T& x_mm) {
  using std::acos;
  using std::cos;
  using std::sqrt;
  const T pi = T(kPi);
  const T L2 = T(k.L2_mm), L3 = T(k.L3_mm);  // L1 enters through pro3_alpha12
  const T r1 = T(k.r1_mm), r2 = T(k.r2_mm);
  const T th2 = T(k.theta2_rad), th3 = T(k.theta3_rad), th4 = T(k.theta4_rad);

  Pro3ChainState<T> s;
  s.rod_mm = T(k.rod_base_length_mm) + x_mm;
  // Eqs. (alpha1), (alpha2) (models/pro3_wheel.hpp, pro3_alpha12).
  pro3_alpha12(k, x_mm, s.alpha1_rad, s.alpha2_rad, s.cos_alpha1_arg);
  // Eq. (L4): L4 = sqrt(L2^2 + L3^2 - 2 L2 L3 cos(alpha1 + theta2))
  s.L4_mm = sqrt(L2 * L2 + L3 * L3 - T(2) * L2 * L3 * cos(s.alpha1_rad + th2));
  // Eq. (L5): L5 = sqrt(r1^2 + L3^2 - 2 r1 L3 cos(alpha2))
  s.L5_mm = sqrt(r1 * r1 + L3 * L3 - T(2) * r1 * L3 * cos(s.alpha2_rad));
  // Eq. (alpha3): alpha3 = acos((L5^2 + r1^2 - L4^2) / (2 r1 L5))
  s.cos_alpha3_arg = (s.L5_mm * s.L5_mm + r1 * r1 - s.L4_mm * s.L4_mm) / (T(2) * r1 * s.L5_mm);
  s.alpha3_rad = acos(s.cos_alpha3_arg);
  // Eq. (alpha4): alpha4 = alpha3 - theta3 - theta4
  s.alpha4_rad = s.alpha3_rad - th3 - th4;
  // Eq. (L0): L0 = sqrt(r2^2 + L5^2 - 2 r2 L5 cos(alpha4))
  s.L0_mm = sqrt(r2 * r2 + s.L5_mm * s.L5_mm - T(2) * r2 * s.L5_mm * cos(s.alpha4_rad));
  // Eq. (alpha5): alpha5 = acos((L0^2 + L5^2 - r2^2) / (2 L0 L5))
  s.cos_alpha5_arg = (s.L0_mm * s.L0_mm + s.L5_mm * s.L5_mm - r2 * r2) / (T(2) * s.L0_mm * s.L5_mm);
  s.alpha5_rad = acos(s.cos_alpha5_arg);
  // Eq. (alpha6): alpha6 = 180 deg - alpha5 - alpha4
  s.alpha6_rad = pi - s.alpha5_rad - s.alpha4_rad;
  // Eq. (T): T = sqrt(3 L0^2 + 3 r2^2 - 6 r2 L0 cos(alpha6))
  s.span_mm = sqrt(T(3) * s.L0_mm * s.L0_mm + T(3) * r2 * r2 - T(6) * r2 * s.L0_mm * cos(s.alpha6_rad));
  return s;
}

/// True where the chain is assembled: every acos argument in [-1, 1], every length > 0.
inline bool pro3_chain_valid(const Pro3ChainState<double>& s) {
  auto in_unit = [](double c) { return std::isfinite(c) && c >= -1.0 && c <= 1.0; };
  return in_unit(s.cos_alpha1_arg) && in_unit(s.cos_alpha3_arg) && in_unit(s.cos_alpha5_arg) &&
         s.L4_mm > 0 && s.L5_mm > 0 && s.L0_mm > 0 && std::isfinite(s.span_mm);
}

/// True where the chain describes the assembled mechanism, a stricter test than
/// pro3_chain_valid(): besides real acos arguments and positive lengths, the angles that
/// the law of cosines treats as interior angles of a triangle must be interior angles:
///   0 < alpha2 < pi   (triangle r1, L3, L5; alpha2 = 0 is the singular point L5 = 0),
///   0 < alpha4 < pi   (triangle r2, L5, L0),
///   0 < alpha6 < pi   (the same triangle's angle opposite L5).
/// On this branch T(x) = sqrt(3) L5(x) exactly (see pro3_extension_from_span_identity()).
/// With the paper's constants the lower edge of the domain is x = -0.000808 mm, where the
/// triangle (r1, L5, L4) degenerates (L4 = r1 + L5, the acos argument of Eq. (alpha3) is -1);
/// the singular point alpha2 = 0, L5 = 0 is just below, at x = -0.0024 mm. Both lie below
/// the stroke [0, 50] mm. For alpha2 < 0 acos() returns the other branch: the formulas give
/// numbers again, but not the mechanism (T != sqrt(3) L5 there).
inline bool pro3_chain_assembled(const Pro3ChainState<double>& s) {
  auto interior = [](double a) { return std::isfinite(a) && a > 0.0 && a < kPi; };
  return pro3_chain_valid(s) && interior(s.alpha2_rad) && interior(s.alpha4_rad) && interior(s.alpha6_rad);
}

/// Closed-form inverse of the chain on the assembled branch, mm -> mm.
///
/// Eqs. (alpha3)...(T) are the law of cosines of ONE triangle with sides r2, L5, L0:
/// alpha4 is the angle between r2 and L5, alpha5 the angle between L0 and L5, so
/// alpha6 = 180 deg - alpha5 - alpha4 is the angle between r2 and L0, opposite L5, and
/// L0^2 + r2^2 - 2 r2 L0 cos(alpha6) = L5^2. Eq. (T) is three times that, so T = sqrt(3) L5.
/// Inverting Eq. (L5) for alpha2, Eq. (alpha2) for alpha1 and Eq. (alpha1) for 105 + x gives
/// x(T) in closed form. Used only as the starting point of a Newton polish on the exact
/// chain (solvers/rod_length.hpp); returns NaN where T has no preimage on the branch.
inline double pro3_extension_from_span_identity(const Pro3Linkage& k, double span_mm) {
  const double L5 = span_mm / std::sqrt(3.0);
  const double c2 = (k.r1_mm * k.r1_mm + k.L3_mm * k.L3_mm - L5 * L5) / (2.0 * k.r1_mm * k.L3_mm);
  if (!(c2 >= -1.0 && c2 <= 1.0)) return std::nan("");
  const double alpha2 = std::acos(c2);  // in [0, pi]: the assembled branch
  const double alpha1 = alpha2 - k.theta2_rad + (kPi - k.theta4_rad) / 2.0;
  const double rod2 = k.L1_mm * k.L1_mm + k.L2_mm * k.L2_mm - 2.0 * k.L1_mm * k.L2_mm * std::cos(alpha1);
  if (!(rod2 >= 0.0) || !(alpha1 >= 0.0 && alpha1 <= kPi)) return std::nan("");
  return std::sqrt(rod2) - k.rod_base_length_mm;
}

/// The extension interval the solvers use: the assembled part of the stroke.
struct Pro3Interval {
  double lo_mm = 0;          ///< lowest assembled extension inside the stroke
  double hi_mm = 0;          ///< highest assembled extension inside the stroke
  double span_lo_mm = 0;     ///< T(lo)
  double span_hi_mm = 0;     ///< T(hi)
  bool whole_stroke = false; ///< [lo, hi] is the whole stroke [stroke_min, stroke_max]
};

/// The assembled (valid) interval of x inside the stroke [stroke_min_mm, stroke_max_mm].
///
/// The stroke is sampled at `samples` + 1 equally spaced points; the longest run of
/// assembled samples (pro3_chain_assembled()) is kept and both its ends are refined by
/// bisection to 1e-12 mm, so the interval never contains a point where the chain is not
/// assembled (e.g. the degenerate triangle at x = -0.0008 mm and the singular point
/// L5 = 0 at x = -0.0024 mm for the paper's constants, both just below the stroke). The
/// solvers never evaluate outside it. Strict monotonicity of T on it is not assumed here;
/// it is checked by the tests (T' > 2 mm/mm on [0, 50] for the paper's constants).
/// Throws std::invalid_argument when the stroke is empty or no sample is assembled.
inline Pro3Interval pro3_assembled_interval(const Pro3Linkage& k, std::size_t samples = 2048) {
  if (!(k.stroke_max_mm > k.stroke_min_mm) || samples < 2)
    throw std::invalid_argument("pro3 linkage: empty stroke");
  auto ok = [&](double x) { return pro3_chain_assembled(pro3_chain(k, x)); };
  auto at = [&](std::size_t i) {
    return i == samples ? k.stroke_max_mm
                        : k.stroke_min_mm + (k.stroke_max_mm - k.stroke_min_mm) *
                                                static_cast<double>(i) / static_cast<double>(samples);
  };
  std::size_t best_a = 0, best_n = 0, run_a = 0, run_n = 0;
  for (std::size_t i = 0; i <= samples; ++i) {
    if (ok(at(i))) {
      if (run_n == 0) run_a = i;
      ++run_n;
      if (run_n > best_n) best_a = run_a, best_n = run_n;
    } else {
      run_n = 0;
    }
  }
  if (best_n == 0)
    throw std::invalid_argument("pro3 linkage: the chain is not assembled anywhere in the stroke [" +
                                std::to_string(k.stroke_min_mm) + ", " + std::to_string(k.stroke_max_mm) + "] mm");
  const std::size_t ia = best_a, ib = best_a + best_n - 1;
  // Bisection between an assembled point `good` and a non-assembled point `bad`.
  auto edge = [&](double good, double bad) {
    for (int it = 0; it < 200 && std::fabs(bad - good) > 1e-12; ++it) {
      const double mid = 0.5 * (good + bad);
      (ok(mid) ? good : bad) = mid;
    }
    return good;
  };
  Pro3Interval r;
  r.lo_mm = ia == 0 ? at(0) : edge(at(ia), at(ia - 1));
  r.hi_mm = ib == samples ? at(samples) : edge(at(ib), at(ib + 1));
  r.whole_stroke = ia == 0 && ib == samples;
  r.span_lo_mm = pro3_chain(k, r.lo_mm).span_mm;
  r.span_hi_mm = pro3_chain(k, r.hi_mm).span_mm;
  return r;
}

/// Ideal span for a stair, Eq. (T_Aim): T_Aim = sqrt(H^2 + (L - L_Arc)^2), mm.
template <typename T>
T pro3_target_span_mm(const Pro3Linkage& k, const T& tread_mm, const T& riser_mm) {
  using std::sqrt;
  const T d = tread_mm - T(k.L_arc_mm);
  return sqrt(riser_mm * riser_mm + d * d);
}

}  // namespace wheelleg
