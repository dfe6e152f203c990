#include "wheelleg/models/pro3_wheel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "wheelleg/models/outline.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {
using planar::Vec2;
constexpr double kMinLinkLength_mm = 1.0;

Pro3Wheel build(const Pro3Linkage& k, double L0, double alpha6, bool mirrored, double offset_mm = 0) {
  Pro3Wheel w;
  w.L0_mm = L0;
  w.alpha6_rad = alpha6;
  // The working surface: the chain's arc (radius r2), or its outer edge r2 + offset about the
  // same centre (spoke reading, docs/paper-notes.md §15). Its sweep is the chain arc's.
  w.r2_mm = k.r2_mm + offset_mm;
  // Section "Wheel Module Control": L_Arc is the arc length of one spoke of radius r2.
  w.arc_sweep_rad = k.L_arc_mm / k.r2_mm;
  const double sigma = mirrored ? -1.0 : 1.0;
  const int n = k.spoke_count > 0 ? k.spoke_count : 3;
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
}  // namespace

double Pro3Wheel::spoke_pitch_rad() const {
  return 2 * kPi / static_cast<double>(spokes.empty() ? 3 : spokes.size());
}

// Paper, section "Wheel Module Control": L0, L5 and alpha6 of Eqs. (L5), (L0), (alpha5),
// (alpha4; alpha6) at push-rod extension x; L_Arc and r2 from the same section; three spokes
// ("three-impeller", section "Parameters of the Wheels").
Pro3Wheel make_pro3_wheel(const Pro3Linkage& k, double extension_mm, bool mirrored) {
  if (!std::isfinite(extension_mm) || extension_mm < k.stroke_min_mm - 1e-12 ||
      extension_mm > k.stroke_max_mm + 1e-12)
    throw std::invalid_argument("extension " + std::to_string(extension_mm) +
                                " mm outside the push-rod stroke [" +
                                std::to_string(k.stroke_min_mm) + ", " +
                                std::to_string(k.stroke_max_mm) + "] mm");
  const auto st = pro3_chain(k, extension_mm);
  if (!pro3_chain_valid(st))
    throw std::invalid_argument("the wheel linkage is not assembled at extension " +
                                std::to_string(extension_mm) + " mm");
  // Near x = 0 the chain's L5 vanishes: the three spoke roots meet at the hub and the
  // links degenerate (T(x) -> 0). Below 1 mm the shape is not a wheel.
  if (!(st.L5_mm >= kMinLinkLength_mm))
    throw std::invalid_argument("extension " + std::to_string(extension_mm) +
                                " mm is at the linkage's singular end (L5 = " +
                                std::to_string(st.L5_mm) + " mm < 1 mm)");
  Pro3Wheel w = build(k, st.L0_mm, st.alpha6_rad, mirrored, k.spoke_offset_mm);
  w.extension_mm = extension_mm;
  if (k.spoke_offset_mm > 0) w.L5_mm = st.L5_mm;  // the chain's L5; the root lies further out
  return w;
}

// Wheel mode (ROBOT SPECIFICATIONS: rim radius 0.12 m), read as the chain's limit L0 -> 0.
Pro3Wheel make_pro3_closed_wheel(const Pro3Linkage& k) {
  // L0 = 0: the arc centres coincide with the hub, the arcs lie on one circle of radius r2.
  Pro3Wheel w = build(k, 0.0, 0.0, false);
  w.closed = true;
  w.extension_mm = k.stroke_min_mm;
  return w;
}

}  // namespace wheelleg
