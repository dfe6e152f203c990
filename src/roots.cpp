// Brent's bracketed root search (see roots.hpp).
#include "wheelleg/roots.hpp"

#include <cmath>
#include <limits>

namespace wheelleg {

// R. P. Brent, "Algorithms for Minimization without Derivatives", ch. 4 (zero).
BrentResult brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb, double xtol,
                       int max_iterations) {
  BrentResult out;
  if (fa == 0) return out.root = out.other = a, out;
  if (fb == 0) return out.root = out.other = b, out;
  double c = a, fc = fa, d = b - a, e = d;
  const double eps = std::numeric_limits<double>::epsilon();
  for (int it = 1; it <= max_iterations; ++it) {
    out.iterations = it;
    if ((fb > 0) == (fc > 0)) c = a, fc = fa, d = e = b - a;
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2 * eps * std::fabs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0) break;
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      double p, q, s = fb / fa;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qq = fa / fc, rr = fb / fc;
        p = s * (2 * m * qq * (qq - rr) - (b - a) * (rr - 1));
        q = (qq - 1) * (rr - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      else p = -p;
      if (2 * p < std::min(3 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    if (!std::isfinite(fb)) {
      out.ok = false;
      break;
    }
  }
  out.root = b, out.f_root = fb, out.other = c, out.f_other = fc;
  return out;
}

}  // namespace wheelleg
