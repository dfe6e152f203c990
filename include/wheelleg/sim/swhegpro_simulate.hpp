#pragma once
/// @file swhegpro_simulate.hpp
/// SWhegPro in MuJoCo (issue 20; docs/paper-notes.md section 18): the exported model
/// (sim/swhegpro_mjcf.hpp) walking or rolling straight ahead on one terrain, in-process, no
/// display, deterministic (single-threaded MuJoCo, fixed inputs: the same request gives the
/// same bytes). All physics is MuJoCo's; this code only commands the modules and records.
///
/// Commands (paper, "Control"):
///   - wheel mode: the differential drive (models/closed_forms.hpp, paper Eq. omega_Right /
///     omega_Left) with omega_desired = 0: every module at v / R, R the rolling radius
///     (exact rim outline + capsule radius), through the velocity servo;
///   - RHex and SWheg modes: each module tracks its clock trajectory theta_k(t) of the gait
///     schedule (models/gait.hpp make_gait_schedule: the tables `wheelleg gait` writes), hinge
///     angle q = theta + q_down, through the PD servo with the clock's speed fed forward. The
///     clock's shape (duty factor, theta_s, theta_f) is dynamics/rim_modules/leg_clock/<mode>;
///     its period follows from the speed: the stance legs sweep their arc at the body's speed,
///     t_s = R (theta_f - theta_s) / v and T_c = t_s / duty factor, R the rolling radius (some
///     leg group is always in stance, so the body moves at the stance legs' speed).
/// Heading hold (the paper's robots are steered by an operator): the yaw-rate command
/// omega = -k psi (k = dynamics/rim_modules/heading_gain_per_s, psi the body's yaw from the
/// start heading), capped at |omega d / 2| <= v / 2 (d = leg_to_leg_mm), turns each side's
/// speed to v -+ omega d / 2 as the paper's differential drive does: in wheel mode its wheel
/// speeds; in the legged modes each leg's stance sweep theta_f - theta_s scaled by its side's
/// share of v, latched at the leg's touchdown (theta_s, t_s, T_c and the phases unchanged, so
/// without a turn command the trajectory is the gait table's).
/// Start: released with its lowest point 1 mm above the ground (or a rough field's highest
/// box) at the clock's t = 0 pose.
///
/// Status (sim/sim_run.hpp): tipped_over, fell_back (one tread on a stair, one leg length
/// elsewhere), climbed (stair or step: every hub beyond the last riser by a leg length and
/// above its top), stalled, duration_reached (the normal end on level ground).
///
/// Smoothness window: level ground and a step from settle_time_s to the end; a stair while the
/// body centre is over the flight (first to last riser). Cycles: one gait period (legged) or
/// half a module turn (wheel mode: the two half-rims). Yaw about its linear trend (the robot is
/// commanded straight; a steady heading drift is not shaking). Slope S: the stair's, 0 on
/// level ground (then D_bar is the mean J), none on a step.
///
/// Power: per motor, the mechanical power at the module tau omega (actuator force times hinge
/// speed) over the window: its mean, and the mean of its positive part (the motors do not
/// recover braking work); SR = sum of the positive means / (M g v), M the total mass with any
/// load and v the body's mean forward speed over the window (paper, "Power experiment": the
/// paper's P is the battery power the meter measured, ours mechanical; notes section 18).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/gait.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/sim/sim_run.hpp"
#include "wheelleg/sim/swhegpro_mjcf.hpp"

