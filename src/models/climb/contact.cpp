// The climb's contact model: pair geometry, kinematics and the quasi-static force balance
// of one wheel (docs/paper-notes.md §15). See climb/contact.hpp.
#include "wheelleg/models/climb/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wheelleg/units.hpp"

namespace wheelleg {

std::string to_string(WheelPart p) {
  switch (p) {
    case WheelPart::Tip: return "tip";
    case WheelPart::Root: return "root";
    case WheelPart::Hub: return "hub";
    case WheelPart::Arc: return "arc";
    case WheelPart::Link: return "link";
  }
  return "?";
}

namespace climb {

using planar::Vec2;

namespace {
constexpr double kSegTol_mm = 1e-7;
constexpr double kArcTol_rad = 1e-9;
}  // namespace

WheelFeatures wheel_features(const Pro3Wheel& w) {
  WheelFeatures b;
  const bool plate = w.hub_radius_mm > 0;
  // Without a hub plate the links meet at the hub centre, a vertex of the outline.
  if (!plate) b.vertices.push_back({{0, 0}, WheelPart::Hub, 0, -1});
  for (int k = 0; k < static_cast<int>(w.spokes.size()); ++k) {
    const auto& s = w.spokes[ix(k)];
    b.vertices.push_back({s.tip, WheelPart::Tip, k, k});
    b.vertices.push_back({s.root, WheelPart::Root, k, k});
    b.arcs.push_back(s.arc);
    b.arc_owner.push_back({WheelPart::Arc, k});
    b.links.push_back(s.link);
    b.link_len.push_back(planar::norm(s.link.b - s.link.a));
    b.link_owner.push_back({WheelPart::Link, k});
  }
  if (plate) {
    planar::Arc hub;
    hub.radius_mm = w.hub_radius_mm;
    hub.sweep_rad = 2 * kPi;
    b.arcs.push_back(hub);
    b.arc_owner.push_back({WheelPart::Hub, -1});
  }
  b.r_max = w.max_radius_mm;
  b.reach_mm = b.r_max;
  for (const auto& a : b.arcs) {
    b.arc_start.push_back(a.start_point()), b.arc_end.push_back(a.end_point());
    b.arc_start_dir.push_back(planar::unit(a.start_rad)), b.arc_end_dir.push_back(planar::unit(a.start_rad + a.sweep_rad));
  }
  for (const auto& a : b.arcs) b.reach_mm = std::max(b.reach_mm, planar::norm(a.centre));
  b.spoke_count = static_cast<int>(w.spokes.size());
  return b;
}

bool WheelFeatures::closed_arc(int k) const { return arcs[ix(k)].sweep_rad >= 2 * kPi - 1e-12; }

// With cs = sin(angle from the start to d) and ce = sin(angle from d to the end), both times
// |d|: an arc of sweep <= pi is {cs >= 0} and {ce >= 0}, a longer one {cs >= 0} or {ce >= 0}.
// Clear of both by |d| sin(1e-7) (the margin >> tol_rad and round-off), the answer is that of
// the offset test; else the offset test itself.
bool WheelFeatures::arc_covers(int k, planar::Vec2 d, double tol_rad) const {
  const planar::Arc& a = arcs[ix(k)];
  // |x| > m = 1e-7 |d| as x^2 > 1e-14 |d|^2 (no square root).
  const double m2 = 1e-14 * planar::dot(d, d);
  const double cs = planar::cross(arc_start_dir[ix(k)], d), ce = planar::cross(d, arc_end_dir[ix(k)]);
  const bool cs_in = cs > 0 && cs * cs > m2, cs_out = cs < 0 && cs * cs > m2;
  const bool ce_in = ce > 0 && ce * ce > m2, ce_out = ce < 0 && ce * ce > m2;
  if (a.sweep_rad <= kPi) {
    if (cs_in && ce_in) return true;
    if (cs_out || ce_out) return false;
  } else {
    if (cs_in || ce_in) return true;
    if (cs_out && ce_out) return false;
  }
  return a.contains_angle(std::atan2(d.y, d.x), tol_rad);
}


double Scene::gap(const WheelPose& p, const ContactPair& c) const {
  switch (c.kind) {
    case PairKind::VertexLine: {
      const auto& q = stair.segs[ix(c.stair)];
      return planar::dot(q.n, to_world(p, wheel.vertices[ix(c.wheel)].b) - q.seg.a);
    }
    case PairKind::CircleLine: {
      const auto& q = stair.segs[ix(c.stair)];
      const auto& arc = wheel.arcs[ix(c.wheel)];
      return planar::dot(q.n, to_world(p, arc.centre) - q.seg.a) - arc.radius_mm;
    }
    case PairKind::CornerCircle: {
      const Vec2 kb = to_body(p, stair.corners[ix(c.stair)].p);
      const auto& arc = wheel.arcs[ix(c.wheel)];
      return c.side * (planar::norm(kb - arc.centre) - arc.radius_mm);
    }
    case PairKind::CornerLine: {
      const Vec2 kb = to_body(p, stair.corners[ix(c.stair)].p);
      const planar::Segment& l = wheel.links[ix(c.wheel)];
      return c.side * (planar::cross(l.b - l.a, kb - l.a) / wheel.link_len[ix(c.wheel)]);
    }
  }
  return kInf;
}

double Scene::watch_gap(const WheelPose& p, const ContactPair& c) const {
  if (c.kind != PairKind::CircleLine) return gap(p, c);
  const auto& q = stair.segs[ix(c.stair)];
  const Vec2 dir = planar::rotate_cs(-1.0 * q.n, p.cos_theta, -p.sin_theta);  // towards the line, body frame
  if (wheel.arc_covers(c.wheel, dir)) return gap(p, c);
  return std::min(planar::dot(q.n, to_world(p, wheel.arc_start[ix(c.wheel)]) - q.seg.a),
                  planar::dot(q.n, to_world(p, wheel.arc_end[ix(c.wheel)]) - q.seg.a));
}

bool Scene::valid(const WheelPose& p, const ContactPair& c) const {
  auto in_seg = [](const StairSeg& q, Vec2 w) {
    const double t = planar::dot(q.e, w - q.seg.a);
    return t >= -kSegTol_mm && t <= q.len + kSegTol_mm;
  };
  switch (c.kind) {
    case PairKind::VertexLine:
      return in_seg(stair.segs[ix(c.stair)], to_world(p, wheel.vertices[ix(c.wheel)].b));
    case PairKind::CircleLine: {
      const auto& q = stair.segs[ix(c.stair)];
      const auto& arc = wheel.arcs[ix(c.wheel)];
      if (!in_seg(q, to_world(p, arc.centre) - arc.radius_mm * q.n)) return false;
      const Vec2 dir = planar::rotate_cs(-1.0 * q.n, p.cos_theta, -p.sin_theta);
      return wheel.arc_covers(c.wheel, dir, kArcTol_rad);
    }
    case PairKind::CornerCircle: {
      const Vec2 d = to_body(p, stair.corners[ix(c.stair)].p) - wheel.arcs[ix(c.wheel)].centre;
      return wheel.arc_covers(c.wheel, d, kArcTol_rad);
    }
    case PairKind::CornerLine: {
      const Vec2 kb = to_body(p, stair.corners[ix(c.stair)].p);
      const planar::Segment& link = wheel.links[ix(c.wheel)];
      const double l = wheel.link_len[ix(c.wheel)];
      const double t = planar::dot(link.b - link.a, kb - link.a) / l;
      return t >= -kSegTol_mm && t <= l + kSegTol_mm;
    }
  }
  return false;
}

Scene::Frame Scene::frame(const WheelPose& p, const ContactPair& c) const {
  Frame f;
  switch (c.kind) {
    case PairKind::VertexLine:
      f.point = to_world(p, wheel.vertices[ix(c.wheel)].b);
      f.normal = stair.segs[ix(c.stair)].n;
      break;
    case PairKind::CircleLine:
      f.normal = stair.segs[ix(c.stair)].n;
      f.point = to_world(p, wheel.arcs[ix(c.wheel)].centre) - wheel.arcs[ix(c.wheel)].radius_mm * f.normal;
      break;
    case PairKind::CornerCircle: {
      f.point = stair.corners[ix(c.stair)].p;
      const Vec2 d = f.point - to_world(p, wheel.arcs[ix(c.wheel)].centre);
      // The corner pushes the arc away from itself: towards the centre when it lies outside.
      f.normal = (-static_cast<double>(c.side) / planar::norm(d)) * d;
      break;
    }
    case PairKind::CornerLine: {
      f.point = stair.corners[ix(c.stair)].p;
      const planar::Segment& link = wheel.links[ix(c.wheel)];
      const Vec2 e = planar::rotate_cs(link.b - link.a, p.cos_theta, p.sin_theta);
      f.normal = (-static_cast<double>(c.side) / planar::norm(e)) * planar::perp(e);
      break;
    }
  }
  f.tangent = {f.normal.y, -f.normal.x};
  return f;
}

StairPart Scene::stair_part(const ContactPair& c) const {
  if (c.kind == PairKind::CornerCircle || c.kind == PairKind::CornerLine) return StairPart::Nosing;
  return stair.segs[ix(c.stair)].part;
}
int Scene::stair_step(const ContactPair& c) const {
  if (c.kind == PairKind::CornerCircle || c.kind == PairKind::CornerLine) return stair.corners[ix(c.stair)].step;
  return stair.segs[ix(c.stair)].step;
}
WheelPart Scene::wheel_part(const ContactPair& c) const {
  switch (c.kind) {
    case PairKind::VertexLine: return wheel.vertices[ix(c.wheel)].part;
    case PairKind::CircleLine:
    case PairKind::CornerCircle: return wheel.arc_owner[ix(c.wheel)].part;
    case PairKind::CornerLine: return wheel.link_owner[ix(c.wheel)].part;
  }
  return WheelPart::Hub;
}
int Scene::spoke(const ContactPair& c) const {
  switch (c.kind) {
    case PairKind::VertexLine: return wheel.vertices[ix(c.wheel)].spoke;
    case PairKind::CircleLine:
    case PairKind::CornerCircle: return wheel.arc_owner[ix(c.wheel)].spoke;
    case PairKind::CornerLine: return wheel.link_owner[ix(c.wheel)].spoke;
  }
  return -1;
}
std::string Scene::kind(const ContactPair& c) const {
  return to_string(wheel_part(c)) + "_on_" + to_string(stair_part(c));
}

// ---------------------------------------------------------------- kinematics

// Rigid body turning at omega = -1: u(point) = v + omega perp(point - hub).
Vec2 point_velocity(Vec2 hub, Vec2 v, Vec2 point) { return v - planar::perp(point - hub); }

Vec2 stick_velocity(Vec2 hub, Vec2 contact) { return planar::perp(contact - hub); }

bool double_slide_velocity(Vec2 hub, const Scene::Frame& a, const Scene::Frame& b, Vec2& v) {
  // n_i . v = n_i . perp(c_i - hub), two equations in v.
  const double det = planar::cross(a.normal, b.normal);
  if (std::fabs(det) < 1e-9) return false;
  const double ra = planar::dot(a.normal, planar::perp(a.point - hub));
  const double rb = planar::dot(b.normal, planar::perp(b.point - hub));
  v = {(ra * b.normal.y - rb * a.normal.y) / det, (a.normal.x * rb - b.normal.x * ra) / det};
  return true;
}

// ---------------------------------------------------------------- statics

WheelLoads pro3_wheel_loads(const Robot& r, double slope_rad, double wheelbase_mm, double mu) {
  if (!std::isfinite(slope_rad) || !(wheelbase_mm > 0) || !std::isfinite(wheelbase_mm))
    throw std::invalid_argument("pro3_wheel_loads: slope must be finite and the wheelbase > 0");
  const double g = kGravity_m_s2;
  const int n = std::max(2, r.specs.drive_motor_count);
  const double per_axle = static_cast<double>(n) / 2.0;
  const double sprung_kg = std::max(0.0, r.specs.total_mass_kg - n * r.specs.module_mass_kg);
  const double shift = r.mass.cog_height_above_hub_line_mm * std::tan(slope_rad) / wheelbase_mm;
  const double front = std::clamp(0.5 - shift, 0.0, 1.0), rear = 1.0 - front;
  const double w_front = (sprung_kg * front / per_axle + r.specs.module_mass_kg) * g;
  const double w_rear = (sprung_kg * rear / per_axle + r.specs.module_mass_kg) * g;
  WheelLoads L;
  L.mu = mu > 0 ? mu : r.contact.friction_coefficient;
  L.torque_limit_nmm = 1000.0 * r.drive.motor_torque_constant_nm_per_a * r.drive.motor_current_limit_a *
                       r.drive.reduction_ratio * r.drive.belt_ratio * r.drive.gearbox_efficiency;
  L.cases = {{"front", w_front, L.mu * w_rear}, {"rear", w_rear, L.mu * w_front}};
  return L;
}

namespace {
// Intersection of {P : alpha P <= beta} with [lo, hi].
void clip(double alpha, double beta, double& lo, double& hi) {
  if (std::fabs(alpha) < 1e-15) {
    if (beta < 0) lo = kInf, hi = -kInf;
    return;
  }
  const double b = beta / alpha;
  if (alpha > 0) hi = std::min(hi, b);
  else lo = std::max(lo, b);
}
double closest_to_zero(double lo, double hi) { return lo > 0 ? lo : (hi < 0 ? hi : 0.0); }
}  // namespace

// Section "Wheelbase Identification" assumes no slip; here the no-slip contact is kept only
// while Coulomb friction can carry it: F = (-P, W) must lie in the contact's friction cone.
ForceBalance stick_balance(Vec2 hub, const Scene::Frame& c, double mu, const LoadCase& load) {
  const double W = load.weight_n, Pm = load.push_limit_n;
  const Vec2 n = c.normal, t = c.tangent;
  // F.n = W n_y - P n_x, F.t = W t_y - P t_x; |F.t| <= mu F.n.
  double lo = -Pm, hi = Pm;
  clip(-t.x + mu * n.x, mu * W * n.y - W * t.y, lo, hi);
  clip(t.x + mu * n.x, mu * W * n.y + W * t.y, lo, hi);
  ForceBalance b;
  b.margin_n = hi - lo;
  auto ratio_at = [&](double P) {
    const double fn = W * n.y - P * n.x, ft = W * t.y - P * t.x;
    return fn > 0 ? std::fabs(ft) / (mu * fn) : kInf;
  };
  // Least reachable ratio: at F parallel to n if that push is allowed, else at an end.
  double need = std::min(ratio_at(-Pm), ratio_at(Pm));
  if (std::fabs(n.y) > 1e-15) {
    const double p0 = -W * n.x / n.y;
    if (std::fabs(p0) <= Pm) need = std::min(need, ratio_at(p0));
  }
  b.needed_ratio = need;
  if (!(lo <= hi)) return b;
  b.push_n = closest_to_zero(lo, hi);
  const Vec2 F{-b.push_n, W};
  b.normal_n[0] = planar::dot(F, n);
  if (!(b.normal_n[0] > 0)) return b;
  b.friction_ratio = ratio_at(b.push_n);
  b.torque_nmm = planar::cross(c.point - hub, F);
  b.admissible = true;
  return b;
}

ForceBalance slide_balance(Vec2 hub, const Scene::Frame& a, double slip_a, const Scene::Frame& b_,
                           double slip_b, double mu, const LoadCase& load) {
  const double W = load.weight_n, Pm = load.push_limit_n;
  auto sgn = [](double s) { return s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0); };
  const Vec2 fa = a.normal - (sgn(slip_a) * mu) * a.tangent;
  const Vec2 fb = b_.normal - (sgn(slip_b) * mu) * b_.tangent;
  ForceBalance r;
  r.friction_ratio = 1.0;
  const double D = planar::cross(fa, fb);
  if (std::fabs(D) < 1e-12) {
    r.margin_n = -kInf;
    return r;
  }
  // N_a fa + N_b fb = (-P, W): N_a = cross((-P, W), fb) / D, N_b = cross(fa, (-P, W)) / D.
  // N_a = (-P fb.y - W fb.x) / D, N_b = (fa.x W + P fa.y) / D; both >= 0.
  double lo = -Pm, hi = Pm;
  clip(fb.y / D, -W * fb.x / D, lo, hi);   // -(N_a) <= 0
  clip(-fa.y / D, W * fa.x / D, lo, hi);   // -(N_b) <= 0
  r.margin_n = hi - lo;
  if (!(lo <= hi)) return r;
  r.push_n = closest_to_zero(lo, hi);
  const Vec2 F{-r.push_n, W};
  r.normal_n[0] = planar::cross(F, fb) / D;
  r.normal_n[1] = planar::cross(fa, F) / D;
  r.torque_nmm = planar::cross(a.point - hub, r.normal_n[0] * fa) + planar::cross(b_.point - hub, r.normal_n[1] * fb);
  r.admissible = r.normal_n[0] >= 0 && r.normal_n[1] >= 0;
  return r;
}

namespace {
template <typename Balance>
ModeCheck check_cases(const WheelLoads& loads, Balance&& balance) {
  ModeCheck m;
  m.admissible = true;
  m.force_margin_n = kInf;
  m.torque_margin_nmm = kInf;
  for (const auto& lc : loads.cases) {
    const ForceBalance b = balance(lc);
    m.force_margin_n = std::min(m.force_margin_n, b.margin_n);
    m.needed_ratio = std::max(m.needed_ratio, b.needed_ratio);
    if (!b.admissible) {
      if (m.admissible) m.failing_case = lc.name;
      m.admissible = false;
      continue;
    }
    m.friction_ratio = std::max(m.friction_ratio, b.friction_ratio);
    if (std::fabs(b.torque_nmm) > m.torque_nmm) m.torque_nmm = std::fabs(b.torque_nmm);
    if (std::fabs(b.push_n) >= m.push_n) {
      m.push_n = std::fabs(b.push_n);
      m.push_limit_n = lc.push_limit_n;
    }
    if (loads.torque_limit_nmm > 0)
      m.torque_margin_nmm = std::min(m.torque_margin_nmm, loads.torque_limit_nmm - std::fabs(b.torque_nmm));
  }
  if (loads.torque_limit_nmm > 0 && m.torque_margin_nmm < 0) {
    m.torque_ok = false;
    m.admissible = false;
  }
  return m;
}
}  // namespace

ModeCheck check_stick(Vec2 hub, const Scene::Frame& c, const WheelLoads& loads) {
  return check_cases(loads, [&](const LoadCase& lc) { return stick_balance(hub, c, loads.mu, lc); });
}

ModeCheck check_slide(Vec2 hub, const Scene::Frame& a, double slip_a, const Scene::Frame& b,
                      double slip_b, const WheelLoads& loads) {
  return check_cases(loads, [&](const LoadCase& lc) { return slide_balance(hub, a, slip_a, b, slip_b, loads.mu, lc); });
}

}  // namespace climb
}  // namespace wheelleg
