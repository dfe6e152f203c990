#pragma once
/// @file roots.hpp
/// Brent's bracketed root search (R. P. Brent, "Algorithms for Minimization without
/// Derivatives", Prentice-Hall 1973, ch. 4): inverse quadratic interpolation, secant and
/// bisection steps, never leaving the bracket. One home for the toolkit's bracketed solves
/// (solvers/rod_length.hpp's cross-check, models/periodic_orbit.hpp's fixed points).
#include <functional>

namespace wheelleg {

struct BrentResult {
  double root = 0;        ///< the last iterate b (f(b) closest to 0 of the bracket ends)
  double other = 0;       ///< the other end c of the final bracket [b, c] (or [c, b])
  double f_root = 0, f_other = 0;
  int iterations = 0;
  bool ok = true;         ///< false when f returned a non-finite value inside the bracket
};

/// Root of f in [a, b] with f(a) = fa and f(b) = fb of opposite signs (or one of them 0), to
/// xtol (plus 2 eps |b|). At most `max_iterations` evaluations of f. A non-finite f inside
/// the bracket stops the search with ok = false (the caller treats the bracket as broken).
BrentResult brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double xtol,
                       int max_iterations = 200);

}  // namespace wheelleg
