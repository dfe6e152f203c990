// Planar SWhegPro module: two half-rims, each opened about its hinge O by the centre rod OA
// and the push rod AB (paper, "Parameters of the Wheels": triangle of centre rod, push rod
// and base; "Transformation Control": |OA| = 55, B = (98.4, -21.5)).
#include "wheelleg/models/pro_sleg.hpp"
#include "wheelleg/units.hpp"

#include <algorithm>
#include <cmath>

namespace wheelleg {

namespace {
const geom::Vec2 kHub(0.0, 0.0);

geom::Arc rotate_pi(const geom::Arc& a) { return geom::rotate_about(a, kHub, kPi); }
geom::Vec2 rotate_pi(const geom::Vec2& v) { return -v; }
}  // namespace

geom::Arc closed_rim(const SLegDesign& d) {
  const double half_gap = 0.5 * d.rim_gap_mm / d.rim_radius_mm;
  geom::Arc a;
  a.centre = kHub;
  a.radius_mm = d.rim_radius_mm;
  a.start_rad = std::atan2(d.hinge_mm.y(), d.hinge_mm.x()) + half_gap;
  a.sweep_rad = kPi - 2 * half_gap;
  return a;
}

geom::Vec2 joint_at(const SLegDesign& d, double theta_rad) {
  return geom::rotate_about(d.joint_closed_mm, d.hinge_mm, -theta_rad);
}

ModulePose module_pose(const SLegDesign& d, double theta0_rad, double theta1_rad) {
  ModulePose p;
  const geom::Arc rim = closed_rim(d);
  p.theta_rad = {theta0_rad, theta1_rad};
  p.rims[0] = geom::rotate_about(rim, d.hinge_mm, -theta0_rad);
  p.rods[0] = {d.rod_base_mm, joint_at(d, theta0_rad)};
  p.hinges[0] = d.hinge_mm;
  p.rims[1] = rotate_pi(geom::rotate_about(rim, d.hinge_mm, -theta1_rad));
  p.rods[1] = {rotate_pi(d.rod_base_mm), rotate_pi(joint_at(d, theta1_rad))};
  p.hinges[1] = rotate_pi(d.hinge_mm);
  return p;
}

std::optional<ModulePose> module_pose_for_rods(const SLegDesign& d, const RimTriangle& t, double l0_mm,
                                               double l1_mm) {
  auto t0 = theta_trans_rad(t, l0_mm), t1 = theta_trans_rad(t, l1_mm);
  if (!t0 || !t1) return std::nullopt;
  return module_pose(d, *t0, *t1);
}

double rod_length_mm(const SLegDesign& d, double theta_rad) {
  return (joint_at(d, theta_rad) - d.rod_base_mm).norm();
}

double transmission_angle_rad(const SLegDesign& d, double theta_rad) {
  const geom::Vec2 a = joint_at(d, theta_rad);
  const geom::Vec2 u = d.hinge_mm - a, v = d.rod_base_mm - a;
  const double nu = u.norm(), nv = v.norm();
  if (nu == 0 || nv == 0) return 0.0;
  return std::acos(std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0));
}

double lever_arm_mm(const SLegDesign& d, double theta_rad) {
  return (d.hinge_mm - joint_at(d, theta_rad)).norm() * std::sin(transmission_angle_rad(d, theta_rad));
}

// The hinges O sit at the rims' ends, slightly outside the rim circle (|OB| = 100.72 mm for
// the paper's base point), so they belong to the module's outline too.
double max_radius_mm(const ModulePose& p) {
  double r = std::max(geom::max_distance(kHub, p.rims[0]), geom::max_distance(kHub, p.rims[1]));
  for (const auto& h : p.hinges) r = std::max(r, (h - kHub).norm());
  return r;
}

