#pragma once
/// @file robot.hpp
/// Fixed robot parameters (the "Model" side): plain structs filled from a robot file by
/// io/robot_io.hpp. Lengths in mm, angles in radians, masses in kg, forces in N.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wheelleg {

/// The paper's ROBOT SPECIFICATIONS table, one robot's column.
struct RobotSpecs {
  double body_length_mm = 0;
  double hip_to_hip_mm = 0;
  double body_width_mm = 0;
  double leg_to_leg_mm = 0;
  double body_height_mm = 0;
  double ground_to_hip_legged_mm = 0;
  double ground_clearance_legged_mm = 0;
  double rim_radius_mm = 0;        ///< wheel-leg (rim) radius in wheel mode
  double max_radius_mm = 0;        ///< maximum radius of the wheel-leg (leg mode)
  double total_mass_kg = 0;
  double body_mass_kg = 0;
  double module_mass_kg = 0;       ///< each wheel-leg module
  double battery_mass_kg = 0;
  int drive_motor_count = 0;       ///< DJI M3508 motors = wheel-leg modules
  std::string drive_motor;         ///< motor model name
  int push_rod_count = 0;          ///< electric push rods, whole robot
  int imu_count = 0;
  int power_meter_count = 0;
  int tb48_battery_count = 0;
  int power_bank_count = 0;
};

/// Drive train and actuator constants shared by both robots.
struct DriveTrain {
  double reduction_ratio = 0;      ///< planetary reducer, motor turns per output turn (39)
  double belt_ratio = 0;           ///< synchronous belt, output turns per wheel turn (1)
  double push_rod_force_n = 0;     ///< maximum force of one push rod
  double motor_torque_constant_nm_per_a = 0;  ///< at the motor rotor (assumption, see robot file)
  double motor_current_limit_a = 0;           ///< controller current limit (assumption)
  double gearbox_efficiency = 0;              ///< planetary reducer efficiency, 0..1 (assumption)
};

/// Wheel-stair contact (assumption: the paper gives no friction data).
struct ContactParams {
  double friction_coefficient = 0; ///< Coulomb coefficient mu, one value for every contact
};

/// Where the robot's mass sits (assumption: the paper gives no centre of mass).
struct MassDistribution {
  double cog_height_above_hub_line_mm = 0;  ///< body centre of mass above the line through the hubs
};

/// Leg clock of one SWhegPro legged mode (robot file dynamics/rim_modules/leg_clock/<mode>):
/// the shape of the paper's clock-driven trajectory (models/leg_clock.hpp); its period
/// follows from the commanded speed (sim/swhegpro_simulate.hpp). Assumptions: the paper
/// gives no values.
struct LegClockShape {
  double duty_factor = 0;          ///< t_s / T_c, in (0, 1)
  double theta_s_rad = 0;          ///< touchdown angle (0 = leg straight down)
  double theta_f_rad = 0;          ///< lift-off angle
};

/// SWhegPro module values of the MuJoCo model (robot file dynamics/rim_modules).
struct RimModuleDynamics {
  double rim_capsule_radius_mm = 0;          ///< half the rim's contact-edge thickness
  double position_gain_nm_per_rad = 0;       ///< legged modes: PD servo stiffness at the wheel
  double position_damping_nm_s_per_rad = 0;  ///< legged modes: PD servo damping at the wheel
  double default_speed_m_s = 0;              ///< forward speed when none is given
  double heading_gain_per_s = 0;             ///< the operator's heading hold: omega = -k yaw
  double settle_time_s = 0;                  ///< smoothness window starts after this
  double payload_density_kg_m3 = 0;          ///< --load-kg: a box of the body's footprint, this dense
  LegClockShape rhex_clock;                  ///< RHex mode (one half-rim opened, 2 pi per period)
  LegClockShape swheg_clock;                 ///< SWheg mode (both opened, pi per period)
};

