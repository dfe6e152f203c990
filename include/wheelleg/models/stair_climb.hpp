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
#include <limits>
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
/// Most steps simulated while waiting for the climb to settle (ClimbOptions::until_steady), and
/// the length of the stair the return map's steps are taken on.
inline constexpr int kClimbStepCap = 150;
/// A multiplier |dP/ds| within this of 1 is marginal: from 1 mm away such an orbit needs more
/// than 6900 steps to come within 1 um, so the climb is not called steady (docs/paper-notes.md §19).
inline constexpr double kMarginalMultiplierBand = 1e-3;

struct ClimbOptions {
  double output_step_rad = 0.25 * 3.14159265358979323846 / 180.0;  ///< output sampling
  double initial_angle_rad = 0;       ///< wheel angle at the start (body frame = world)
  double steady_tol_mm = kSteadyTolerance_mm;  ///< periodicity bound of the steady state
  /// Pivot phases in closed form (default); false uses the branch-and-bound root search for
  /// them too (a cross-check: both must give the same events).
  bool closed_form_pivots = true;
  /// The verdict from the climb's periodic orbit (docs/paper-notes.md §19): the approach from
  /// the flat is simulated until the hub has passed the handover point (two maximum radii and
  /// one tread onto the stair, at least two treads), then the step-to-step return map P on the
  /// Poincare section decides (ClimbResult::orbit). false: simulate exactly the stair's steps
  /// and the landing, the verdict from the simulation (`climb --steps N`).
  bool until_steady = false;
  /// With until_steady: also simulate on from the handover until the climb repeats over two
  /// whole cycles (within steady_tol_mm; the stair's `steps` is the cap), for the trajectory,
  /// the statistics and the clearance. false: the approach and the orbit's cycle only (tables,
  /// designs, objectives); the verdict is the same either way.
  bool simulate_transient = true;
  /// With until_steady: the orbit decides (default). false: the verdict of the simulation
  /// alone, run until it repeats over two whole cycles or the stair's steps end (the rule before
  /// the return map; the cross-check test compares both).
  bool decide_by_orbit = true;
  /// With until_steady and not simulate_transient: a climb whose orbit analysis already rules
  /// out "ok" (a fast drift the map decides: no_steady_state or cannot_climb, whichever the
  /// simulation on to the landing would find) stops there. Its verdict is then "not ok" but
  /// not which of the two, and its statistics and clearance cover the approach only. For
  /// callers that use a climb only where it is "ok" (the rod-length objectives).
  bool stop_when_not_ok = false;
  /// The work skipped where it is proven not to change a result (docs/paper-notes.md §19.2):
  /// double-slide samples taken five at a time, rolling pairs and trig-root windows that cannot
  /// close, contacts looked for within r_max + 1 mm, riser clearances that cannot lower the
  /// least gap. false does all of it (a cross-check: both must give the same bytes).
  bool proven_skips = true;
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

/// One fixed point of the climb's return map (docs/paper-notes.md §19).
struct OrbitFixedPoint {
  double state_mm = 0;           ///< hub position along its tread from the nosing, at the section
  double multiplier = 0;         ///< dP/ds (central bracketed difference)
  double slope_left = 0, slope_right = 0;  ///< one-sided differences over 1e-4 mm
  bool stable = false;           ///< both |one-sided slopes| < 1
  bool marginal = false;         ///< |multiplier| within kMarginalMultiplierBand of 1
};

/// The climb's steady state as a periodic orbit of its step-to-step map P (until_steady).
///
/// Section: the wheel angle theta_section (mod one spoke pitch), chosen in the middle of the
/// longest sticking single-contact phase (pivot or roll) of the approach's last step before
/// the handover. State s: the hub's position along its tread from the tread's nosing, with
/// the wheel at rest on the stair at that angle (the lowest hub height at which no part of the
/// wheel enters the stair). P(s): the state one spoke pitch later, one step higher, computed
/// by the exact event machinery from rest (the contact model's own choice of motion from the
/// contacts touching there). Fixed points, multipliers and the fate of the approach's state
/// by models/periodic_orbit.hpp.
struct ClimbOrbit {
  bool analysed = false;         ///< the return map was analysed (until_steady and the approach reached the handover)
  bool found = false;            ///< the approach settles on a stable, non-marginal fixed point
  bool stable = false, marginal = false;
  double multiplier = 0;         ///< dP/ds at `fixed_point_mm` (0 without a fixed point)
  double fixed_point_mm = 0;     ///< the orbit's state (valid when has_fixed_point)
  bool has_fixed_point = false;
  int steps_to_settle = 0;       ///< found: the step from which the climb is within 1 um of the orbit
                                 ///< (handover step + steps from the multiplier)
  std::string fate;              ///< "settles", "drifts" (no steady state) or "jams" (cannot_climb)
  std::string method;
  double theta_section_rad = 0;  ///< section angle (body-to-world rotation, mod the spoke pitch)
  double phi_section_rad = 0;    ///< wheel rotation of the approach's handover crossing
  int section_step = 0;          ///< step whose nosing the handover state is measured from
  /// The map describes this climb and decides its verdict: the restart from rest continues the
  /// simulated climb one pitch past the section, and the orbit crosses the section in a sticking
  /// single contact. When false the simulation decides (`not_deciding` says why).
  bool decides = true;
  std::string not_deciding;
  bool fixed_point_sticks = false;  ///< found: the orbit's crossing one pitch on is a pivot or a roll
  bool fixed_point_on_corner = false;  ///< found: the orbit's contact at the section is at a tread's or riser's end
  bool fast_drift = false;       ///< no orbit and a drift >= L / 16 per step: the climb is followed
                                 ///< over the L / |drift| + 1 steps it takes to cross a tread
  double start_state_mm = 0;     ///< the approach's state at the handover
  double drift_mm = 0;           ///< P(s) - s there: the drift per step the map gives
  int evaluations = 0;           ///< steps of P computed
  bool scanned = false;          ///< the whole tread of states was scanned
  std::vector<OrbitFixedPoint> fixed_points;  ///< every fixed point found (scan)
  /// Two spoke pitches of the orbit from the section (phi from 0), on `section_step`.
  std::vector<ClimbPhase> cycle;
  ContactInfo contact;           ///< the contact at the fixed point's section crossing
  double contact_from_nosing_mm = 0;  ///< that contact's distance along its stair part from the nosing
  /// No orbit reached (not verdict_only): where the next spoke touches down along itself (arc
  /// length from the spoke's root; its tip is L_Arc away) in the step from the approach's state
  /// and in the step after it; NaN when that contact is not on a spoke's arc.
  double contact_along_spoke_mm = std::numeric_limits<double>::quiet_NaN();
  double contact_along_spoke_next_mm = std::numeric_limits<double>::quiet_NaN();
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
  /// until_steady: the periodic orbit, which decides the verdict.
  ClimbOrbit orbit;
  /// until_steady with simulate_transient: a jam the simulation met after the orbit had decided
  /// (beyond the steps a fast drift is followed): the trajectory ends there, the verdict is the
  /// orbit's. Empty otherwise.
  std::string transient_jam, transient_reason;
  int transient_where_step = 0;

