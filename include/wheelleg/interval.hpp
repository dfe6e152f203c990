#pragma once
/// @file interval.hpp
/// Verified enclosures for the templated chains: an interval type with outward rounding and a
/// second-order forward-mode derivative type, so that a chain written once on the scalar T
/// (models/pro3_linkage.hpp) gives, over a whole input interval X, intervals that contain
/// every value, first and every second derivative the chain takes on X.
///
///   Interval           [lo, hi] with every operation rounded outwards (each bound moved by
///                      at least one ulp away from the result, two for the library's sin,
///                      cos and acos), so floating-point rounding cannot make an enclosure
///                      too narrow.
///   Taylor2<S>         (value, d/dx, d2/dx2) of a function of one variable, over any scalar
///                      S: double (a point: the exact derivatives, checked against finite
///                      differences in tests/test_interval.cpp) or Interval (an enclosure).
///
/// Failure modes: an operation outside its domain (sqrt of a negative interval, acos of an
/// interval disjoint from [-1, 1], division by an interval containing 0) gives the whole real
/// line [-inf, +inf] or NaN bounds, never a narrower wrong answer; callers test `finite()`
/// and subdivide X. acos and sqrt clip an argument that only overlaps their domain to it (the
/// chain's true arguments lie inside; only the enclosure overshoots), and their derivatives
/// then become unbounded (inf), which again fails `finite()`. No I/O, no allocation.
#include <algorithm>
#include <cmath>
#include <limits>

#include "wheelleg/units.hpp"

namespace wheelleg {

struct Interval {
  double lo = 0, hi = 0;
  Interval() = default;
  Interval(double v) : lo(v), hi(v) {}  // NOLINT: implicit, the chain writes T(2), T(k.L1_mm)
  Interval(double a, double b) : lo(a), hi(b) {}
  static Interval whole() { return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}; }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi) && lo <= hi; }
  double width() const { return hi - lo; }
  double mag() const { return std::max(std::fabs(lo), std::fabs(hi)); }  ///< max |v| over the interval
  bool contains(double v) const { return lo <= v && v <= hi; }
};

namespace interval_detail {
inline double down(double v, int ulps = 1) {
  for (int i = 0; i < ulps; ++i) v = std::nextafter(v, -std::numeric_limits<double>::infinity());
  return v;
}
inline double up(double v, int ulps = 1) {
  for (int i = 0; i < ulps; ++i) v = std::nextafter(v, std::numeric_limits<double>::infinity());
  return v;
}
inline Interval out(double a, double b, int ulps = 1) { return {down(std::min(a, b), ulps), up(std::max(a, b), ulps)}; }
}  // namespace interval_detail

