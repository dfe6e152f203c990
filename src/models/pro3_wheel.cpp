#include "wheelleg/models/pro3_wheel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

std::string to_string(SpokeReadingKind k) { return k == SpokeReadingKind::PivotedArc ? "pivoted_arc" : "chain_triangle"; }

namespace {
using planar::Vec2;
constexpr double kMinLinkLength_mm = 1.0;

int spoke_count(const Pro3Linkage& k) { return k.spoke_count > 0 ? k.spoke_count : 3; }

// Largest radius and tip radius of a wheel whose spokes are built.
void finish(Pro3Wheel& w) {
  w.max_radius_mm = w.hub_radius_mm;
  for (const auto& s : w.spokes) {
    w.max_radius_mm = std::fmax(w.max_radius_mm, max_radius_from_origin(s.arc));
    w.max_radius_mm = std::fmax(w.max_radius_mm, std::fmax(planar::norm(s.link.a), planar::norm(s.link.b)));
  }
  w.tip_radius_mm = planar::norm(w.spokes[0].tip);
}

// ChainTriangle (docs/paper-notes.md §10, §15).
Pro3Wheel build_chain(const Pro3Linkage& k, double L0, double alpha6, bool mirrored, double offset_mm = 0) {
  Pro3Wheel w;
  w.kind = SpokeReadingKind::ChainTriangle;
  w.L0_mm = L0;
  w.alpha6_rad = alpha6;
  // The working surface: the chain's arc (radius r2), or its outer edge r2 + offset about the
  // same centre (spoke reading, docs/paper-notes.md §15). Its sweep is the chain arc's.
  w.r2_mm = k.r2_mm + offset_mm;
  // Section "Wheel Module Control": L_Arc is the arc length of one spoke of radius r2.
  w.arc_sweep_rad = k.L_arc_mm / k.r2_mm;
  const double sigma = mirrored ? -1.0 : 1.0;
  const int n = spoke_count(k);
  w.spokes.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * kPi / static_cast<double>(n) * i;
    Pro3Spoke s;
    s.arc.centre = L0 * planar::unit(phi);
    s.arc.radius_mm = w.r2_mm;
    // The direction from C_k back to the hub is phi + pi; the root is alpha6 away from it.
    const double root_angle = phi + kPi + sigma * alpha6;
    const double tip_angle = root_angle + sigma * w.arc_sweep_rad;
    s.tip_at_arc_end = !mirrored;
    s.arc.start_rad = mirrored ? tip_angle : root_angle;
    s.arc.sweep_rad = w.arc_sweep_rad;
    s.root = s.arc.point_at(root_angle);
    s.tip = s.arc.point_at(tip_angle);
    s.link = planar::Segment{Vec2{0, 0}, s.root};
    w.spokes.push_back(s);
  }
  w.max_radius_mm = 0;
  for (const auto& s : w.spokes) w.max_radius_mm = std::fmax(w.max_radius_mm, max_radius_from_origin(s.arc));
  w.tip_radius_mm = planar::norm(w.spokes[0].tip);
  w.L5_mm = planar::norm(w.spokes[0].root);
  w.spoke_offset_mm = offset_mm;
  return w;
}

// PivotedArc (docs/paper-notes.md §17): every spoke turned by alpha2 about its pivot.
Pro3Wheel build_pivoted(const Pro3Linkage& k, double alpha2, bool mirrored) {
  Pro3Wheel w;
  w.kind = SpokeReadingKind::PivotedArc;
  w.alpha2_rad = alpha2;
  w.r2_mm = k.r2_mm;
  w.arc_sweep_rad = k.L_arc_mm / k.r2_mm;
  w.hub_radius_mm = k.r1_mm;
  const double sigma = mirrored ? -1.0 : 1.0;
  const int n = spoke_count(k);
  w.spokes.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * kPi / static_cast<double>(n) * i;
    const PivotedSpoke<double> g = pivoted_spoke(k, alpha2, phi, sigma, k.reading.arc_root_from_pivot_rad);
    auto v = [](const Pro3Point<double>& p) { return Vec2{p.x, p.y}; };
    Pro3Spoke s;
    s.pivot = v(g.pivot);
    s.rod_base = v(g.rod_base);
    s.rod_end = v(g.rod_end);
    s.arc.centre = v(g.centre);
    s.arc.radius_mm = k.r2_mm;
    s.arc.sweep_rad = w.arc_sweep_rad;
    s.arc.start_rad = mirrored ? g.tip_angle_rad : g.root_angle_rad;
    s.tip_at_arc_end = !mirrored;
    s.root = s.arc.point_at(g.root_angle_rad);
    s.tip = s.arc.point_at(g.tip_angle_rad);
    s.link = planar::Segment{s.pivot, s.root};
    w.spokes.push_back(s);
  }
  w.L5_mm = planar::norm(w.spokes[0].arc.centre);
  finish(w);
  return w;
}

