#pragma once
/// @file pro3_wheel.hpp
/// The SWhegPro3 three-impeller (curved-spoke) wheel as an exact planar shape for a given
/// push-rod extension (paper, sections "Parameters of the Wheels" and "Wheel Module
/// Control"; reading documented in docs/paper-notes.md, "SWhegPro3 wheel shape").
///
/// Body frame: hub at the origin, spoke k's reference direction at k * 120 degrees. For an
/// extension x the linkage chain (models/pro3_linkage.hpp) gives L0, L5 and alpha6:
///   - the spoke's working curve is an arc of radius r2 whose centre C_k lies at L0 from the
///     hub on the spoke's reference direction;
///   - the arc starts at the root Q_k, the chain's point at L5 from the hub, where the angle
///     hub-C_k-Q_k is alpha6 (the triangle of Eqs. L0/alpha5/alpha6);
///   - from Q_k it runs away from the hub for the arc length L_Arc (sweep L_Arc / r2) and
///     ends at the tip P_k;
///   - a straight link joins the hub to Q_k.
/// With a spoke reading whose offset t > 0 (Pro3Linkage::spoke_offset_mm) the working surface
/// is the arc of radius r2 + t about the same centre over the same angles (the spoke's outer
/// edge); its root and tip are then t further out, and `r2_mm` is r2 + t.
/// The spokes (Pro3Linkage::spoke_count, three for the paper's wheel) stand evenly apart. `mirrored` flips the hand of the spokes.
/// Lengths mm, angles rad.
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg {

/// One curved spoke in the wheel's body frame.
struct Pro3Spoke {
  planar::Arc arc;        ///< the working curve (counter-clockwise range)
  planar::Vec2 root;      ///< Q_k: junction of the link and the arc, at L5 from the hub
  planar::Vec2 tip;       ///< P_k: free end of the arc
  planar::Segment link;   ///< link.a -> root: from the point the spoke hangs on (the hub centre here)
  bool tip_at_arc_end = true;  ///< true: the tip is the arc's counter-clockwise end
};

/// The whole wheel at one extension.
struct Pro3Wheel {
  double extension_mm = 0;     ///< push-rod extension x
  bool closed = false;         ///< true for the closed (wheel-mode) rim, see make_pro3_closed_wheel
  double L0_mm = 0, L5_mm = 0, alpha6_rad = 0;  ///< chain values used
  double r2_mm = 0;            ///< arc radius
  double arc_sweep_rad = 0;    ///< L_Arc / r2
  std::vector<Pro3Spoke> spokes;  ///< Pro3Linkage::spoke_count of them, evenly spaced
  /// Radius of the hub plate about the hub centre, a contact part of the wheel (0: none; the
  /// hub is then the links' common vertex).
  double hub_radius_mm = 0;
  double max_radius_mm = 0;    ///< largest distance of any wheel point from the hub
  double tip_radius_mm = 0;    ///< distance of a tip from the hub
  double spoke_offset_mm = 0;  ///< working surface outside the chain's arc (spoke reading); r2_mm includes it
  /// Wheel rotation between two spokes, 2 pi / spoke count: one step of a steady climb.
  double spoke_pitch_rad() const;
};

/// Builds the opened wheel at extension `extension_mm` (defaults: fully opened, i.e. the
/// robot's stroke_max_mm, is chosen by the caller). Throws std::invalid_argument when the
/// extension lies outside [stroke_min_mm, stroke_max_mm], when the linkage chain is not
/// assembled there (pro3_chain_valid) or when L5 < 1 mm (the chain's singular end near
/// x = 0, where the spoke roots meet at the hub).
Pro3Wheel make_pro3_wheel(const Pro3Linkage& k, double extension_mm, bool mirrored = false);

/// The closed wheel (wheel mode): the chain's limit L0 -> 0, where the three arcs of radius r2
/// are concentric with the hub and each spans L_Arc / r2 of the rim. Its radius is r2.
Pro3Wheel make_pro3_closed_wheel(const Pro3Linkage& k);

}  // namespace wheelleg
