#pragma once
/// @file contact.hpp
/// The climb's contact model: what of the SWhegPro3 wheel touches what of the stair, the
/// exact geometry of each contact pair at a pose, the kinematics of the wheel turning on one
/// or two contacts, and the quasi-static force balance that decides stick or slip (Coulomb).
///
/// Frames and signs. World: x forward, y up, mm. The wheel turns clockwise (forward) at one
/// radian of wheel angle per unit of the motion parameter, i.e. omega = -1. A contact's
/// normal n is the direction of the stair's push on the wheel (out of the stair, into the
/// wheel's side), its tangent t = (n_y, -n_x) (n turned clockwise: forward on a tread, up on
/// a riser face).
///
/// Force balance of ONE wheel (docs/paper-notes.md §15). The hub carries the wheel's share of
/// the robot's weight W straight down; the body may push (or hold back) the hub horizontally
/// with a force P, |P| <= P_max, the traction the other axle can give; the motor supplies
/// the drive torque tau. Contact forces F_i balance them:
///     sum F_i + (P, -W) = 0,      tau = sum cross(c_i - hub, F_i)   (clockwise drive > 0).
/// Among the admissible pushes the smallest |P| is taken: each wheel carries itself when it
/// can. A sticking contact needs |F.t| <= mu F.n (friction ratio |F.t| / (mu F.n) <= 1); a
/// sliding contact has F = N (n - sign(slip) mu t) with N >= 0. No I/O; lengths mm, forces
/// N, torques N mm.
#include <cmath>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/models/stair_geometry.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg {

/// Which part of the wheel touches.
enum class WheelPart { Tip, Root, Hub, Arc, Link };
std::string to_string(WheelPart p);

