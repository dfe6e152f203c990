#include "wheelleg/solvers/rod_length.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ceres/ceres.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/roots.hpp"

namespace wheelleg {

std::string to_string(RodStatus s) {
  switch (s) {
    case RodStatus::Ok: return "ok";
    case RodStatus::BeyondMaxExtension: return "beyond_max_extension";
    case RodStatus::BelowMinExtension: return "below_min_extension";
  }
  return "?";
}

namespace {

// Residual r(x) = T(x) - T_Aim of the paper's chain (Eqs. alpha1 ... T), for Ceres autodiff.
struct SpanResidual {
  SpanResidual(const Pro3Linkage& k, double target_span_mm) : k_(k), target_span_mm_(target_span_mm) {}

  template <typename T>
  bool operator()(const T* const x_mm, T* residual) const {
    const Pro3ChainState<T> s = pro3_chain(k_, x_mm[0]);
    residual[0] = s.span_mm - T(target_span_mm_);
    return true;
  }

  static ceres::CostFunction* Create(const Pro3Linkage& k, double target_span_mm) {
    return new ceres::AutoDiffCostFunction<SpanResidual, 1, 1>(new SpanResidual(k, target_span_mm));
  }

  const Pro3Linkage k_;
  const double target_span_mm_;
};

RodStatus clamp_status(const Pro3Interval& iv, double target) {
  if (target > iv.span_hi_mm) return RodStatus::BeyondMaxExtension;
  if (target < iv.span_lo_mm) return RodStatus::BelowMinExtension;
  return RodStatus::Ok;
}

double span_at(const Pro3Linkage& k, double x) { return pro3_chain(k, x).span_mm; }

}  // namespace

double pro3_span_derivative(const Pro3Linkage& k, double x_mm) {
  using J = ceres::Jet<double, 1>;
  const J x(x_mm, 0);
  return pro3_chain(k, x).span_mm.v[0];
}

Pro3Interval robot_pro3_interval(const Robot& robot, const std::string& what) {
  if (!robot.pro3)
    throw InputError(what + ": robot \"" + robot.name + "\" has no wheel_linkage (the SWhegPro3 push-rod chain)");
  try {
    return pro3_assembled_interval(*robot.pro3);
  } catch (const std::invalid_argument& e) {
    throw InputError(what + ": robot \"" + robot.name + "\": " + e.what());
  }
}

RodLengthResult solve_rod_length(const Pro3Linkage& k, double tread_mm, double riser_mm) {
  return solve_rod_length(k, pro3_assembled_interval(k), tread_mm, riser_mm);
}

RodLengthResult solve_rod_length(const Pro3Linkage& k, const Pro3Interval& iv, double tread_mm,
                                 double riser_mm) {
  if (!std::isfinite(tread_mm) || !(tread_mm > 0) || !std::isfinite(riser_mm) || !(riser_mm > 0))
    throw std::invalid_argument("solve_rod_length: tread and riser must be finite and > 0");
  RodLengthResult r;
  r.tread_mm = tread_mm;
  r.riser_mm = riser_mm;
  r.interval = iv;

  // T_Aim and its gradient in (L, H), Eq. (T_Aim), by autodiff.
  using J2 = ceres::Jet<double, 2>;
  const J2 aim = pro3_target_span_mm(k, J2(tread_mm, 0), J2(riser_mm, 1));
  r.target_span_mm = aim.a;
  r.status = clamp_status(iv, r.target_span_mm);

  // Bounded Ceres problem: minimise 1/2 (T(x) - T_Aim)^2 over x in [lo, hi].
  double x = 0.5 * (iv.lo_mm + iv.hi_mm);
  ceres::Problem::Options popt;
  ceres::Problem problem(popt);
  problem.AddResidualBlock(SpanResidual::Create(k, r.target_span_mm), nullptr, &x);
  problem.SetParameterLowerBound(&x, 0, iv.lo_mm);
  problem.SetParameterUpperBound(&x, 0, iv.hi_mm);
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.minimizer_type = ceres::TRUST_REGION;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.max_num_iterations = 200;
  opt.function_tolerance = 1e-20;
  opt.gradient_tolerance = 1e-22;
  opt.parameter_tolerance = 1e-15;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  opt.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);

