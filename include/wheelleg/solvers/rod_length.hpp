#pragma once
/// @file rod_length.hpp
/// SWhegPro3 optimal push-rod extension for a stair: the x with T(x) = T_Aim (paper,
/// section "Wheel Module Control", Eqs. alpha1 ... T(x) and Eq. (T_Aim)).
///
/// Units: lengths in mm, derivatives in mm per mm. All solvers work on the assembled
/// interval of the stroke (pro3_assembled_interval()) and never evaluate the chain outside
/// it. T is strictly increasing there for the paper's constants (tested), so the root is
/// unique when it exists.
///
/// Failure modes: a stair whose T_Aim lies outside [T(lo), T(hi)] is not an error but a
/// status (beyond_max_extension / below_min_extension); x is then clamped at the end of the
/// interval and the residual T(x) - T_Aim is reported. A linkage that never assembles in its
/// stroke throws std::invalid_argument; a Ceres run that does not converge is reported in
/// `solver.converged` (false), never hidden.
#include <cmath>
#include <string>

#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg {

enum class RodStatus { Ok, BeyondMaxExtension, BelowMinExtension };

/// "ok", "beyond_max_extension", "below_min_extension".
std::string to_string(RodStatus s);

/// How a result was obtained (JSON `solver`).
struct RodSolverReport {
  std::string algorithm;   ///< e.g. "ceres levenberg-marquardt, bounded, autodiff residual ..."
  int iterations = 0;      ///< minimizer iterations (successful + unsuccessful steps)
  bool converged = false;  ///< Ceres CONVERGENCE and the result checked (see solve_rod_length)
  std::string termination; ///< Ceres termination type name, or the method's own
};

/// The optimal extension for one stair.
struct RodLengthResult {
  double tread_mm = 0, riser_mm = 0;
  double target_span_mm = 0;     ///< T_Aim = sqrt(H^2 + (L - L_Arc)^2)
  double extension_mm = 0;       ///< x*, clamped to the interval when unreachable
  double rod_length_mm = 0;      ///< the paper's 105 + x*
  double achieved_span_mm = 0;   ///< T(x*)
  double residual_mm = 0;        ///< T(x*) - T_Aim (0 up to solver precision when ok)
  RodStatus status = RodStatus::Ok;
  double d_span_d_extension = 0; ///< T'(x*), autodiff
  /// Implicit-function theorem: T(x*(L, H)) = T_Aim(L, H) => dx*/dL = (dT_Aim/dL) / T'(x*),
  /// dx*/dH = (dT_Aim/dH) / T'(x*). Zero when the result is clamped (x* stays at the end of
  /// the interval under small changes of the stair).
  double d_extension_d_tread = 0;
  double d_extension_d_riser = 0;
  Pro3Interval interval;         ///< the assembled interval used
  RodSolverReport solver;
};

/// The assembled interval of a robot's SWhegPro3 linkage. A robot without a wheel_linkage,
/// or one that never assembles in its stroke, throws InputError whose message starts with
/// `what` (a flag such as "--robot" or a file and JSON path).
Pro3Interval robot_pro3_interval(const Robot& robot, const std::string& what);

/// Solves T(x) = T_Aim(tread, riser) with Ceres: one parameter x bounded to the assembled
/// interval, residual T(x) - T_Aim through an autodiff cost function, started at the middle
/// of the interval. The status is decided from T at the interval ends; `solver.converged`
/// is true only when Ceres reports CONVERGENCE and, for "ok", |residual| <= 1e-9 mm, or, for
/// a clamped status, x* lies on the bound. tread_mm and riser_mm must be finite and > 0
/// (std::invalid_argument otherwise).
RodLengthResult solve_rod_length(const Pro3Linkage& k, const Pro3Interval& interval,
                                 double tread_mm, double riser_mm);
/// As above, computing the interval first.
RodLengthResult solve_rod_length(const Pro3Linkage& k, double tread_mm, double riser_mm);

