#pragma once
/// @file pro3_wheel.hpp
/// The SWhegPro3 three-impeller (curved-spoke) wheel as an exact planar shape for a given
/// push-rod extension (paper, sections "Parameters of the Wheels" and "Wheel Module
/// Control"). Two kinds of spoke reading (Pro3Linkage::reading, robot file
/// wheel_linkage/spoke_readings):
///
/// PivotedArc (the default; docs/paper-notes.md §17). Body frame, hub centre O; spoke k's
/// reference direction phi_k = k * 360 deg / n. The printed constants are one planar linkage:
///   - the hub carries the spoke's pivot P_k = r1 u(phi_k) and the push rod's base B_k, r1 from
///     O at theta4 from P_k on the side away from F; |P B| = L2 = 2 r1 sin(theta4 / 2);
///   - spoke k is a rigid body turning about P_k by alpha2(x) (Eqs. alpha1, alpha2): it carries
///     the arc centre F_k, L3 from P_k (F_k = O when alpha2 = 0, since r1 = L3), and the rod's
///     end A_k, L1 from P_k at theta2 from P_k -> F_k (with l and theta1: |F A| = l, angle
///     P-F-A = theta1); |A B| = 105 + x closes the rod triangle (Eq. alpha1);
///   - the working surface is the arc of radius r2 about F_k, length L_Arc (sweep L_Arc / r2).
///     In the closed wheel its root lies on F's circle at arc_root_from_pivot (assumption,
///     theta3 by default) from P's direction, on the side F moves to, and the arc runs from
///     there away from P; a straight link joins P_k to the root;
///   - |O F_k| = L5 = 2 r1 sin(alpha2 / 2) and |F_k F_k+1| = sqrt(3) L5 = T(x);
///   - the hub is a plate of radius r1 (a contact part of the wheel; hub_radius_mm).
///   Unmirrored hand: the spoke opens by turning clockwise about P (F moves counter-clockwise
///   of P) and the tip lies counter-clockwise of the root about F. alpha2 = 0 is the closed
///   wheel: the arcs on the rim circle of radius r2 about O.
///
/// ChainTriangle (docs/paper-notes.md §10, §15). For an extension x the linkage chain
/// (models/pro3_linkage.hpp) gives L0, L5 and alpha6:
///   - the spoke's working curve is an arc of radius r2 whose centre C_k lies at L0 from the
///     hub on the spoke's reference direction;
///   - the arc starts at the root Q_k, the chain's point at L5 from the hub, where the angle
///     hub-C_k-Q_k is alpha6 (the triangle of Eqs. L0/alpha5/alpha6);
///   - from Q_k it runs away from the hub for the arc length L_Arc (sweep L_Arc / r2) and
///     ends at the tip P_k;
///   - a straight link joins the hub to Q_k.
///   With an offset t > 0 (SpokeReading::spoke_offset_mm) the working surface is the arc of
///   radius r2 + t about the same centre over the same angles (the spoke's outer edge); its
///   root and tip are then t further out, and `r2_mm` is r2 + t.
///
/// The spokes (Pro3Linkage::spoke_count, three for the paper's wheel) stand evenly apart.
/// `mirrored` flips the hand of the spokes. Lengths mm, angles rad.
#include <cmath>
#include <string>
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

/// One curved spoke in the wheel's body frame.
struct Pro3Spoke {
  planar::Arc arc;        ///< the working curve (counter-clockwise range)
  planar::Vec2 root;      ///< junction of the link and the arc
  planar::Vec2 tip;       ///< free end of the arc
  planar::Segment link;   ///< link.a -> root: from the point the spoke hangs on (pivot P or the hub centre)
  bool tip_at_arc_end = true;  ///< true: the tip is the arc's counter-clockwise end
  planar::Vec2 pivot;     ///< P: where the spoke turns (PivotedArc), the hub centre (ChainTriangle)
  planar::Vec2 rod_base;  ///< B: the push rod's hub end (PivotedArc; else the hub centre)
  planar::Vec2 rod_end;   ///< A: the push rod's spoke end (PivotedArc; else the hub centre)
};

