// SWhegPro two-circle mapping (paper, section "Transformation Control", Eqs. for
// |OA| = 55, |A - B| = l_pushrod, y_A < 0 and the piecewise theta_trans).
#include "wheelleg/models/pro_rim.hpp"
#include "wheelleg/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelleg {

namespace {
constexpr double kAssembleTol_mm = 1e-9;

double base_dist(const RimTriangle& t) { return t.base_mm.norm(); }
double base_angle(const RimTriangle& t) { return std::atan2(t.base_mm.y(), t.base_mm.x()); }

/// gamma, the angle AOB at O (law of cosines), or nullopt.
std::optional<double> gamma_rad(const RimTriangle& t, double l) {
  const double a = t.centre_rod_mm, d = base_dist(t);
  if (!(l >= 0) || !std::isfinite(l) || a <= 0 || d <= 0) return std::nullopt;
  const auto r = assemblable_range(t);
  if (l < r.min_mm - kAssembleTol_mm || l > r.max_mm + kAssembleTol_mm) return std::nullopt;
  const double c = (a * a + d * d - l * l) / (2 * a * d);
  return std::acos(std::clamp(c, -1.0, 1.0));
}
}  // namespace

RodRange assemblable_range(const RimTriangle& t) {
  const double d = base_dist(t);
  return {std::abs(d - t.centre_rod_mm), d + t.centre_rod_mm};
}

std::optional<geom::Vec2> joint_position(const RimTriangle& t, double rod_mm) {
  auto g = gamma_rad(t, rod_mm);
  if (!g) return std::nullopt;
  const double phi = base_angle(t) - *g;
  return geom::Vec2(t.centre_rod_mm * std::cos(phi), t.centre_rod_mm * std::sin(phi));
}

std::optional<double> joint_angle_rad(const RimTriangle& t, double rod_mm) {
  auto g = gamma_rad(t, rod_mm);
  if (!g) return std::nullopt;
  return *g - base_angle(t);
}

double theta_fix_rad(const RimTriangle& t) {
  auto p = joint_angle_rad(t, t.closed_rod_mm);
  if (!p) throw std::domain_error("closed push-rod length cannot be assembled");
  return *p;
}

std::optional<double> theta_trans_rad(const RimTriangle& t, double rod_mm) {
  auto p = joint_angle_rad(t, rod_mm);
  if (!p) return std::nullopt;
  return *p - theta_fix_rad(t);
}

std::optional<double> rod_for_theta_mm(const RimTriangle& t, double theta_rad) {
  if (!std::isfinite(theta_rad)) return std::nullopt;
  const double g = theta_rad + theta_fix_rad(t) + base_angle(t);
  if (g < -1e-12 || g > kPi + 1e-12) return std::nullopt;
  const double a = t.centre_rod_mm, d = base_dist(t);
  return std::sqrt(std::max(0.0, a * a + d * d - 2 * a * d * std::cos(g)));
}

std::optional<double> dtheta_drod(const RimTriangle& t, double rod_mm) {
  auto g = gamma_rad(t, rod_mm);
  if (!g) return std::nullopt;
  const double s = std::sin(*g);
  if (s < 1e-12) return std::nullopt;
  return rod_mm / (t.centre_rod_mm * base_dist(t) * s);
}

std::optional<std::array<geom::Vec2, 2>> circle_intersections(const RimTriangle& t, double rod_mm) {
  auto g = gamma_rad(t, rod_mm);
  if (!g) return std::nullopt;
  const double a = t.centre_rod_mm, phi = base_angle(t);
  return std::array<geom::Vec2, 2>{geom::Vec2(a * std::cos(phi - *g), a * std::sin(phi - *g)),
                                   geom::Vec2(a * std::cos(phi + *g), a * std::sin(phi + *g))};
}

double paper_theta_trans_rad(const geom::Vec2& joint, double theta_fix) {
  const double base = std::atan(std::abs(joint.y() / joint.x()));
  if (joint.x() >= 0) return base - theta_fix;
  return kPi / 2 + base - theta_fix;
}

}  // namespace wheelleg