/// A seeded field of boxes (uneven ground, pebbles): square cells of side cell_mm whose top
/// faces lie uniformly in [0, height_max_mm] above the ground plane.
struct RoughField {
  double cell_mm = 0;
  double height_max_mm = 0;
  double length_mm = 0;            ///< along the direction of travel, from its start
  double width_mm = 0;             ///< across, centred on the path
  double friction_coefficient = 0; ///< Coulomb mu of the field's top and side faces
};

/// Ground other than the robot file's contact surface (robot file dynamics/terrains).
/// Assumptions: the paper names its terrains (flat ground, grass, pebbles, uneven ground) but
/// gives no property of them.
struct TerrainParams {
  RoughField uneven;
  RoughField pebbles;
  double grass_friction_coefficient = 0;
  double grass_rolling_resistance_mm = 0;    ///< MuJoCo rolling friction: torque = this x normal force
  double grass_contact_time_constant_s = 0;  ///< softer than the default contact
};

/// Dynamic-model values the paper does not give (robot-file section "dynamics", every value a
/// labelled assumption). Used only by the MuJoCo export and simulation (sim/). Units in the
/// names; the parser checks ranges and that contact_time_constant_s >= 2 timestep_s (MuJoCo's
/// stability condition for soft contacts). spoke_capsule_radius_mm and
/// default_wheel_speed_rad_s are required with a "wheel_linkage" (SWhegPro3), rim_modules and
/// terrains with a "rim_transform" (SWhegPro).
struct DynamicsParams {
  double wheel_module_axial_inertia_kg_m2 = 0;      ///< module inertia about its axle
  double wheel_module_transverse_inertia_kg_m2 = 0; ///< about a wheel diameter
  double wheel_reflected_rotor_inertia_kg_m2 = 0;   ///< rotor inertia x reduction^2 (MuJoCo armature)
  double motor_max_speed_rad_s = 0;                 ///< no-load speed at the rotor
  double velocity_gain_nm_s_per_rad = 0;            ///< wheel-speed servo gain at the wheel
  double spoke_capsule_radius_mm = 0;               ///< half the contact edge's thickness
  double outline_max_chord_deviation_mm = 0;        ///< sagitta bound of the arc chords
  double wheel_width_mm = 0;                        ///< module width along the axle
  double contact_time_constant_s = 0;               ///< MuJoCo solref[0]
  double contact_damping_ratio = 0;                 ///< MuJoCo solref[1]
  double contact_impedance_min = 0;                 ///< MuJoCo solimp[0]
  double contact_impedance_max = 0;                 ///< MuJoCo solimp[1]
  double contact_impedance_width_mm = 0;            ///< MuJoCo solimp[2] (in mm here)
  double timestep_s = 0;                            ///< integration step
  double tip_over_pitch_limit_deg = 0;              ///< |pitch| beyond this: tipped over
  double tip_over_roll_limit_deg = 0;               ///< |roll| beyond this: tipped over
  double stall_window_s = 0;                        ///< stalled: progress below the minimum over this window
  double stall_min_progress_mm = 0;
  double default_wheel_speed_rad_s = 0;             ///< commanded wheel speed when none is given
  double approach_gap_mm = 0;                       ///< scene: flat gap before the first riser
  double landing_length_mm = 0;                     ///< scene: top landing length
  std::optional<RimModuleDynamics> rim_modules;     ///< SWhegPro modules
  std::optional<TerrainParams> terrains;            ///< uneven ground, grass, pebbles
};

/// How the spoke geometry is read from the printed linkage constants.
enum class SpokeReadingKind {
  /// Each spoke is a rigid body turning about a pivot P on the hub (r1 from the hub centre) by
  /// alpha2 (Eqs. alpha1, alpha2); its arc of radius r2 is centred at F, L3 from P, F on the hub
  /// centre when closed (docs/paper-notes.md §17). The default.
  PivotedArc,
  /// The chain's triangle L0 / alpha5 / alpha6 places the arc (centre L0 from the hub, root at
  /// L5), the link runs from the hub centre; the closed rim is a separate assumption
  /// (docs/paper-notes.md §10, §15).
  ChainTriangle,
};
/// "pivoted_arc" / "chain_triangle".
std::string to_string(SpokeReadingKind k);

