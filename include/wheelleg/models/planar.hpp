#pragma once
/// @file planar.hpp
/// Minimal exact planar geometry for the SWhegPro3 wheel and the stair: 2-D vectors,
/// rotations, circular arcs and straight segments. Lengths in mm, angles in radians.
/// No I/O; everything is header-only and constexpr-free plain double arithmetic.
#include <cmath>

namespace wheelleg::planar {

/// A point or vector in the plane, mm.
struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the 3-D cross product.
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// Length (sqrt of the sum of squares: the climb's coordinates are far from overflow, and
/// std::hypot costs several times more in the event searches).
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
/// Unit vector at angle `a_rad` from +x.
inline Vec2 unit(double a_rad) { return {std::cos(a_rad), std::sin(a_rad)}; }
/// `v` rotated counter-clockwise by the angle whose cosine and sine are `c` and `s`.
inline Vec2 rotate_cs(Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
/// `v` rotated counter-clockwise by `a_rad`.
inline Vec2 rotate(Vec2 v, double a_rad) { return rotate_cs(v, std::cos(a_rad), std::sin(a_rad)); }
/// `v` rotated counter-clockwise by 90 degrees.
inline Vec2 perp(Vec2 v) { return {-v.y, v.x}; }

/// Angle `a_rad` reduced to [0, 2 pi).
inline double wrap_2pi(double a_rad) {
  const double two_pi = 2.0 * 3.14159265358979323846;
  double r = std::fmod(a_rad, two_pi);
  if (r < 0) r += two_pi;
  return r;
}

/// Circular arc: centre, radius, and the counter-clockwise angular range
/// [start_rad, start_rad + sweep_rad] (sweep_rad >= 0) measured at the centre from +x.
struct Arc {
  Vec2 centre;
  double radius_mm = 0;
  double start_rad = 0;
  double sweep_rad = 0;
  Vec2 point_at(double angle_rad) const { return centre + radius_mm * unit(angle_rad); }
  Vec2 start_point() const { return point_at(start_rad); }
  Vec2 end_point() const { return point_at(start_rad + sweep_rad); }
  /// Offset of direction `angle_rad` into the arc's range, in [0, 2 pi): the direction
  /// lies on the arc when the offset is <= sweep_rad.
  double offset_of(double angle_rad) const { return wrap_2pi(angle_rad - start_rad); }
  bool contains_angle(double angle_rad, double tol_rad = 0) const {
    const double o = offset_of(angle_rad);
    return o <= sweep_rad + tol_rad || o >= 2.0 * 3.14159265358979323846 - tol_rad;
  }
};

/// Straight segment from `a` to `b`.
struct Segment {
  Vec2 a, b;
  double length_mm() const { return norm(b - a); }
};

/// Distance from point `p` to segment `s`, mm.
inline double distance(Vec2 p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double l2 = dot(d, d);
  double t = l2 > 0 ? dot(p - s.a, d) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return norm(p - (s.a + t * d));
}

/// Distance from point `p` to arc `c`, mm: to the nearest point of the arc itself.
inline double distance(Vec2 p, const Arc& c) {
  const Vec2 d = p - c.centre;
  const double r = norm(d);
  if (r > 0 && c.contains_angle(std::atan2(d.y, d.x))) return std::fabs(r - c.radius_mm);
  return std::fmin(norm(p - c.start_point()), norm(p - c.end_point()));
}

}  // namespace wheelleg::planar

namespace wheelleg::planar {

/// Distance between segment `s` and arc `c`, mm (0 when they cross).
inline double distance(const Segment& s, const Arc& c) {
  double best = std::fmin(distance(c.start_point(), s), distance(c.end_point(), s));
  best = std::fmin(best, std::fmin(distance(s.a, c), distance(s.b, c)));
  const Vec2 d = s.b - s.a;
  const double len = norm(d);
  if (len <= 0) return best;
  const Vec2 e = (1.0 / len) * d;
  // Foot of the perpendicular from the centre onto the segment's line.
  const double t = dot(c.centre - s.a, e);
  const Vec2 foot = s.a + t * e;
  const double h = norm(c.centre - foot);
  if (h < c.radius_mm) {
    // The circle crosses the line at foot +- w e.
    const double w = std::sqrt(c.radius_mm * c.radius_mm - h * h);
    for (double sgn : {-1.0, 1.0}) {
      const double tt = t + sgn * w;
      const Vec2 p = s.a + tt * e;
      if (tt >= 0 && tt <= len && c.contains_angle(std::atan2(p.y - c.centre.y, p.x - c.centre.x)))
        return 0.0;
    }
  } else if (t >= 0 && t <= len && h > 0) {
    // Nearest point of the circle to the line.
    const Vec2 dir = (1.0 / h) * (foot - c.centre);
    if (c.contains_angle(std::atan2(dir.y, dir.x))) best = std::fmin(best, h - c.radius_mm);
  }
  return best;
}

}  // namespace wheelleg::planar

namespace wheelleg::planar {

/// Largest x of the points of arc `c` with y in [y0, y1]; false when there are none.
inline bool max_x_in_band(const Arc& c, double y0, double y1, double& out) {
  bool any = false;
  auto take = [&](Vec2 p) {
    if (p.y >= y0 && p.y <= y1 && (!any || p.x > out)) { out = p.x; any = true; }
  };
  take(c.start_point());
  take(c.end_point());
  if (c.contains_angle(0.0)) take(c.point_at(0.0));
  for (double y : {y0, y1}) {
    const double s = (y - c.centre.y) / c.radius_mm;
    if (s < -1 || s > 1) continue;
    const double a = std::asin(s);
    for (double ang : {a, 3.14159265358979323846 - a})
      if (c.contains_angle(ang)) take(c.point_at(ang));
  }
  return any;
}

/// Largest x of the points of segment `s` with y in [y0, y1]; false when there are none.
inline bool max_x_in_band(const Segment& s, double y0, double y1, double& out) {
  bool any = false;
  auto take = [&](Vec2 p) {
    if (p.y >= y0 && p.y <= y1 && (!any || p.x > out)) { out = p.x; any = true; }
  };
  take(s.a);
  take(s.b);
  const double dy = s.b.y - s.a.y;
  if (dy != 0) {
    for (double y : {y0, y1}) {
      const double t = (y - s.a.y) / dy;
      if (t >= 0 && t <= 1) take(s.a + t * (s.b - s.a));
    }
  }
  return any;
}

}  // namespace wheelleg::planar