  r.solver.algorithm = "ceres levenberg-marquardt, bounded, autodiff residual T(x) - T_Aim";
  r.solver.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  r.solver.termination = ceres::TerminationTypeToString(summary.termination_type);
  const bool ceres_ok = summary.termination_type == ceres::CONVERGENCE;

  bool checked = false;
  if (r.status == RodStatus::Ok) {
    r.extension_mm = x;
    checked = std::fabs(span_at(k, x) - r.target_span_mm) <= 1e-9;
  } else {
    const double bound = r.status == RodStatus::BeyondMaxExtension ? iv.hi_mm : iv.lo_mm;
    checked = std::fabs(x - bound) <= 1e-9;
    r.extension_mm = checked ? bound : x;  // report the bound exactly when Ceres reached it
  }
  r.solver.converged = ceres_ok && checked;

  r.rod_length_mm = k.rod_base_length_mm + r.extension_mm;
  r.achieved_span_mm = span_at(k, r.extension_mm);
  r.residual_mm = r.achieved_span_mm - r.target_span_mm;
  r.d_span_d_extension = pro3_span_derivative(k, r.extension_mm);
  if (r.status == RodStatus::Ok) {
    r.d_extension_d_tread = aim.v[0] / r.d_span_d_extension;
    r.d_extension_d_riser = aim.v[1] / r.d_span_d_extension;
  }
  return r;
}

// Brent's method (roots.hpp) on f(x) = T(x) - target over [lo, hi].
BracketedRoot solve_span_bracketed(const Pro3Linkage& k, const Pro3Interval& iv, double target,
                                   double xtol) {
  BracketedRoot out;
  out.status = clamp_status(iv, target);
  if (out.status == RodStatus::BeyondMaxExtension) {
    out.extension_mm = iv.hi_mm;
    return out;
  }
  if (out.status == RodStatus::BelowMinExtension) {
    out.extension_mm = iv.lo_mm;
    return out;
  }
  const BrentResult r = brent_root([&](double x) { return span_at(k, x) - target; }, iv.lo_mm, iv.hi_mm,
                                   iv.span_lo_mm - target, iv.span_hi_mm - target, xtol);
  out.extension_mm = r.root;
  out.iterations = r.iterations;
  return out;
}

SpanInverse::SpanInverse(const Pro3Linkage& k) : SpanInverse(k, pro3_assembled_interval(k)) {}
SpanInverse::SpanInverse(const Pro3Linkage& k, const Pro3Interval& iv) : k_(k), iv_(iv) {}

double SpanInverse::extension(double target, RodStatus& status) const {
  status = clamp_status(iv_, target);
  if (status == RodStatus::BeyondMaxExtension) return iv_.hi_mm;
  if (status == RodStatus::BelowMinExtension) return iv_.lo_mm;
  double x = pro3_extension_from_span_identity(k_, target);
  if (!(x >= iv_.lo_mm && x <= iv_.hi_mm)) x = std::clamp(std::isfinite(x) ? x : iv_.lo_mm, iv_.lo_mm, iv_.hi_mm);
  const double sqrt3 = std::sqrt(3.0);
  for (int it = 0; it < 8; ++it) {
    const Pro3ChainState<double> s = pro3_chain(k_, x);  // the paper's chain, exact values
    const double f = s.span_mm - target;
    // d(sqrt(3) L5)/dx = sqrt(3) (r1 L3 sin a2 / L5) * (rod / (L1 L2 sin a1)), Eqs. (L5), (alpha1).
    const double dT = sqrt3 * (k_.r1_mm * k_.L3_mm * std::sin(s.alpha2_rad) / s.L5_mm) *
                      (s.rod_mm / (k_.L1_mm * k_.L2_mm * std::sin(s.alpha1_rad)));
    if (!(dT > 0) || !std::isfinite(f)) break;
    const double step = f / dT;
    const double xn = x - step;
    if (!(xn >= iv_.lo_mm && xn <= iv_.hi_mm)) break;
    x = xn;
    if (std::fabs(step) <= 1e-11) return x;
  }
  ++fallbacks_;
  return solve_span_bracketed(k_, iv_, target).extension_mm;
}

}  // namespace wheelleg
