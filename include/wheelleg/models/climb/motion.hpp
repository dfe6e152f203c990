#pragma once
/// @file motion.hpp
/// The climb's motion, phase by phase: between two contact events the wheel either
///   - pivots about a sticking point (Pivot),
///   - rolls an arc along a stair face without slip (Roll),
///   - slides on two contacts at once (DoubleSlide): both contacts stay closed and slip;
///     the hub is the exact solution of the two contact equations at each wheel angle,
///   - or drops along a riser face it cannot stick to (Drop): the wheel translates straight
///     down at a fixed angle until something else carries it (a fast slide, quasi-static).
/// The motion parameter d is the wheel rotation since the phase start (rad), except for a
/// Drop, where it is the distance dropped (mm) and the wheel angle does not change.
/// Lengths mm, angles rad; no I/O.
#include <array>
#include <string>

#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/stair_geometry.hpp"

namespace wheelleg {

/// What touches the stair, for reports: wheel part and stair part.
struct ContactInfo {
  WheelPart wheel_part = WheelPart::Arc;
  int spoke = 0;                 ///< 0 .. spoke count - 1; -1 for the hub plate
  StairPart stair_part = StairPart::Ground;
  int step = 0;                  ///< 0 = approach, s = step s (tread / riser / nosing s)
  bool rolling = false;          ///< arc rolling on a segment (else pivot)
  std::string kind() const;      ///< "tip_on_tread", "arc_on_nosing", ...
};

enum class MotionKind { Pivot, Roll, DoubleSlide, Drop };
std::string to_string(MotionKind m);

/// One contact equation of a double slide, in a form solvable for the hub at a given wheel
/// angle theta (R = rotation by theta):
///   Line   : n . (hub + R b) = offset          (a vertex, or an arc centre at its radius off a face)
///   Circle : |hub + R b - K| = radius          (a nosing K on an arc of centre b)
///   Link   : cross(R e, K - hub - R b) = 0     (a nosing K on the link through body point b along e)
struct SlideConstraint {
  enum class Kind { Line, Circle, Link };
  Kind kind = Kind::Line;
  planar::Vec2 b;          ///< body point (vertex, arc centre, or the link's start)
  planar::Vec2 n;          ///< Line: unit normal of the face
  double offset = 0;       ///< Line
  planar::Vec2 K;          ///< Circle / Link: the nosing
  double radius = 0;       ///< Circle
  planar::Vec2 e;          ///< Link: body direction of the link
};

/// The constraint of a pair (which must be in contact at the pose used to build it).
SlideConstraint slide_constraint(const climb::Scene& scene, const climb::ContactPair& pair);

/// Solves two constraints for the hub at wheel angle theta. `branch` (+1 / -1) picks one of
/// the two intersections where a Circle is involved; branch_of() gives it for a known hub.
/// False when the constraints have no common solution there (the wheel cannot keep both).
bool solve_slide_hub(const std::array<SlideConstraint, 2>& c, double theta_rad, int branch, planar::Vec2& hub);
/// The same with the cosine and sine of theta_rad already known (they must be those of it).
bool solve_slide_hub(const std::array<SlideConstraint, 2>& c, double cos_theta, double sin_theta, int branch,
                     planar::Vec2& hub);
int branch_of(const std::array<SlideConstraint, 2>& c, double theta_rad, planar::Vec2 hub);

/// One motion phase between two contact events: the wheel angle advances (clockwise) from
/// `phi_start_rad` to `phi_end_rad`. phi is the total forward rotation since the start.
struct ClimbPhase {
  double phi_start_rad = 0, phi_end_rad = 0;
  MotionKind motion = MotionKind::Pivot;
  ContactInfo contact;           ///< the contact (the first one of a double slide)
  ContactInfo contact2;          ///< the second contact of a double slide
  climb::ContactPair pair, pair2;
  // Pose at phi_start: hub position and body-to-world rotation theta = theta0 - (phi - phi0)
  planar::Vec2 hub_start;
  double theta_start_rad = 0;
  planar::Vec2 pivot;            ///< Pivot: the fixed point (world)
  planar::Vec2 roll_centre_start;///< Roll: arc centre (world) at phi_start
  planar::Vec2 roll_dir;         ///< Roll: unit direction the arc centre moves along
  planar::Vec2 arc_centre_body;  ///< Roll: the rolling arc's centre in the body frame
  double roll_radius_mm = 0;     ///< Roll: the rolling arc's radius (its centre moves this far per rad)
  std::array<SlideConstraint, 2> constraints{};  ///< DoubleSlide
  int branch = 1;                                ///< DoubleSlide
  std::array<double, 2> slip_sign{{1, 1}};       ///< DoubleSlide: direction each contact slips (t . u)
  planar::Vec2 drop_dir{0, -1};  ///< Drop: direction of travel
  double drop_mm = 0;            ///< Drop: distance travelled
  // Friction model statistics over the phase (0 in the rigid model).
  double max_friction_ratio = 0; ///< largest |F.t| / (mu F.n) of a sticking contact (1 when sliding)
  double max_torque_nmm = 0;     ///< largest |drive torque| needed
  double max_push_n = 0;         ///< largest body push needed
  double slip_mm = 0;            ///< sliding distance at the contacts
  std::string ended_by;          ///< what ended the phase: "contact", "slip", "torque", "lift",
                                 ///< "slip_reversal", "feature_end", "singular", "limit"
};

/// Pose of the wheel at motion parameter d of a phase, with its instantaneous centre of
/// rotation (Pivot: the pivot; Roll: the rolling contact; others: the first contact point
/// is not available here and `ic` is the hub).
struct PhasePose {
  planar::Vec2 hub;
  double theta_rad = 0;
  double cos_theta = 1, sin_theta = 0;  ///< of theta_rad, computed once per pose (hot in event searches)
  planar::Vec2 ic;
  /// A body-frame point in world coordinates, and back: the same arithmetic as
  /// hub + rotate(b, theta_rad) and rotate(w - hub, -theta_rad).
  planar::Vec2 to_world(planar::Vec2 b) const { return hub + planar::rotate_cs(b, cos_theta, sin_theta); }
  planar::Vec2 to_body(planar::Vec2 w) const { return planar::rotate_cs(w - hub, cos_theta, -sin_theta); }
};
PhasePose pose_at(const ClimbPhase& ph, double d);

}  // namespace wheelleg
