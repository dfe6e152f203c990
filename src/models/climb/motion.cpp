// Phase-by-phase motion of the climbing wheel. See climb/motion.hpp.
#include "wheelleg/models/climb/motion.hpp"

#include <cmath>

namespace wheelleg {

using planar::Vec2;

std::string ContactInfo::kind() const { return to_string(wheel_part) + "_on_" + to_string(stair_part); }

std::string to_string(MotionKind m) {
  switch (m) {
    case MotionKind::Pivot: return "pivot";
    case MotionKind::Roll: return "roll";
    case MotionKind::DoubleSlide: return "double_slide";
    case MotionKind::Drop: return "drop";
  }
  return "?";
}

SlideConstraint slide_constraint(const climb::Scene& s, const climb::ContactPair& p) {
  using climb::PairKind;
  SlideConstraint c;
  const auto ix = [](int i) { return static_cast<std::size_t>(i); };
  switch (p.kind) {
    case PairKind::VertexLine: {
      const auto& q = s.stair.segs[ix(p.stair)];
      c.kind = SlideConstraint::Kind::Line;
      c.b = s.wheel.vertices[ix(p.wheel)].b;
      c.n = q.n;
      c.offset = planar::dot(q.n, q.seg.a);
      break;
    }
    case PairKind::CircleLine: {
      const auto& q = s.stair.segs[ix(p.stair)];
      c.kind = SlideConstraint::Kind::Line;
      c.b = s.wheel.arcs[ix(p.wheel)].centre;
      c.n = q.n;
      c.offset = planar::dot(q.n, q.seg.a) + s.wheel.arcs[ix(p.wheel)].radius_mm;
      break;
    }
    case PairKind::CornerCircle:
      c.kind = SlideConstraint::Kind::Circle;
      c.b = s.wheel.arcs[ix(p.wheel)].centre;
      c.K = s.stair.corners[ix(p.stair)].p;
      c.radius = s.wheel.arcs[ix(p.wheel)].radius_mm;
      break;
    case PairKind::CornerLine:
      c.kind = SlideConstraint::Kind::Link;
      c.b = s.wheel.links[ix(p.wheel)].a;
      c.e = s.wheel.links[ix(p.wheel)].b - c.b;
      c.K = s.stair.corners[ix(p.stair)].p;
      break;
  }
  return c;
}

namespace {
// A constraint at angle theta as a line a . hub = rhs, or a circle |hub - m| = r.
struct Form {
  bool circle = false;
  Vec2 a;
  double rhs = 0;
  Vec2 m;
  double r = 0;
};
// The constraint at the wheel angle whose cosine and sine are cs, sn.
Form form_at(const SlideConstraint& c, double cs, double sn) {
  Form f;
  switch (c.kind) {
    case SlideConstraint::Kind::Line:
      f.a = c.n;
      f.rhs = c.offset - planar::dot(c.n, planar::rotate_cs(c.b, cs, sn));
      break;
    case SlideConstraint::Kind::Circle:
      f.circle = true;
      f.m = c.K - planar::rotate_cs(c.b, cs, sn);
      f.r = c.radius;
      break;
    case SlideConstraint::Kind::Link: {
      const Vec2 e = planar::rotate_cs(c.e, cs, sn);
      f.a = planar::perp(e);
      f.rhs = planar::dot(f.a, c.K - planar::rotate_cs(c.b, cs, sn));
      break;
    }
  }
  return f;
}
Form form_at(const SlideConstraint& c, double theta) { return form_at(c, std::cos(theta), std::sin(theta)); }

// Both intersections of a line and a circle, or two circles; false when none.
bool intersections(const Form& p, const Form& q, Vec2& x0, Vec2& x1, Vec2& axis_from, Vec2& axis_dir) {
  if (!p.circle && !q.circle) return false;
  if (p.circle && q.circle) {
    const Vec2 d = q.m - p.m;
    const double D = planar::norm(d);
    if (!(D > 1e-12)) return false;
    const double a = (p.r * p.r - q.r * q.r + D * D) / (2 * D);
    const double h2 = p.r * p.r - a * a;
    if (h2 < 0) return false;
    const Vec2 u = (1.0 / D) * d, base = p.m + a * u, w = std::sqrt(h2) * planar::perp(u);
    x0 = base + w, x1 = base - w;
    axis_from = p.m, axis_dir = u;
    return true;
  }
  const Form& L = p.circle ? q : p;
  const Form& C = p.circle ? p : q;
  const double an = planar::norm(L.a);
  const Vec2 u = (1.0 / an) * L.a;
  const double dist = (L.rhs - planar::dot(L.a, C.m)) / an;
  const double w2 = C.r * C.r - dist * dist;
  if (w2 < 0) return false;
  const Vec2 foot = C.m + dist * u, t = planar::perp(u), w = std::sqrt(w2) * t;
  x0 = foot + w, x1 = foot - w;
  axis_from = foot, axis_dir = u;
  return true;
}
}  // namespace

bool solve_slide_hub(const std::array<SlideConstraint, 2>& c, double theta, int branch, Vec2& hub) {
  return solve_slide_hub(c, std::cos(theta), std::sin(theta), branch, hub);
}

bool solve_slide_hub(const std::array<SlideConstraint, 2>& c, double cos_theta, double sin_theta, int branch, Vec2& hub) {
  const Form p = form_at(c[0], cos_theta, sin_theta), q = form_at(c[1], cos_theta, sin_theta);
  if (!p.circle && !q.circle) {
    const double det = planar::cross(p.a, q.a);
    if (std::fabs(det) < 1e-12) return false;
    hub = {(p.rhs * q.a.y - q.rhs * p.a.y) / det, (p.a.x * q.rhs - q.a.x * p.rhs) / det};
    return true;
  }
  Vec2 x0, x1, from, dir;
  if (!intersections(p, q, x0, x1, from, dir)) return false;
  hub = branch >= 0 ? x0 : x1;
  return true;
}

int branch_of(const std::array<SlideConstraint, 2>& c, double theta, Vec2 hub) {
  const Form p = form_at(c[0], theta), q = form_at(c[1], theta);
  Vec2 x0, x1, from, dir;
  if (!intersections(p, q, x0, x1, from, dir)) return 1;
  return planar::norm(hub - x0) <= planar::norm(hub - x1) ? 1 : -1;
}

PhasePose pose_at(const ClimbPhase& ph, double d) {
  PhasePose p;
  p.theta_rad = ph.motion == MotionKind::Drop ? ph.theta_start_rad : ph.theta_start_rad - d;
  p.cos_theta = std::cos(p.theta_rad);
  p.sin_theta = std::sin(p.theta_rad);
  switch (ph.motion) {
    case MotionKind::Pivot:
      p.hub = ph.pivot + planar::rotate(ph.hub_start - ph.pivot, -d);
      p.ic = ph.pivot;
      break;
    case MotionKind::Roll: {
      const double r = ph.roll_radius_mm;
      const Vec2 c = ph.roll_centre_start + (r * d) * ph.roll_dir;
      p.hub = c - planar::rotate_cs(ph.arc_centre_body, p.cos_theta, p.sin_theta);
      p.ic = c - r * planar::perp(ph.roll_dir);
      break;
    }
    case MotionKind::DoubleSlide:
      if (!solve_slide_hub(ph.constraints, p.cos_theta, p.sin_theta, ph.branch, p.hub)) p.hub = ph.hub_start;
      p.ic = p.hub;
      break;
    case MotionKind::Drop:
      p.hub = ph.hub_start + d * ph.drop_dir;
      p.ic = p.hub;
      break;
  }
  return p;
}

}  // namespace wheelleg