  /// "ok" (climbs and settles), "no_steady_state" (climbs but never settles) or
  /// "cannot_climb". With until_steady the orbit decides: ok when the approach settles on a
  /// stable orbit; no_steady_state when it drifts (no stable orbit, a marginal one, or one the
  /// approach does not reach); cannot_climb when the climb jams, in the simulated approach or
  /// where the map's drift carries it.
  std::string verdict() const;
  /// The steady cycle extended periodically, hub(phi + k p) = hub(phi) + k (L, H): with
  /// until_steady the orbit's cycle (phi from the section), else the latest verified steady
  /// cycle of the simulation. `steady_cycle_start_rad` is the first angle of that cycle.
  /// Only when steady.
  planar::Vec2 steady_hub(double phi_rad) const;
  double steady_cycle_start_rad() const;
  /// Exact hub position at rotation phi (within [0, last phase end]).
  planar::Vec2 hub_at(double phi_rad) const;
  double theta_at(double phi_rad) const;
};

/// Why a climb that does not jam is not steady ("" when it is): from the orbit (until_steady:
/// no fixed point, a repelling or marginal one, or one the approach does not reach, with the
/// map's drift per step), or from the simulation (the drift left after the stair's steps).
std::string no_steady_state_reason(const ClimbResult& climb);

/// Simulates the climb. Throws std::invalid_argument on a non-finite or non-positive stair
/// size, steps < 1, or a friction model without load cases (callers validate user input
/// first). Never throws for a stair the wheel cannot climb: that is status "cannot_climb"
/// with `reason`, `jam` and the place.
ClimbResult simulate_climb(const Pro3Wheel& wheel, const StairProfile& stair,
                           const ClimbOptions& options = {});

/// The return map's rest pose: the lowest hub height at hub x `hub_x_mm` and body-to-world
/// rotation `theta_rad` at which no part of the wheel enters the stair (approach/landing filled
/// in as simulate_climb does). A wheel carried from below (a contact whose normal points up)
/// is at this height; tests check it against the simulated poses.
double climb_rest_height(const Pro3Wheel& wheel, const StairProfile& stair, double hub_x_mm, double theta_rad);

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