double hub_height_mm(const ModulePose& p, double phi_rad) {
  double low = 0;
  for (const auto& r : p.rims) low = std::min(low, geom::min_y(geom::rotate_about(r, kHub, phi_rad)));
  for (const auto& h : p.hinges) low = std::min(low, geom::rotate_about(h, kHub, phi_rad).y());
  return -low;
}

HubHeightRange hub_height_range(const ModulePose& p, int samples) {
  HubHeightRange h;
  h.samples = samples;
  h.min_mm = 1e300;
  h.max_mm = -1e300;
  for (int i = 0; i < samples; ++i) {
    const double phi = 2 * kPi * i / samples;
    const double z = hub_height_mm(p, phi);
    if (z < h.min_mm) { h.min_mm = z; h.phi_at_min_rad = phi; }
    if (z > h.max_mm) { h.max_mm = z; h.phi_at_max_rad = phi; }
  }
  return h;
}

std::optional<double> opening_for_radius_rad(const SLegDesign& d, double radius_mm) {
  auto r = [&](double t) { return max_radius_mm(module_pose(d, t, t)); };
  double lo = 0, hi = kPi / 2;
  if (radius_mm < r(lo) || radius_mm > r(hi)) return std::nullopt;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (r(mid) < radius_mm ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double compliant_arc_mm(const SLegDesign& d) {
  const geom::Arc rim = closed_rim(d);
  double rel = std::atan2(d.joint_closed_mm.y(), d.joint_closed_mm.x()) - rim.start_rad;
  rel = std::fmod(rel, 2 * kPi);
  if (rel < 0) rel += 2 * kPi;
  if (rel > rim.sweep_rad) return 0.0;
  return d.rim_radius_mm * (rim.sweep_rad - rel);
}

Clearance pose_clearance(const SLegDesign& d, const ModulePose& p) {
  Clearance c;
  c.min_mm = 1e300;
  auto consider = [&c](double dist, const char* pair) {
    if (dist < c.min_mm) { c.min_mm = dist; c.pair = pair; }
  };
  geom::Arc hub;
  hub.centre = kHub;
  hub.radius_mm = d.hub_radius_mm;
  hub.start_rad = 0;
  hub.sweep_rad = 2 * kPi;
  consider(geom::distance(p.rims[0], p.rims[1]), "rim0-rim1");
  consider(geom::distance(p.rims[0], p.rods[1]), "rim0-rod1");
  consider(geom::distance(p.rims[1], p.rods[0]), "rim1-rod0");
  consider(geom::distance(p.rims[0], hub), "rim0-hub");
  consider(geom::distance(p.rims[1], hub), "rim1-hub");
  // A push rod is pinned to its own half-rim at A, so their distance is 0 by design and says
  // nothing. What matters is whether the rod crosses its rim anywhere else. The segment B -> A
  // meets the rim's circle at A (t = 1) and at most once more: the roots of
  // |B + t (A - B) - C|^2 = R^2 multiply to c / a, so the other one is t2 = c / a. A crossing
  // with 0 <= t2 < 1 on the arc's span is an interference (clearance 0).
  for (std::size_t k = 0; k < 2; ++k) {
    const geom::Vec2 dir = p.rods[k].b - p.rods[k].a;
    const geom::Vec2 f = p.rods[k].a - p.rims[k].centre;
    const double qa = dir.dot(dir);
    if (!(qa > 0)) continue;
    const double t2 = (f.dot(f) - p.rims[k].radius_mm * p.rims[k].radius_mm) / qa;
    if (t2 >= 0 && t2 < 1 - 1e-9) {
      const geom::Vec2 q = p.rods[k].a + dir * t2 - p.rims[k].centre;
      if (p.rims[k].covers(std::atan2(q.y(), q.x()))) consider(0.0, k == 0 ? "rim0-rod0" : "rim1-rod1");
    }
  }
  c.intersecting = c.min_mm <= geom::kTouch_mm;
  if (c.intersecting) c.min_mm = 0;
  return c;
}

}  // namespace wheelleg