namespace climb {

/// Infinity, for "no event / no bound" in the climb's searches.
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// A non-negative int index (spoke, stair segment) as a container index.
inline std::size_t ix(int i) { return static_cast<std::size_t>(i); }
/// An already rounded value (a step index: floor or ceil of a position over the tread) as an
/// int, clamped to +-1e9 and 0 for NaN. Converting a value outside int's range is undefined
/// behaviour, and a tread as small as the input bounds allow (1e-320 mm) gives infinities.
inline int clamped_int(double rounded) {
  if (std::isnan(rounded)) return 0;
  return static_cast<int>(std::min(1e9, std::max(-1e9, rounded)));
}

/// A wheel vertex in the body frame.
struct WheelVertex {
  planar::Vec2 b;
  WheelPart part = WheelPart::Hub;
  int spoke = 0;
  int arc = -1;   ///< index of the arc this vertex ends (tip, root), -1 for none (hub)
};

/// Which part of the wheel an arc or a link is, and the spoke it belongs to (-1: the hub).
struct FeatureOwner {
  WheelPart part = WheelPart::Arc;
  int spoke = 0;
};

/// The wheel's contact features in its body frame, in a fixed order (the order in which the
/// event search and the transitions consider them):
///   - vertices: the hub centre when the wheel has no hub plate, then tip and root of each spoke;
///   - arcs: each spoke's arc, then the hub plate (a full circle of radius hub_radius_mm about
///     the hub, part Hub) when the wheel has one. Every arc has its own radius (radius_mm);
///   - links: one straight segment a -> b per spoke (a: the point the spoke hangs on, the hub
///     centre or a pivot on the hub plate; b: the spoke's root).
/// `r_max` is the largest distance of any wheel point from the hub; `reach_mm` also covers
/// every arc centre (max(r_max, |centre|)), the length the Lipschitz bounds of the event
/// search are built on (climb/events.hpp).
struct WheelFeatures {
  std::vector<WheelVertex> vertices;
  std::vector<planar::Arc> arcs;
  std::vector<FeatureOwner> arc_owner;   ///< one per arc
  /// Start and end point of each arc (planar::Arc::start_point / end_point, computed once:
  /// the distance watches of a double slide read them at every sample).
  std::vector<planar::Vec2> arc_start, arc_end;
  /// Unit directions from each arc's centre to its start and its end (computed once).
  std::vector<planar::Vec2> arc_start_dir, arc_end_dir;
  std::vector<planar::Segment> links;
  std::vector<double> link_len;          ///< |b - a| of each link
  std::vector<FeatureOwner> link_owner;  ///< one per link
  double r_max = 0;
  double reach_mm = 0;
  int spoke_count = 3;
  /// True when arc k is a whole circle (no ends: it cannot roll off its end).
  bool closed_arc(int k) const;
  /// Whether direction `d` (body frame, any length) from arc k's centre lies on the arc:
  /// planar::Arc::contains_angle(atan2(d.y, d.x), tol_rad), which it equals for tol_rad <=
  /// 1e-8. Decided by cross products with the arc's end directions where d is more than 1e-7
  /// rad from an end (and from an end's opposite); atan2 decides only the rest.
  bool arc_covers(int k, planar::Vec2 d, double tol_rad = 0) const;
};
WheelFeatures wheel_features(const Pro3Wheel& wheel);

/// Pose of the wheel: hub position and body-to-world rotation (counter-clockwise positive).
struct WheelPose {
  planar::Vec2 hub;
  double theta_rad = 0;
  double cos_theta = 1, sin_theta = 0;  ///< of theta_rad, computed once (hot in gap evaluations)
  WheelPose() = default;
  WheelPose(planar::Vec2 h, double theta) : hub(h), theta_rad(theta), cos_theta(std::cos(theta)), sin_theta(std::sin(theta)) {}
  /// With cosine and sine already known (they must be those of `theta`).
  WheelPose(planar::Vec2 h, double theta, double c, double s) : hub(h), theta_rad(theta), cos_theta(c), sin_theta(s) {}
};
/// A body-frame point in world coordinates, and back (inline: the hottest arithmetic of the
/// climb's gap evaluations).
inline planar::Vec2 to_world(const WheelPose& p, planar::Vec2 body) {
  return p.hub + planar::rotate_cs(body, p.cos_theta, p.sin_theta);
}
inline planar::Vec2 to_body(const WheelPose& p, planar::Vec2 world) {
  return planar::rotate_cs(world - p.hub, p.cos_theta, -p.sin_theta);
}

/// A contact pair: a wheel feature on a stair feature.
///   VertexLine   : vertex `wheel` on segment `stair`;
///   CircleLine   : arc `wheel` tangent to segment `stair`;
///   CornerCircle : nosing `stair` on arc `wheel`; side +1 when the corner lies outside the
///                  arc's circle before contact, -1 inside;
///   CornerLine   : nosing `stair` on link `wheel`; side +1 when the corner lies to the left
///                  of the link (a -> b), -1 right.
enum class PairKind { VertexLine, CircleLine, CornerCircle, CornerLine };
struct ContactPair {
  PairKind kind = PairKind::VertexLine;
  int wheel = -1;
  int stair = -1;
  int side = 1;
  bool operator==(const ContactPair& o) const {
    return kind == o.kind && wheel == o.wheel && stair == o.stair;
  }
};

/// The wheel and the stair together: gap functions and contact frames of any pair.
struct Scene {
  WheelFeatures wheel;
  StairGeom stair;

