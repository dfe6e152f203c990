#pragma once
/// @file mjcf_export.hpp
/// MuJoCo model (MJCF XML) of a wheel-leg robot and an optional staircase, generated as a
/// string from the robot file (no I/O, no MuJoCo call). Issue 11; model and assumptions in
/// docs/paper-notes.md section 14.
///
/// Frames: world x forward (the climbing direction), y left, z up; SI units inside the MJCF
/// (m, kg, s, rad, N m), converted from the library's mm at this edge. The robot is a free
/// body box (the ROBOT SPECIFICATIONS body dimensions; its mass is the total mass minus the
/// modules, its centre of mass `mass_distribution.cog_height_above_hub_line_mm` above the hub
/// line, inertia of a uniform box) carrying the wheel modules on hinge joints about y. Each
/// module has the robot file's module mass and the "dynamics" inertias, and a velocity servo
/// (gain `velocity_gain_nm_s_per_rad`) whose torque is limited to the wheel torque the drive
/// train can give, Kt * I_max * reduction * belt * efficiency.
///
/// Spokes (SWhegPro3): the exact outline of models/pro3_wheel.hpp at the requested extension
/// (paper, "Parameters of the Wheels", "Wheel Module Control"; notes section 10), in the
/// wheel's x-z plane, under the robot's spoke reading. Each arc is split into equal chords
/// whose sagitta is at most `outline_max_chord_deviation_mm`; the link (pivot -> root, or hub
/// -> root in the chain reading) is one straight piece. Every chord and link is a capsule of
/// radius `spoke_capsule_radius_mm`. The pivoted reading's hub plate (radius r1) is a
/// cylinder along the axle of radius r1 + spoke_capsule_radius_mm: the same 6 mm of pad
/// thickness as every spoke piece, so the MuJoCo wheel is the exact outline swept by a disc.
/// The largest distance between the chain's centreline and the exact outline (both ways,
/// sampled) is computed and stated.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/sim/mjcf_common.hpp"

namespace wheelleg::sim {

struct MjcfRequest {
  std::optional<double> extension_mm;  ///< push-rod extension; default fully opened (stroke_max_mm)
  std::optional<double> wheelbase_mm;  ///< front-rear hub distance; default (axles - 1) specs.hip_to_hip_mm
  /// Wheel modules, in left/right pairs; default specs.drive_motor_count. Another count keeps
  /// the body's mass and the hip-to-hip spacing between neighbouring axles, and lengthens the
  /// body box by the added wheelbase (the paper's six-wheeled SWhegPro3, "Wheels Number Selection").
  std::optional<int> modules;
  std::optional<StairScene> stair;     ///< staircase scene; none: flat ground only
  bool ground = true;                  ///< false: no ground and no stair (free-fall checks)
};

/// One wheel's capsule chain, wheel frame, mm (planar x forward, y up = MJCF x, z).
/// The capsules of mjcf_common's capsule_chain, plus the hub plate (issue 18: a contact part once
/// the spokes open; in the hull, the reach and the lowest point) and the reading they were cut from.
struct SpokeChain : CapsuleChain {
  double hub_radius_mm = 0;             ///< hub plate of the exact outline (0: none); the cylinder adds the capsule radius
  std::string spoke_reading;            ///< the robot's spoke reading
};

/// Where things are in the exported model, SI-free (mm), for callers and tests.
struct MjcfLayout {
  double extension_mm = 0, wheelbase_mm = 0, track_mm = 0;
  double total_mass_kg = 0, body_mass_kg = 0, module_mass_kg = 0;
  int modules = 0;
  std::vector<std::string> wheel_names;        ///< body names, e.g. "wheel_front_left"
  std::vector<planar::Vec2> hub_xy_mm;         ///< hub positions in the body frame (x, y)
  double initial_hub_height_mm = 0;            ///< hub z at the start (wheels 1 mm above ground)
  double wheel_torque_limit_nm = 0;            ///< actuator force range, at the wheel
  std::optional<StairScene> stair;
  std::vector<double> riser_x_mm;              ///< x of riser k (k = 1 .. steps) in the world
  SpokeChain chain;
};

struct MjcfModel {
  std::string xml;     ///< the whole self-contained MJCF document
  MjcfLayout layout;
};

/// The robot's "dynamics" section; InputError naming --robot when it has none.
const DynamicsParams& require_dynamics(const Robot& robot);

/// Builds the capsule chain of the SWhegPro3 wheel at `extension_mm` (throws InputError
/// naming `--extension` outside the stroke or where the chain is not assembled).
SpokeChain pro3_spoke_chain(const Robot& robot, std::optional<double> extension_mm);

/// The wheel torque the drive train can give, N m at the wheel:
/// motor_torque_constant * motor_current_limit * reduction * belt * gearbox_efficiency.
double wheel_torque_limit_nm(const DriveTrain& d);

/// Generates the MJCF. Requires the robot's "dynamics" and "wheel_linkage" sections
/// (InputError naming --robot otherwise); InputError naming the flag for an extension outside
/// the stroke, a wheelbase at which the wheels would overlap (below two maximum radii), or a
/// stair with steps outside [0, kMaxStairSteps], a non-positive tread or a negative riser
/// (`--stair`).
MjcfModel export_mjcf(const Robot& robot, const MjcfRequest& req);

/// Summary for `wheelleg export mjcf --json`: layout, masses, the chain's deviation, limits.
nlohmann::json mjcf_summary_json(const Robot& robot, const MjcfLayout& layout);

}  // namespace wheelleg::sim
