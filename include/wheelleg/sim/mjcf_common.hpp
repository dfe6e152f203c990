#pragma once
/// @file mjcf_common.hpp
/// The pieces both robots' MuJoCo models share (sim/mjcf_export.hpp for SWhegPro3,
/// sim/swhegpro_mjcf.hpp for SWhegPro): number formatting for the XML, capsule chains of an
/// exact planar outline, the document head (compiler, options, contact defaults) and the
/// staircase scene. Strings only: no I/O, no MuJoCo call.
///
/// Frames: world x forward, y left, z up; SI inside the MJCF (m, kg, s, rad, N m), converted
/// from the library's mm here. A wheel's planar outline (x forward, y up) lies in its body's
/// x-z plane (planar y -> MJCF z), so a positive hinge angle about +y rolls it forward.
///
/// Collision bits (every robot and scene geom): robot contact edges (spokes, rims) contype 1,
/// the body box and a payload contype 2, both conaffinity 0 (robot parts never collide with
/// each other); scene geoms contype 0 with conaffinity 1 (edges only), 2 (body only) or 3.
#include <optional>
#include <string>
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg::sim {

/// Bounds every scene count up front.
inline constexpr int kMaxStairSteps = 20;
/// Longest tread of a simulated stair, mm (a long tread is a landing between flights). The
/// shortest tread and riser, and the highest riser, are every command's (models/stair.hpp).
inline constexpr double kMaxSceneTread_mm = 1e4;

/// A straight flight: `steps` risers of `riser_mm`, treads of `tread_mm` between them, then a
/// landing. steps = 0 is flat ground only.
struct StairScene {
  double tread_mm = 300;
  double riser_mm = 160;
  int steps = 6;
};

/// Checks a stair scene: tread in [kMinStairTread_mm, kMaxSceneTread_mm], riser in
/// [kMinStairRiser_mm, kMaxStairRiser_mm] (models/stair.hpp), steps in [0, kMaxStairSteps]. InputError naming the flag given for each (the CLI spells them
/// differently in `export mjcf --stair` and `simulate --tread/--riser/--steps`).
void check_stair(const StairScene& s, const std::string& tread_flag, const std::string& riser_flag,
                 const std::string& steps_flag);

/// A number for the XML: 10 significant digits, C locale, deterministic.
std::string mjcf_num(double v);
/// A length in mm written in m.
std::string mjcf_m(double mm);

/// One part of an outline: an optional straight link, then an optional arc.
struct ChainPart {
  std::optional<planar::Segment> link;
  std::optional<planar::Arc> arc;
};

/// A capsule chain approximating exact parts, wheel frame, mm.
struct CapsuleChain {
  std::vector<planar::Segment> pieces;  ///< capsule centrelines, part by part: link, then the arc's chords
  int arc_chords = 0;                   ///< chords of the most finely cut arc
  double capsule_radius_mm = 0;
  double max_deviation_mm = 0;          ///< largest centreline-outline distance, both ways (sampled)
  double hull_perimeter_mm = 0;         ///< perimeter of the convex hull of the capsules
  double max_radius_mm = 0;             ///< farthest capsule surface point from the hub
  double lowest_point_mm = 0;           ///< lowest capsule surface point below the hub at angle 0
};

/// Cuts every arc into equal chords whose sagitta is at most `max_sagitta_mm` and keeps every
/// link whole; the deviation is measured both ways (exact outline -> chain and chain -> exact
/// outline) on 64 samples per piece. Throws std::invalid_argument for a non-positive radius
/// or tolerance.
CapsuleChain capsule_chain(const std::vector<ChainPart>& parts, double capsule_radius_mm, double max_sagitta_mm);

/// Perimeter of the convex hull of `pts` (Andrew's monotone chain); 0 for fewer than 3 points.
double hull_perimeter_mm(std::vector<planar::Vec2> pts);

/// The lowest point (z, mm, relative to the hub) of the chain turned by `angle_rad` about the
/// hub (positive rolls forward, sim frame), capsules included.
double chain_lowest_z_mm(const CapsuleChain& c, double angle_rad);

/// `<compiler>`, `<option>`, `<size>` and the contact `<default>` of the robot's dynamics
/// section, with Coulomb friction `friction` for the robot's own geoms.
std::string mjcf_head(const DynamicsParams& dyn, double friction);

/// A `<geom .../>` capsule line of a chain piece in a wheel body (planar (x, y) -> MJCF (x, z)).
std::string mjcf_capsule(const std::string& name, const planar::Segment& s, double radius_mm, const std::string& indent);

/// Inertia of a uniform box, `diaginertia` text (kg m^2) for mass_kg and sides in mm.
std::string box_diaginertia(double mass_kg, double length_mm, double width_mm, double height_mm);

/// The staircase: for k = 1 .. steps, a slab one riser high starting at first_riser_x_mm +
/// (k - 1) tread (the last one landing_mm long), cut along y into a strip under each wheel
/// plane (half width lane_half_mm about y = +-track/2, conaffinity 1) and one between them
/// under the body (conaffinity 2), each in its own static body so that MuJoCo's body-level
/// broadphase skips the far ones. Appends the riser positions to riser_x_mm.
/// `extra` is added to every geom (e.g. a priority and contact parameters).
std::string stair_strips_xml(const StairScene& s, double first_riser_x_mm, double landing_mm, double track_mm,
                             double lane_half_mm, const std::string& extra, std::vector<double>& riser_x_mm);

}  // namespace wheelleg::sim
