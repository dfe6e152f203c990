#pragma once
/// @file swhegpro_mjcf.hpp
/// MuJoCo model (MJCF XML) of SWhegPro, its six (or four) wheel-leg modules in wheel, RHex or
/// SWheg mode, on one terrain (sim/terrain.hpp). Issue 20; model and assumptions in
/// docs/paper-notes.md section 18. A string from the robot file: no I/O, no MuJoCo call.
///
/// Body: a free box with the ROBOT SPECIFICATIONS body dimensions; its mass is the total mass
/// minus the six modules (so that the six-module robot weighs the table's total exactly),
/// centre of mass `mass_distribution/cog_height_above_hub_line_mm` above the hub line. With a
/// load, a uniform box of sand (dynamics/rim_modules/payload_density_kg_m3) of the body's
/// footprint on its top face.
///
/// Modules: `specifications/hip_to_hip_mm` between neighbouring axles (three axles, or two
/// for four modules: a front and a rear pair at the same pitch), `leg_to_leg_mm` between the
/// left and right module planes, named as the paper's phase table (RF RM RR LF LM LR; four
/// modules RF RR LF LR). Each is a hinge about y carrying the module mass, the dynamics
/// inertias and the rotor's reflected inertia, and its two half-rims as capsule chains of the
/// exact outline of models/pro_sleg.hpp (the geometry of `export outline --robot swhegpro`):
///   - wheel mode: both push rods at closed_rod_mm (the 100 mm rim);
///   - RHex mode: half-rim 0 opened (the leg), half-rim 1 closed (it stays inside the legs'
///     reach, clear of flat ground);
///   - SWheg mode: both opened (the point-symmetric S).
/// The opened rod defaults to the length at which the S-leg reaches the table's maximum radius
/// (`specifications/max_radius_mm`); `rod_mm` overrides it within the stroke. The rims are
/// rigid during a run (the paper transforms at rest).
///
/// Drive: one MuJoCo `general` actuator per module with force = ctrl - kp q - kv qdot and the
/// drive train's torque limit (sim/mjcf_export.hpp wheel_torque_limit_nm): a velocity servo in
/// wheel mode (kp = 0, kv = velocity_gain_nm_s_per_rad, ctrl = kv omega_ref) and a PD position
/// servo with speed feed-forward in the legged modes (kp, kv of dynamics/rim_modules,
/// ctrl = kp q_ref + kv qdot_ref).
///
/// Hinge angle q: 0 is the outline as drawn; positive rolls forward (the planar outline turns
/// clockwise). The leg clock's theta = 0 ("leg straight down") is the hinge angle at which
/// half-rim 0's farthest point lies straight below the hub: q = theta + q_down.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/planar.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/sim/mjcf_common.hpp"
#include "wheelleg/sim/terrain.hpp"

namespace wheelleg::sim {

enum class ProMode { Wheel, RHex, SWheg };
/// "wheel", "rhex", "swheg".
std::string pro_mode_name(ProMode m);
/// InputError naming `flag` for another name.
ProMode parse_pro_mode(const std::string& name, const std::string& flag);

/// Largest payload a request may add, kg.
inline constexpr double kMaxLoad_kg = 100.0;

struct SwhegproMjcfRequest {
  ProMode mode = ProMode::SWheg;
  int modules = 6;                       ///< 4 or 6
  std::optional<double> rod_mm;          ///< the opened half-rims' push-rod length (legged modes)
  TerrainSpec terrain;
  double load_kg = 0;                    ///< payload on the body, [0, kMaxLoad_kg]
  std::vector<double> initial_angle_rad; ///< hinge angle of each module at the start; empty: all 0
  /// Name of a rough field's elevation file, which the MJCF names (export writes it beside
  /// the MJCF as <stem>.field.bin; simulate keeps it in memory).
  std::string field_file = "wheelleg.field.bin";
};

struct SwhegproLayout {
  ProMode mode = ProMode::SWheg;
  int modules = 0;
  std::vector<std::string> module_names;   ///< body names, in the phase table's order
  std::vector<planar::Vec2> hub_xy_mm;     ///< hub positions in the body frame (x, y)
  double module_pitch_mm = 0, track_mm = 0;
  double rod_mm[2] = {0, 0};               ///< push-rod length of half-rim 0 and 1
  double opening_rad[2] = {0, 0};          ///< theta_trans of half-rim 0 and 1
  double outline_max_radius_mm = 0;        ///< exact outline, without the capsules
  CapsuleChain chain;                      ///< both half-rims: half-rim 0's pieces first
  std::size_t rim0_pieces = 0;
  double leg_down_angle_rad = 0;           ///< q_down: hinge angle putting half-rim 0's farthest point straight down
  double rolling_radius_mm = 0;            ///< outline radius + capsule radius (wheel mode: the rolling radius)
  double total_mass_kg = 0, body_mass_kg = 0, module_mass_kg = 0, payload_kg = 0, payload_height_mm = 0;
  double wheel_torque_limit_nm = 0;
  std::string servo;                       ///< "velocity" (wheel) or "position" (legged)
  double kp_nm_per_rad = 0, kv_nm_s_per_rad = 0;
  std::vector<double> initial_angle_rad;
  double initial_body_z_mm = 0;            ///< hub line height at the start (lowest point 1 mm above the ground or field)
  double rear_x_mm = 0, front_x_mm = 0;    ///< the robot's extent along x at the start (world)
  TerrainLayout terrain;
};

struct SwhegproModel {
  std::string xml;       ///< the MJCF document; self-contained except a rough field's elevation file
  std::vector<std::pair<std::string, std::string>> files;  ///< files the MJCF names (name, bytes)
  SwhegproLayout layout;
};

/// The modules' capsule chain, reach and leg direction for `mode` at the opened rod
/// `rod_mm` (default as in the file comment), without a scene. InputError naming --rod outside
/// the stroke or given in wheel mode, --robot without rim_transform or dynamics/rim_modules.
SwhegproLayout swhegpro_modules(const Robot& robot, ProMode mode, std::optional<double> rod_mm, int modules);

/// Generates the MJCF. InputError naming the flag: --modules other than 4 or 6, --load-kg
/// outside [0, kMaxLoad_kg], --rod as swhegpro_modules, --terrain needing a section the robot
/// file lacks; --robot without dynamics.
SwhegproModel export_swhegpro_mjcf(const Robot& robot, const SwhegproMjcfRequest& req);

/// Summary for `wheelleg export mjcf --robot swhegpro --json`.
nlohmann::json swhegpro_mjcf_summary_json(const Robot& robot, const SwhegproLayout& layout);
/// The terrain block of the summaries: kind, text, friction, rolling resistance, and the
/// rough field's cells and height statistics or the risers.
nlohmann::json terrain_summary_json(const TerrainLayout& t);

}  // namespace wheelleg::sim