/// T(x) through the identity T = sqrt(3) L5 (docs/paper-notes.md §11: Eqs. (alpha3) ... (T)
/// are one triangle, so only Eqs. (alpha1), (alpha2), (L5) matter), with Eq. (L5) written
/// without cancellation: r1^2 + L3^2 - 2 r1 L3 cos(alpha2) = (r1 - L3)^2 + 4 r1 L3 sin^2(alpha2 / 2),
/// and L5 = 2 r1 sin(alpha2 / 2) when r1 = L3 (the paper's constants). Equal to pro3_chain's
/// span on the assembled branch (tests: values to 1e-9 mm, derivatives to 1e-9); templated
/// like the chain. Its enclosures over an interval of x (interval.hpp) are tight, where the
/// full chain's blow up (alpha3 ... alpha6 swing fast and cancel), so the table's error bound
/// (rod_table.hpp, BilinearErrorBound) differentiates this form.
template <typename T>
T pro3_span_by_identity(const Pro3Linkage& k, const T& x_mm) {
  using std::acos;
  using std::sin;
  using std::sqrt;
  const T L1 = T(k.L1_mm), L2 = T(k.L2_mm), L3 = T(k.L3_mm), r1 = T(k.r1_mm);
  const T rod = T(k.rod_base_length_mm) + x_mm;
  const T alpha1 = acos((L1 * L1 + L2 * L2 - rod * rod) / (T(2.0) * L1 * L2));  // Eq. (alpha1)
  const T alpha2 = alpha1 + T(k.theta2_rad) - (T(kPi) - T(k.theta4_rad)) / T(2.0);  // Eq. (alpha2)
  const T s = sin(alpha2 / T(2.0));
  const T sqrt3 = T(std::sqrt(3.0));
  if (k.r1_mm == k.L3_mm) return sqrt3 * T(2.0) * r1 * s;  // Eq. (L5), r1 = L3
  const T d = r1 - L3;
  return sqrt3 * sqrt(d * d + T(4.0) * r1 * L3 * (s * s));  // Eq. (L5)
}

/// T'(x) by forward-mode autodiff of the paper's chain (Ceres Jet). x inside the interval.
double pro3_span_derivative(const Pro3Linkage& k, double x_mm);

/// Independent cross-check: Brent's bracketed root search on [lo, hi] for T(x) = target,
/// using values of T only (no derivatives, no closed form). Clamps like the Ceres solve.
struct BracketedRoot {
  double extension_mm = 0;
  RodStatus status = RodStatus::Ok;
  int iterations = 0;
};
BracketedRoot solve_span_bracketed(const Pro3Linkage& k, const Pro3Interval& interval,
                                   double target_span_mm, double xtol_mm = 1e-13);

/// Fast inverse x*(T_Aim) for tables (millions of cells). Per call: the closed-form seed of
/// pro3_extension_from_span_identity(), then Newton steps on the exact chain (values of the
/// paper's Eq. (T); derivative of sqrt(3) L5 which equals T on the assembled branch) until
/// the step is below 1e-11 mm, safeguarded by the bracket [lo, hi]. If Newton fails (more
/// than 8 steps, or leaves the bracket) it falls back to solve_span_bracketed().
/// Not thread-safe (the fallback counter is mutable); use one instance per thread.
class SpanInverse {
 public:
  explicit SpanInverse(const Pro3Linkage& k);
  SpanInverse(const Pro3Linkage& k, const Pro3Interval& interval);
  /// x* for a target span (mm); `status` receives the clamp status.
  double extension(double target_span_mm, RodStatus& status) const;
  /// x* for a stair; tread and riser finite and > 0 (not checked here: the callers validate).
  double extension_for_stair(double tread_mm, double riser_mm, RodStatus& status) const {
    return extension(pro3_target_span_mm(k_, tread_mm, riser_mm), status);
  }
  const Pro3Interval& interval() const { return iv_; }
  const Pro3Linkage& linkage() const { return k_; }
  /// Calls that needed the bracketed fallback so far (diagnostics).
  long fallbacks() const { return fallbacks_; }

 private:
  Pro3Linkage k_;
  Pro3Interval iv_;
  mutable long fallbacks_ = 0;
};

}  // namespace wheelleg
