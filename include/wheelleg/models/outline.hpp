#pragma once
/// @file outline.hpp
/// A wheel's exact planar outline as drawing primitives, for CAD export and figures: the
/// model's own straight segments and circular arcs, never a polyline. Hub at the origin,
/// lengths mm, angles rad (counter-clockwise from +x, the arc running counter-clockwise from
/// start_rad through sweep_rad). No I/O.
#include <string>
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/models/pro_sleg.hpp"

namespace wheelleg {

/// One drawing primitive with the name of the part it belongs to ("spoke0_arc", "rim1", ...).
struct OutlineArc {
  std::string part;
  planar::Arc arc;
};
struct OutlineSegment {
  std::string part;
  planar::Segment segment;
};

struct Outline {
  std::string robot;          ///< robot name
  std::string configuration;  ///< e.g. "extension 41.73 mm" or "rod 115 mm"
  std::vector<OutlineArc> arcs;
  std::vector<OutlineSegment> segments;
  /// Largest distance of any outline point from the hub (exact).
  double max_radius_mm() const;
};

/// The SWhegPro3 wheel: the spoke arcs ("spokeK_arc"), the links ("spokeK_link": pivot ->
/// root, or hub -> root in the chain reading, where the closed rim has none) and the hub plate
/// ("hub_plate", a whole circle of radius r1, pivoted reading). `configuration` is "closed" or
/// empty, for the caller to fill.
Outline pro3_outline(const Pro3Wheel& wheel, const std::string& robot_name);
/// A SWhegPro module pose: both half-rim arcs and both push rods.
Outline sleg_outline(const ModulePose& pose, const std::string& robot_name, const std::string& configuration);

/// Largest distance from the origin of a point of the arc (exact).
double max_radius_from_origin(const planar::Arc& arc);


}  // namespace wheelleg