namespace wheelleg::sim {

/// Longest simulated time a SWhegPro request may ask for, s (bounds the step count up front).
inline constexpr double kProMaxDuration_s = 60.0;
/// Duration when none is given: level ground, s.
inline constexpr double kProDefaultDuration_s = 5.0;
/// Duration when none is given: a stair or a step, s (the run normally ends at "climbed").
inline constexpr double kProDefaultClimbDuration_s = 30.0;
/// Fastest commanded speed a request may give, m/s (the robot's no-load module speed bounds it further).
inline constexpr double kProMaxSpeed_m_s = 2.0;

struct SwhegproSimRequest {
  ProMode mode = ProMode::SWheg;
  std::string gait = "tripod";            ///< legged modes: a name of models/gait.hpp
  int modules = 6;                        ///< 4 or 6
  std::optional<double> rod_mm;           ///< legged modes: the opened half-rims' push rod
  TerrainSpec terrain;
  std::optional<double> speed_m_s;        ///< default dynamics/rim_modules/default_speed_m_s
  double load_kg = 0;
  std::optional<double> duration_s;       ///< default kProDefaultDuration_s (kProDefaultClimbDuration_s with risers)
  ProgressFn progress;                    ///< simulated time in 100 Hz samples of the duration; never changes the result
};

struct MotorStats {
  std::string name;
  double mean_power_w = 0;                ///< mean of max(tau omega, 0) over the window
  double mean_net_power_w = 0;            ///< mean of tau omega over the window
  double mean_abs_torque_nm = 0;          ///< at the module, over the window
  double peak_abs_torque_nm = 0;
  double torque_saturated_fraction = 0;   ///< share of the window's steps at the torque limit
  double rms_tracking_error_rad = 0;      ///< legged: q - q_ref over the window; wheel: omega - omega_ref (rad/s)
  double max_tracking_error_rad = 0;
  double turned_rad = 0;                  ///< hinge angle change over the run
  double contact_time_s = 0;              ///< time with at least one rim contact, over the run
};

struct SwhegproSimResult {
  std::string status, reason;
  double time_s = 0, duration_s = 0;
  double speed_cmd_m_s = 0;
  std::string gait;                       ///< "" in wheel mode
  std::optional<GaitSchedule> schedule;   ///< legged modes
  double wheel_speed_cmd_rad_s = 0;       ///< wheel mode: the differential drive's module speed
  std::vector<AttitudeSample> attitude;   ///< 100 Hz from t = 0
  std::vector<double> body_x_mm, body_z_mm;
  std::size_t window_from = 0, window_to = 0;
  std::size_t period_samples = 0;
  std::vector<MotorStats> motors;
  double mean_speed_m_s = 0;              ///< body's mean forward speed over the window
  double mean_power_w = 0;                ///< sum of the motors' mean positive power over the window
  std::optional<double> specific_resistance;  ///< nullopt when the body did not advance over the window
  double max_lateral_drift_mm = 0;        ///< largest |y| of the body centre over the run (straight ahead is y = 0)
  double max_abs_yaw_rad = 0;             ///< largest heading error the heading hold saw
  double mean_abs_yaw_rate_cmd_rad_s = 0; ///< mean |omega| it commanded
  /// True when the body drifted so far sideways that an outer rim left a rough field's width.
  bool left_field = false;
  int steps_climbed = 0;                  ///< risers every hub is past and above
  std::optional<double> climb_time_s;
  int mujoco_warnings = 0;
  SwhegproLayout layout;
};

/// Runs the simulation. InputError naming the flag, before any work: --mode/--gait/--modules
/// as export_swhegpro_mjcf, --gait in wheel mode, --speed above kProMaxSpeed_m_s, below
/// min_pro_speed_m_s (what the stall rule can tell from a stall) or
/// needing a module speed (wheel speed, or the clock's flight speed) above the motors'
/// no-load speed, --duration outside [kMinDuration_s, kProMaxDuration_s] or running the robot off the end
/// of a rough field, --load-kg, --rod, --terrain; --robot without the sections.
/// std::runtime_error when MuJoCo rejects the generated model (an internal failure).
SwhegproSimResult simulate_swhegpro(const Robot& robot, const SwhegproSimRequest& req);

/// Slowest forward speed that can be told from a stall, m/s: stall_min_progress_mm per
/// stall_window_s of the robot file (swhegpro: 20 mm / 3 s = 0.00667 m/s). Slower runs
/// could only end "stalled". InputError without a "dynamics" section.
double min_pro_speed_m_s(const Robot& robot);

/// The summary printed by `wheelleg simulate --robot swhegpro --json`: status, times, the
/// smoothness block (the `wheelleg smoothness --json` shape, over the window), per-motor
/// power, torque and tracking, SR, the gait, the terrain, the MuJoCo version and every setting.
nlohmann::json swhegpro_summary_json(const Robot& robot, const SwhegproSimResult& r);

}  // namespace wheelleg::sim