  /// Signed gap of a pair at a pose, mm (positive = apart). Corner pairs are signed by side.
  /// A circle-line pair's gap is the whole circle's.
  double gap(const WheelPose& p, const ContactPair& c) const;
  /// As gap(), but a circle-line pair's is the arc's own least signed distance to the line:
  /// the circle's where the circle's point nearest the line lies on the arc, else the nearer
  /// end's. Continuous, and it closes when the arc dips below the line next to an end vertex
  /// resting on it (which the circle's gap, already negative beyond that end, never does).
  /// What the sampled searches of double slides and drops watch.
  double watch_gap(const WheelPose& p, const ContactPair& c) const;
  /// True when the closest points of the pair lie on both features (segment extent, arc
  /// range, link extent), with the tolerances the event search uses.
  bool valid(const WheelPose& p, const ContactPair& c) const;
  /// Contact point (world), normal and tangent of a pair in contact.
  struct Frame {
    planar::Vec2 point, normal, tangent;
  };
  Frame frame(const WheelPose& p, const ContactPair& c) const;
  /// Stair part and step the pair touches, and the wheel part and spoke.
  StairPart stair_part(const ContactPair& c) const;
  int stair_step(const ContactPair& c) const;
  WheelPart wheel_part(const ContactPair& c) const;
  int spoke(const ContactPair& c) const;
  /// "tip_on_riser", "arc_on_nosing", ...
  std::string kind(const ContactPair& c) const;
};

// ---------------------------------------------------------------- kinematics (omega = -1)

/// Hub velocity per unit of wheel angle when the wheel turns about a sticking contact point.
planar::Vec2 stick_velocity(planar::Vec2 hub, planar::Vec2 contact);
/// Velocity of the wheel's material point at `point` for hub velocity `v`.
planar::Vec2 point_velocity(planar::Vec2 hub, planar::Vec2 v, planar::Vec2 point);
/// Hub velocity keeping two contacts closed while both slide (n_i . u_i = 0). False when
/// the two normals are parallel (the pair cannot constrain the motion).
bool double_slide_velocity(planar::Vec2 hub, const Scene::Frame& a, const Scene::Frame& b, planar::Vec2& v);

// ---------------------------------------------------------------- statics

/// One wheel's load case: its weight share W and the largest horizontal push the body can
/// give it, P_max.
struct LoadCase {
  std::string name;          ///< "front" or "rear"
  double weight_n = 0;
  double push_limit_n = 0;
};

/// Loads of the climb: friction coefficient, motor torque limit at the wheel, and the load
/// cases that must all be admissible (the same trajectory is followed by front and rear).
struct WheelLoads {
  double mu = 0.6;
  double torque_limit_nmm = 0;   ///< 0 = no limit
  std::vector<LoadCase> cases;
};

/// Loads from the robot file (docs/paper-notes.md §15): on a stair of slope S with wheelbase
/// Wb and the body's centre of mass h above the hub line at mid-wheelbase, the front axle
/// carries the fraction 1/2 - h tan(S) / Wb of the sprung mass, the rear the rest; each module
/// adds its own mass. The push limit of a wheel is mu times the other axle's share per wheel.
/// The torque limit is Kt * I_max * reduction * belt * efficiency. `mu` overrides the robot
/// file's coefficient when > 0. Throws std::invalid_argument on a non-finite slope or a
/// wheelbase <= 0.
WheelLoads pro3_wheel_loads(const Robot& robot, double slope_rad, double wheelbase_mm, double mu = 0);

/// Outcome of a force balance for one load case.
struct ForceBalance {
  bool admissible = false;
  double push_n = 0;             ///< P chosen (smallest |P| admissible)
  double torque_nmm = 0;         ///< drive torque needed, clockwise positive
  std::array<double, 2> normal_n{{0, 0}};  ///< normal forces of the contacts
  double friction_ratio = 0;     ///< |F.t| / (mu F.n) of a sticking contact (1 when sliding)
  double margin_n = 0;           ///< width of the admissible interval of P, N (< 0: none)
  double needed_ratio = 0;       ///< least friction ratio reachable with |P| <= P_max (stick)
};

/// One sticking contact: F = (-P, W).
ForceBalance stick_balance(planar::Vec2 hub, const Scene::Frame& c, double mu, const LoadCase& load);
/// Two sliding contacts with slip signs s_a, s_b (sign of t . u): F_i = N_i (n_i - s_i mu t_i).
ForceBalance slide_balance(planar::Vec2 hub, const Scene::Frame& a, double slip_a, const Scene::Frame& b,
                           double slip_b, double mu, const LoadCase& load);

/// The worst of all load cases: admissible only if every case is and the torque is within
/// the limit. `margin` is the least margin over the cases (force and torque, N and N mm).
struct ModeCheck {
  bool admissible = false;
  bool torque_ok = true;
  double force_margin_n = 0;
  double torque_margin_nmm = 0;
  double friction_ratio = 0;     ///< largest over the cases
  double needed_ratio = 0;       ///< stick: largest needed ratio over the cases
  double torque_nmm = 0;         ///< largest |tau| over the cases
  double push_n = 0;             ///< largest |P| over the cases
  double push_limit_n = 0;       ///< P_max of the case that needs the largest |P|
  std::string failing_case;      ///< name of the first inadmissible case
};
ModeCheck check_stick(planar::Vec2 hub, const Scene::Frame& c, const WheelLoads& loads);
ModeCheck check_slide(planar::Vec2 hub, const Scene::Frame& a, double slip_a, const Scene::Frame& b,
                      double slip_b, const WheelLoads& loads);

}  // namespace climb
}  // namespace wheelleg
