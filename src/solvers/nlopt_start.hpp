#pragma once
// One start of a bounded one-dimensional NLopt multistart, the single home of the pattern
// (the plan's rod extension, climb_plan.cpp; the wheelbase, wheelbase.cpp). Private to the
// solvers layer.
#include <nlopt.hpp>

#include <vector>

namespace wheelleg::detail {

struct Start1d {
  double x = 0, f = 0;
  int code = 0;         ///< nlopt::result; -4 (roundoff limited) keeps the last point
  int evaluations = 0;  ///< NLopt's own count (opt.get_numevals())
};

/// Minimises f (with `data`) over [lo, hi] from x0 with `algorithm`, the initial step, the
/// absolute x tolerance and the evaluation cap. A roundoff-limited stop returns code -4 and f
/// evaluated once more at the point NLopt stopped on.
inline Start1d bounded_start_1d(nlopt::algorithm algorithm, nlopt::vfunc f, void* data, double lo, double hi,
                                double x0, double step, double xtol, int maxeval) {
  nlopt::opt opt(algorithm, 1);
  opt.set_lower_bounds(std::vector<double>{lo});
  opt.set_upper_bounds(std::vector<double>{hi});
  opt.set_min_objective(f, data);
  opt.set_xtol_abs(xtol);
  opt.set_maxeval(maxeval);
  opt.set_initial_step(std::vector<double>{step});
  std::vector<double> x{x0};
  Start1d s;
  try {
    s.code = static_cast<int>(opt.optimize(x, s.f));
  } catch (const nlopt::roundoff_limited&) {
    s.code = -4;
    std::vector<double> unused_grad;
    s.f = f(x, unused_grad, data);
  }
  s.x = x[0];
  s.evaluations = opt.get_numevals();
  return s;
}

}  // namespace wheelleg::detail
