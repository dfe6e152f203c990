#pragma once
/// @file stair_climb.hpp
/// One SWhegPro3 wheel climbing a stair, quasi-statically, driven clockwise (forward) at
/// constant wheel speed (paper, section "Wheelbase Identification"; docs/paper-notes.md §10
/// and §15).
///
/// The stair (models/stair_geometry.hpp): a flat approach, `steps` steps of tread L and riser
/// H, and a landing. Two contact models:
///   - ContactModel::Rigid, the paper's "no slippage" rule: the wheel turns about its
///     current contact (a vertex on a face or an arc/link on a nosing: pivot; an arc tangent
///     to a face: it rolls), the contact passes to whichever part touches next, and any touch
///     of a riser's vertical face is a jam;
///   - ContactModel::Friction (the toolkit's default): every contact, riser faces included,
///     sticks or slips by Coulomb friction under the quasi-static balance of one wheel
///     (models/climb/contact.hpp). A new contact takes over alone when it can stick; else the
///     wheel slides on it and the old contact together when both normal forces stay >= 0;
///     else, on a riser face it cannot hold, it drops down the face to the next support.
///     A jam is what remains: no contact can stick or slide without penetrating the stair,
///     or the drive torque needed exceeds the motor's limit.
/// Events are exact: pivot events in closed form, rolling events by a Lipschitz
/// branch-and-bound, the rest bracketed and bisected (models/climb/events.hpp); the motion is
/// never time-stepped. Output samples are taken from the exact piecewise motion afterwards.
/// Lengths mm, angles rad, forces N, torques N mm.
#include <string>
#include <vector>

#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/models/climb/motion.hpp"
#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/models/stair_geometry.hpp"

namespace wheelleg {

enum class ContactModel { Rigid, Friction };
/// "rigid" / "friction".
std::string to_string(ContactModel m);

/// Physical steady-state tolerance: |hub(phi + 120 deg) - hub(phi) - (L, H)| <= 1 um. A
/// thousandth of a millimetre is a hundred times finer than the PLA spokes are printed, and
/// far below anything the body's pitch could show.
inline constexpr double kSteadyTolerance_mm = 1e-3;
/// Most steps simulated while waiting for the climb to settle (ClimbOptions::until_steady).
inline constexpr int kClimbStepCap = 150;

struct ClimbOptions {
  double output_step_rad = 0.25 * 3.14159265358979323846 / 180.0;  ///< output sampling
  double initial_angle_rad = 0;       ///< wheel angle at the start (body frame = world)
  double steady_tol_mm = kSteadyTolerance_mm;  ///< periodicity bound of the steady state
  /// Pivot phases in closed form (default); false uses the branch-and-bound root search for
  /// them too (a cross-check: both must give the same events).
  bool closed_form_pivots = true;
  /// Stop as soon as the climb is steady over two whole cycles (the stair's `steps` is then
  /// only a cap); false simulates every step and the landing.
  bool until_steady = false;
  ContactModel contact = ContactModel::Rigid;
  climb::WheelLoads loads;            ///< Friction: mu, torque limit, load cases (see pro3_wheel_loads)
  /// Only the verdict is wanted: the spoke-riser clearance is not computed (left 0) and the
  /// steady-state analysis samples every 1 deg (an exact divisor of 120 deg).
  bool verdict_only = false;
};

struct ClimbSample {
  double phi_rad = 0;            ///< forward wheel rotation since the start
  planar::Vec2 hub;
  double theta_rad = 0;          ///< body-to-world rotation (= initial - phi)
  planar::Vec2 contact;          ///< current contact point (world)
  ContactInfo info;
  MotionKind motion = MotionKind::Pivot;
};

struct ClimbResult {
  std::string status = "ok";     ///< "ok" or "cannot_climb"
  std::string reason;            ///< why it cannot climb ("" when ok)
  std::string jam;               ///< cannot_climb: "riser_face", "torque", "wedged", "no_support",
                                 ///< "slip", "no_progress", "rolled_off"
  double where_x_mm = 0;         ///< hub x where it stopped (cannot_climb)
  int where_step = 0;            ///< step of the stair part where it stopped (cannot_climb)
  ContactModel contact_model = ContactModel::Rigid;
  climb::WheelLoads loads;
  Pro3Wheel wheel;
  StairProfile stair;            ///< with approach/landing filled in
  std::vector<ClimbPhase> phases;
  std::vector<ClimbSample> samples;  ///< uniform in phi
  int steps_simulated = 0;       ///< steps of the flight the hub passed (until_steady may stop early)
  // Steady state: the trajectory over [steady_phi_start, steady_phi_end] satisfies
  // hub(phi + 2 pi / 3) = hub(phi) + (L, H) within steady_residual_mm.
  bool steady = false;
  double steady_phi_start_rad = 0, steady_phi_end_rad = 0;
  double steady_residual_mm = 0;
  int steady_from_step = 0;      ///< first step whose tread the hub is over in steady state
  /// |hub(phi + 120 deg) - hub(phi) - (L, H)| at the last output step where both ends are
  /// on the stair: the step-to-step drift left at the end (0 if never on the stair).
  double drift_mm = 0;
  // Spoke-riser check (over the whole climb).
  bool riser_hit = false;        ///< a riser face was touched (rigid: the jam; friction: a contact)
  double riser_clearance_mm = 0; ///< least gap between a riser face and the wheel parts not
                                 ///< resting on that riser's nosing (0 with a riser contact)
  int riser_clearance_step = 0;
  // Contact statistics (friction model; zero in the rigid model).
  int riser_contacts = 0;        ///< contacts made with riser faces
  double slip_mm = 0;            ///< total sliding distance at the contacts
  double max_friction_ratio = 0; ///< largest |F_t| / (mu |F_n|) used (1 where a contact slides)
  double max_torque_nm = 0;      ///< largest drive torque needed
  double max_push_n = 0;         ///< largest body push needed
  int slide_phases = 0, drop_phases = 0;

  /// "ok" (climbs and settles), "no_steady_state" (climbs but never settles) or
  /// "cannot_climb".
  std::string verdict() const;
  /// Exact hub position at rotation phi (within [0, last phase end]).
  planar::Vec2 hub_at(double phi_rad) const;
  double theta_at(double phi_rad) const;
};

/// Simulates the climb. Throws std::invalid_argument on a non-finite or non-positive stair
/// size, steps < 1, or a friction model without load cases (callers validate user input
/// first). Never throws for a stair the wheel cannot climb: that is status "cannot_climb"
/// with `reason`, `jam` and the place.
ClimbResult simulate_climb(const Pro3Wheel& wheel, const StairProfile& stair,
                           const ClimbOptions& options = {});

/// Wheel features in world coordinates at a pose (for checks and plots), in the order of
/// climb::wheel_features: every spoke arc, then the hub plate (when the wheel has one), and
/// every link; the owners say which part and spoke each one is.
struct WorldWheel {
  std::vector<planar::Arc> arcs;
  std::vector<planar::Segment> links;
  std::vector<climb::FeatureOwner> arc_owner, link_owner;
};
WorldWheel wheel_in_world(const Pro3Wheel& wheel, planar::Vec2 hub, double theta_rad);
WorldWheel wheel_in_world(const climb::WheelFeatures& features, planar::Vec2 hub, double theta_rad);

}  // namespace wheelleg