/// The whole wheel at one extension.
struct Pro3Wheel {
  double extension_mm = 0;     ///< push-rod extension x
  bool closed = false;         ///< true for the closed (wheel-mode) rim, see make_pro3_closed_wheel
  SpokeReadingKind kind = SpokeReadingKind::PivotedArc;
  std::string reading;         ///< name of the spoke reading
  double alpha2_rad = 0;       ///< the spokes' rotation about their pivots (PivotedArc), Eq. (alpha2)
  double L0_mm = 0, L5_mm = 0, alpha6_rad = 0;  ///< chain values used (PivotedArc: L5 = |O F|)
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

/// Builds the opened wheel at extension `extension_mm` under the linkage's spoke reading
/// (defaults: fully opened, i.e. the robot's stroke_max_mm, is chosen by the caller). Throws
/// std::invalid_argument when the extension lies outside [stroke_min_mm, stroke_max_mm], when
/// the linkage chain is not assembled there (pro3_chain_valid), and
///   - PivotedArc: when alpha2 exceeds the opening stop theta0 or is negative;
///   - ChainTriangle: when L5 < 1 mm (the chain's singular end near x = 0, where the spoke
///     roots meet at the hub).
Pro3Wheel make_pro3_wheel(const Pro3Linkage& k, double extension_mm, bool mirrored = false);

/// The closed wheel (wheel mode). PivotedArc: the mechanism at alpha2 = 0 (F on the hub
/// centre, every arc on the rim circle of radius r2; the chain reaches it at x = -0.0024 mm,
/// 0.004 mm from the x = 0 wheel), `extension_mm` = stroke_min_mm. ChainTriangle: the chain's
/// limit L0 -> 0, an independent assumption: three arcs of radius r2 concentric with the hub,
/// each spanning L_Arc / r2 of the rim, no links. Its radius is r2.
Pro3Wheel make_pro3_closed_wheel(const Pro3Linkage& k);

/// Switches `k` to its spoke reading named `name` (one of k.spoke_readings) and checks that
/// the fully opened wheel (stroke_max_mm) and the closed wheel build under it. Throws
/// std::invalid_argument naming the known readings, or saying why the wheel does not build
/// (`k` is then unchanged).
void select_spoke_reading(Pro3Linkage& k, const std::string& name);

/// Eqs. (alpha1) and (alpha2) of "Wheel Module Control": the rod triangle's angle at P
/// between B and A, and the spoke's rotation about P from the closed wheel. No domain check
/// (acos of an argument outside [-1, 1] is NaN for double). The one home of these two
/// equations (models/pro3_linkage.hpp uses it too).
template <typename T>
void pro3_alpha12(const Pro3Linkage& k, const T& x_mm, T& alpha1_rad, T& alpha2_rad, T& cos_alpha1_arg) {
  using std::acos;
  const T L1 = T(k.L1_mm), L2 = T(k.L2_mm);
  const T rod = T(k.rod_base_length_mm) + x_mm;
  // Eq. (alpha1): alpha1 = acos((L1^2 + L2^2 - (105 + x)^2) / (2 L1 L2))
  cos_alpha1_arg = (L1 * L1 + L2 * L2 - rod * rod) / (T(2) * L1 * L2);
  alpha1_rad = acos(cos_alpha1_arg);
  // Eq. (alpha2): alpha2 = alpha1 + theta2 - (180 deg - theta4) / 2
  alpha2_rad = alpha1_rad + T(k.theta2_rad) - (T(kPi) - T(k.theta4_rad)) / T(2);
}

/// A point of the templated spoke geometry.
template <typename T>
struct Pro3Point {
  T x, y;
};

/// The pivoted-spoke mechanism of one spoke at rotation alpha2 (docs/paper-notes.md §17),
/// templated on the scalar so Ceres Jets differentiate it (tests cross-check the derivatives
/// by finite differences). Spoke reference direction phi, hand sigma = +1 (unmirrored) or -1,
/// the closed wheel's arc root at `arc_root_rad` from P's direction. alpha1 (for the rod end
/// A) is alpha2 - theta2 + (180 deg - theta4) / 2.
template <typename T>
struct PivotedSpoke {
  Pro3Point<T> pivot, rod_base, rod_end, centre, root, tip;  ///< P, B, A, F, root, tip
  T root_angle_rad;  ///< direction F -> root
  T tip_angle_rad;   ///< direction F -> tip (root_angle + sigma L_Arc / r2)
};
template <typename T>
PivotedSpoke<T> pivoted_spoke(const Pro3Linkage& k, const T& alpha2_rad, double phi_rad, double sigma,
                              double arc_root_rad) {
  using std::cos;
  using std::sin;
  auto at = [](const Pro3Point<T>& o, const T& len, const T& ang) {
    return Pro3Point<T>{o.x + len * cos(ang), o.y + len * sin(ang)};
  };
  const T phi = T(phi_rad), s = T(sigma), pi = T(kPi);
  const Pro3Point<T> O{T(0), T(0)};
  PivotedSpoke<T> p;
  p.pivot = at(O, T(k.r1_mm), phi);
  p.rod_base = at(O, T(k.r1_mm), phi - s * T(k.theta4_rad));
  // Directions at P: P -> O is phi + pi; P -> B is (180 deg - theta4) / 2 from it towards B,
  // P -> F is alpha2 from it the other way (the spoke turns by -sigma alpha2 about P), and
  // P -> A lies theta2 from P -> F towards B (Eq. alpha2: angle B-P-F = alpha1 + theta2).
  const T dir_PF = phi + pi - s * alpha2_rad;
  p.centre = at(p.pivot, T(k.L3_mm), dir_PF);
  p.rod_end = at(p.pivot, T(k.L1_mm), dir_PF + s * T(k.theta2_rad));
  // The closed wheel's root (F at P + L3 u(phi + pi)) turned with the spoke about P.
  const Pro3Point<T> F0 = at(p.pivot, T(k.L3_mm), phi + pi);
  const T root0_angle = phi + s * T(arc_root_rad);
  const Pro3Point<T> root0 = at(F0, T(k.r2_mm), root0_angle);
  const T c = cos(-s * alpha2_rad), sn = sin(-s * alpha2_rad);
  const T dx = root0.x - p.pivot.x, dy = root0.y - p.pivot.y;
  p.root = {p.pivot.x + c * dx - sn * dy, p.pivot.y + sn * dx + c * dy};
  p.root_angle_rad = root0_angle - s * alpha2_rad;
  p.tip_angle_rad = p.root_angle_rad + s * T(k.L_arc_mm / k.r2_mm);
  p.tip = at(p.centre, T(k.r2_mm), p.tip_angle_rad);
  return p;
}

}  // namespace wheelleg