void check_stroke(const Pro3Linkage& k, double extension_mm) {
  if (!std::isfinite(extension_mm) || extension_mm < k.stroke_min_mm - 1e-12 ||
      extension_mm > k.stroke_max_mm + 1e-12)
    throw std::invalid_argument("extension " + std::to_string(extension_mm) +
                                " mm outside the push-rod stroke [" +
                                std::to_string(k.stroke_min_mm) + ", " +
                                std::to_string(k.stroke_max_mm) + "] mm");
}
}  // namespace

double Pro3Wheel::spoke_pitch_rad() const {
  return 2 * kPi / static_cast<double>(spokes.empty() ? 3 : spokes.size());
}

// Paper, section "Wheel Module Control": the chain of Eqs. (alpha1) ... (alpha6) at push-rod
// extension x; L_Arc and r2 from the same section; three spokes ("three-impeller", section
// "Parameters of the Wheels").
Pro3Wheel make_pro3_wheel(const Pro3Linkage& k, double extension_mm, bool mirrored) {
  check_stroke(k, extension_mm);
  const auto st = pro3_chain(k, extension_mm);
  if (!pro3_chain_valid(st))
    throw std::invalid_argument("the wheel linkage is not assembled at extension " +
                                std::to_string(extension_mm) + " mm");
  Pro3Wheel w;
  if (k.reading.kind == SpokeReadingKind::PivotedArc) {
    // Eqs. (alpha1), (alpha2): the spokes' rotation about their pivots; theta0 is the stop.
    if (!(st.alpha2_rad >= 0.0))
      throw std::invalid_argument("extension " + std::to_string(extension_mm) + " mm closes the spokes past the rim (alpha2 = " +
                                  std::to_string(rad_to_deg(st.alpha2_rad)) + " deg < 0)");
    if (st.alpha2_rad > k.theta0_rad + 1e-12)
      throw std::invalid_argument("extension " + std::to_string(extension_mm) + " mm opens the spokes to alpha2 = " +
                                  std::to_string(rad_to_deg(st.alpha2_rad)) + " deg, past the opening stop theta0 = " +
                                  std::to_string(rad_to_deg(k.theta0_rad)) + " deg");
    w = build_pivoted(k, st.alpha2_rad, mirrored);
    w.L0_mm = st.L0_mm;
    w.alpha6_rad = st.alpha6_rad;
  } else {
    // Near x = 0 the chain's L5 vanishes: the three spoke roots meet at the hub and the
    // links degenerate (T(x) -> 0). Below 1 mm the shape is not a wheel.
    if (!(st.L5_mm >= kMinLinkLength_mm))
      throw std::invalid_argument("extension " + std::to_string(extension_mm) +
                                  " mm is at the linkage's singular end (L5 = " +
                                  std::to_string(st.L5_mm) + " mm < 1 mm)");
    const double offset = k.reading.spoke_offset_mm;
    w = build_chain(k, st.L0_mm, st.alpha6_rad, mirrored, offset);
    if (offset > 0) w.L5_mm = st.L5_mm;  // the chain's L5; the root lies further out
  }
  w.reading = k.reading.name;
  w.extension_mm = extension_mm;
  return w;
}

void select_spoke_reading(Pro3Linkage& k, const std::string& name) {
  const SpokeReading* r = k.find_reading(name);
  if (!r) {
    std::string known;
    for (const auto& sr : k.spoke_readings) known += (known.empty() ? "" : ", ") + sr.name;
    throw std::invalid_argument("\"" + name + "\" is not a spoke reading of this wheel (" + (known.empty() ? "none named" : known) + ")");
  }
  Pro3Linkage trial = k;
  trial.reading = *r;
  try {
    (void)make_pro3_wheel(trial, trial.stroke_max_mm);
    (void)make_pro3_closed_wheel(trial);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("spoke reading \"" + name + "\": " + e.what());
  }
  k.reading = *r;
}

// Wheel mode (ROBOT SPECIFICATIONS: rim radius 0.12 m).
Pro3Wheel make_pro3_closed_wheel(const Pro3Linkage& k) {
  // PivotedArc: the mechanism itself at alpha2 = 0. ChainTriangle: the chain's limit L0 -> 0,
  // where the arc centres coincide with the hub and the arcs lie on one circle of radius r2.
  Pro3Wheel w = k.reading.kind == SpokeReadingKind::PivotedArc ? build_pivoted(k, 0.0, false) : build_chain(k, 0.0, 0.0, false);
  w.reading = k.reading.name;
  w.closed = true;
  w.extension_mm = k.stroke_min_mm;
  return w;
}

}  // namespace wheelleg