inline Interval hull(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline Interval operator+(const Interval& a, const Interval& b) { return interval_detail::out(a.lo + b.lo, a.hi + b.hi); }
inline Interval operator-(const Interval& a, const Interval& b) { return interval_detail::out(a.lo - b.hi, a.hi - b.lo); }
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return interval_detail::out(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
}
inline Interval operator/(const Interval& a, const Interval& b) {
  if (b.lo <= 0 && b.hi >= 0) return Interval::whole();
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return interval_detail::out(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
}
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) { return a = a * b; }
/// x^2, never negative (tighter than x * x when x contains 0).
inline Interval sqr(const Interval& a) {
  const double l = std::fabs(a.lo), h = std::fabs(a.hi);
  const double top = interval_detail::up(std::max(l, h) * std::max(l, h));
  if (a.lo <= 0 && a.hi >= 0) return {0.0, top};
  return {interval_detail::down(std::min(l, h) * std::min(l, h)), top};
}
inline Interval sqrt(const Interval& a) {
  if (a.hi < 0 || std::isnan(a.lo) || std::isnan(a.hi)) return {std::nan(""), std::nan("")};
  return {a.lo <= 0 ? 0.0 : interval_detail::down(std::sqrt(a.lo)), interval_detail::up(std::sqrt(a.hi))};
}
/// cos over [lo, hi]: the end values and every extremum (k pi) inside.
inline Interval cos(const Interval& a) {
  if (!a.finite()) return Interval::whole();
  if (a.hi - a.lo >= 2 * kPi) return {-1.0, 1.0};
  double lo = std::min(std::cos(a.lo), std::cos(a.hi)), hi = std::max(std::cos(a.lo), std::cos(a.hi));
  // Multiples of pi inside (with a margin: a multiple within rounding of an end counts).
  const double k0 = std::ceil(interval_detail::down(a.lo / kPi, 4)), k1 = std::floor(interval_detail::up(a.hi / kPi, 4));
  for (double k = k0; k <= k1; k += 1) (std::fmod(std::fabs(k), 2.0) == 0 ? hi : lo) = std::fmod(std::fabs(k), 2.0) == 0 ? 1.0 : -1.0;
  return {std::max(-1.0, interval_detail::down(lo, 2)), std::min(1.0, interval_detail::up(hi, 2))};
}
inline Interval sin(const Interval& a) {
  if (!a.finite()) return Interval::whole();
  if (a.hi - a.lo >= 2 * kPi) return {-1.0, 1.0};
  double lo = std::min(std::sin(a.lo), std::sin(a.hi)), hi = std::max(std::sin(a.lo), std::sin(a.hi));
  // Extrema at pi/2 + k pi: k even a maximum, odd a minimum.
  const double k0 = std::ceil(interval_detail::down((a.lo - kPi / 2) / kPi, 4)),
               k1 = std::floor(interval_detail::up((a.hi - kPi / 2) / kPi, 4));
  for (double k = k0; k <= k1; k += 1) (std::fmod(std::fabs(k), 2.0) == 0 ? hi : lo) = std::fmod(std::fabs(k), 2.0) == 0 ? 1.0 : -1.0;
  return {std::max(-1.0, interval_detail::down(lo, 2)), std::min(1.0, interval_detail::up(hi, 2))};
}
/// acos on the part of the argument inside [-1, 1] (decreasing).
inline Interval acos(const Interval& a) {
  if (a.hi < -1 || a.lo > 1 || std::isnan(a.lo) || std::isnan(a.hi)) return {std::nan(""), std::nan("")};
  const double l = std::max(-1.0, a.lo), h = std::min(1.0, a.hi);
  return {std::max(0.0, interval_detail::down(std::acos(h), 2)), interval_detail::up(std::acos(l), 2)};
}

/// Value and first two derivatives of a function of one variable x, over the scalar S.
template <typename S>
struct Taylor2 {
  S v{}, d1{}, d2{};
  Taylor2() = default;
  Taylor2(double c) : v(S(c)), d1(S(0.0)), d2(S(0.0)) {}  // NOLINT: implicit, like a Jet's scalar
  Taylor2(const S& value, const S& first, const S& second) : v(value), d1(first), d2(second) {}
  /// The variable itself: x over X, dx/dx = 1.
  static Taylor2 variable(const S& x) { return {x, S(1.0), S(0.0)}; }
};

namespace interval_detail {
inline double sq(double x) { return x * x; }
inline Interval sq(const Interval& x) { return sqr(x); }
/// f(u) from f, f', f'' at u: (f, f' u', f'' u'^2 + f' u'').
template <typename S>
Taylor2<S> chain(const Taylor2<S>& u, const S& f, const S& f1, const S& f2) {
  return {f, f1 * u.d1, f2 * sq(u.d1) + f1 * u.d2};
}
}  // namespace interval_detail

template <typename S>
Taylor2<S> operator+(const Taylor2<S>& a, const Taylor2<S>& b) { return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2}; }
template <typename S>
Taylor2<S> operator-(const Taylor2<S>& a, const Taylor2<S>& b) { return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2}; }
template <typename S>
Taylor2<S> operator-(const Taylor2<S>& a) { return {-a.v, -a.d1, -a.d2}; }
template <typename S>
Taylor2<S> operator*(const Taylor2<S>& a, const Taylor2<S>& b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + S(2.0) * (a.d1 * b.d1) + a.v * b.d2};
}
/// w = a / b: w' = (a' - w b') / b, w'' = (a'' - 2 w' b' - w b'') / b.
template <typename S>
Taylor2<S> operator/(const Taylor2<S>& a, const Taylor2<S>& b) {
  const S w = a.v / b.v;
  const S w1 = (a.d1 - w * b.d1) / b.v;
  const S w2 = (a.d2 - S(2.0) * (w1 * b.d1) - w * b.d2) / b.v;
  return {w, w1, w2};
}
template <typename S>
Taylor2<S> sqrt(const Taylor2<S>& u) {
  using std::sqrt;
  const S r = sqrt(u.v);
  return interval_detail::chain(u, r, S(0.5) / r, S(-0.25) / (r * u.v));
}
template <typename S>
Taylor2<S> cos(const Taylor2<S>& u) {
  using std::cos;
  using std::sin;
  const S c = cos(u.v);
  return interval_detail::chain(u, c, -sin(u.v), -c);
}
template <typename S>
Taylor2<S> sin(const Taylor2<S>& u) {
  using std::cos;
  using std::sin;
  const S s = sin(u.v);
  return interval_detail::chain(u, s, cos(u.v), -s);
}
/// acos' = -1 / sqrt(1 - u^2), acos'' = -u / (1 - u^2)^(3/2).
template <typename S>
Taylor2<S> acos(const Taylor2<S>& u) {
  using std::acos;
  using std::sqrt;
  const S one_minus = S(1.0) - interval_detail::sq(u.v);
  const S root = sqrt(one_minus);
  return interval_detail::chain(u, acos(u.v), S(-1.0) / root, -(u.v / (root * one_minus)));
}

}  // namespace wheelleg