/// One named spoke reading (robot file: an entry of wheel_linkage/spoke_readings).
struct SpokeReading {
  std::string name = "pivoted_arc";
  SpokeReadingKind kind = SpokeReadingKind::PivotedArc;
  /// ChainTriangle: the working surface is the chain's arc offset outwards by this much (0:
  /// the arc itself).
  double spoke_offset_mm = 0;
  /// PivotedArc: in the closed wheel, the angle at the hub centre from the pivot P to the arc's
  /// root, on the side F moves to (assumption; the reading ties it to theta3).
  double arc_root_from_pivot_rad = 0;
};

/// SWhegPro3 wheel-module linkage constants (paper, "Wheel Module Control").
struct Pro3Linkage {
  double theta0_rad = 0, theta1_rad = 0, theta2_rad = 0, theta3_rad = 0, theta4_rad = 0;
  double r1_mm = 0, r2_mm = 0, l_mm = 0;
  double L1_mm = 0, L2_mm = 0, L3_mm = 0;
  double L_arc_mm = 0;             ///< arc length of one curved spoke
  double rod_base_length_mm = 0;   ///< the 105 mm in (105 + x), Eq. (alpha1)
  double stroke_min_mm = 0;        ///< push-rod extension range (assumption, see robot file)
  double stroke_max_mm = 0;
  int spoke_count = 0;             ///< spokes per wheel (three-impeller: 3)
  /// The spoke reading in use (robot file: wheel_linkage/spoke_reading, the name of one of
  /// wheel_linkage/spoke_readings). Without readings in the file: pivoted_arc with the arc's
  /// root at theta3 from the pivot (docs/paper-notes.md §17).
  SpokeReading reading;
  /// Every reading the robot file names, in the file's order.
  std::vector<SpokeReading> spoke_readings;
  /// The reading named `name`, or nullptr.
  const SpokeReading* find_reading(const std::string& name) const {
    for (const auto& r : spoke_readings)
      if (r.name == name) return &r;
    return nullptr;
  }
};

/// SWhegPro half-rim transformation triangle (paper, "Transformation Control").
struct ProTransform {
  double centre_rod_mm = 0;        ///< |OA|: joint A lies on this circle about O (55 mm)
  double rod_base_x_mm = 0;        ///< push-rod base point B (98.4, -21.5) mm
  double rod_base_y_mm = 0;
  double closed_rod_mm = 0;        ///< push-rod length in wheel mode (theta_trans = 0); assumption
  double open_rod_mm = 0;          ///< push-rod length at the end of the stroke (leg mode); assumption
  double hub_centre_x_mm = 0;      ///< module axis H in the paper's frame (origin = rim hinge O); assumption
  double hub_centre_y_mm = 0;
  double rim_gap_mm = 0;           ///< arc-length gap between the two half-rims at each end; assumption
  double hub_radius_mm = 0;        ///< hub disc the rims must clear; assumption
};

/// A robot: its specifications, drive train, and the mechanism section it has.
struct Robot {
  std::string name;                ///< "swhegpro", "swhegpro3" or the file's own name
  std::string source;              ///< "builtin:<name>" or the file path it was read from
  std::string sha256;              ///< hash of the robot file's bytes (provenance)
  RobotSpecs specs;
  DriveTrain drive;
  ContactParams contact;
  MassDistribution mass;
  std::optional<DynamicsParams> dynamics;  ///< optional section "dynamics" (MuJoCo model)
  std::optional<Pro3Linkage> pro3;     ///< SWhegPro3 wheel linkage
  std::optional<ProTransform> pro;     ///< SWhegPro rim transformation
};

}  // namespace wheelleg
