#include "wheelleg/models/outline.hpp"

#include <cmath>

#include "wheelleg/units.hpp"

namespace wheelleg {

double max_radius_from_origin(const planar::Arc& a) {
  const double c = planar::norm(a.centre);
  double best = std::fmax(planar::norm(a.start_point()), planar::norm(a.end_point()));
  if (c > 0) {
    const double far_dir = std::atan2(a.centre.y, a.centre.x);  // away from the origin
    if (a.contains_angle(far_dir)) best = std::fmax(best, c + a.radius_mm);
  } else {
    best = std::fmax(best, a.radius_mm);
  }
  return best;
}

double Outline::max_radius_mm() const {
  double best = 0;
  for (const auto& a : arcs) best = std::fmax(best, max_radius_from_origin(a.arc));
  for (const auto& s : segments)
    best = std::fmax(best, std::fmax(planar::norm(s.segment.a), planar::norm(s.segment.b)));
  return best;
}

Outline pro3_outline(const Pro3Wheel& wheel, const std::string& robot_name) {
  Outline o;
  o.robot = robot_name;
  o.configuration = wheel.closed ? "closed" : "";  // the caller names the extension
  // The chain reading's closed rim is an assumption without links; the pivoted spokes keep
  // theirs closed too.
  const bool links = !(wheel.closed && wheel.kind == SpokeReadingKind::ChainTriangle);
  for (std::size_t i = 0; i < wheel.spokes.size(); ++i) {
    const std::string k = std::to_string(i);
    o.arcs.push_back({"spoke" + k + "_arc", wheel.spokes[i].arc});
    if (links) o.segments.push_back({"spoke" + k + "_link", wheel.spokes[i].link});
  }
  if (wheel.hub_radius_mm > 0) o.arcs.push_back({"hub_plate", planar::Arc{{0, 0}, wheel.hub_radius_mm, 0, 2 * kPi}});
  return o;
}

Outline sleg_outline(const ModulePose& pose, const std::string& robot_name, const std::string& configuration) {
  Outline o;
  o.robot = robot_name;
  o.configuration = configuration;
  auto v = [](const geom::Vec2& p) { return planar::Vec2{p.x(), p.y()}; };
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string k = std::to_string(i);
    const geom::Arc& g = pose.rims[i];
    planar::Arc a;
    a.centre = v(g.centre);
    a.radius_mm = g.radius_mm;
    a.start_rad = g.start_rad;
    a.sweep_rad = g.sweep_rad;
    o.arcs.push_back({"rim" + k, a});
    o.segments.push_back({"rod" + k, planar::Segment{v(pose.rods[i].a), v(pose.rods[i].b)}});
  }
  return o;
}

}  // namespace wheelleg
