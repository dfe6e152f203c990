#pragma once
/// @file simulate.hpp
/// Dynamic stair climb of the exported MJCF model (sim/mjcf_export.hpp) in MuJoCo, through its
/// C API, in-process and without a display (issue 11; docs/paper-notes.md section 14). All
/// physics is MuJoCo's: this code only commands constant wheel speeds, steps the model and
/// records what happens.
///
/// Status rules (sim/sim_run.hpp; checked at every attitude sample, 100 Hz; thresholds from
/// the robot file's "dynamics" section):
///   - "tipped_over": |pitch| > tip_over_pitch_limit_deg or |roll| > tip_over_roll_limit_deg;
///   - "fell_back": the body is more than one tread (flat ground: one maximum wheel radius)
///     behind the farthest it has reached;
///   - "climbed": every hub is past the last riser by more than a maximum wheel radius;
///   - "stalled": the body advanced less than stall_min_progress_mm over stall_window_s;
///   - "duration_reached": none of the above before the duration ran out.
/// The run stops at the first of them. Attitude is the body's ZYX Euler angles (yaw about z,
/// pitch about y, roll about x; x forward, y left, z up, so climbing nose-up gives a negative
/// pitch), radians.
///
/// Deterministic: MuJoCo runs single-threaded with fixed inputs, so the same request gives
/// the same result and the same JSON bytes.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/recording.hpp"
#include "wheelleg/sim/sim_run.hpp"

namespace wheelleg::sim {

/// Longest simulated time a request may ask for, s (bounds the step count up front).
inline constexpr double kMaxDuration_s = 120.0;
/// Duration when none is given, s. Runs normally end earlier, at their status.
inline constexpr double kDefaultDuration_s = 60.0;
/// Slowest commanded wheel speed that can be told from a stall, rad/s: at it, a hub on the
/// robot's largest radius (specs.max_radius_mm) advances exactly the stall rule's
/// stall_min_progress_mm per stall_window_s. Slower runs could only end "stalled", and the
/// measured spoke period (divided by the turn rate) would grow without bound. swhegpro3:
/// 20 / (3 x 220) = 0.0303 rad/s. Throws InputError without a "dynamics" section.
double min_wheel_speed_rad_s(const Robot& robot);

struct SimRequest {
  StairScene stair;                       ///< steps = 0: flat ground (library only)
  std::optional<double> extension_mm;     ///< default fully opened
  std::optional<double> wheelbase_mm;     ///< default (axles - 1) specs.hip_to_hip_mm
  std::optional<int> modules;             ///< wheel modules; default specs.drive_motor_count (MjcfRequest::modules)
  std::optional<double> speed_rad_s;      ///< commanded wheel speed; default dynamics.default_wheel_speed_rad_s
  std::optional<double> duration_s;       ///< default kDefaultDuration_s, at most kMaxDuration_s
  ProgressFn progress;                    ///< simulated time in 100 Hz samples of the duration; never changes the result
  bool record = false;                    ///< also record the solids and every body's pose per sample (a replay)
};

struct WheelStats {
  std::string name;
  double mean_abs_torque_nm = 0;          ///< at the wheel, over the run
  double peak_abs_torque_nm = 0;
  double torque_saturated_fraction = 0;   ///< share of steps at the torque limit
  double turned_rad = 0;                  ///< hinge angle at the end
  double contact_time_s = 0;              ///< time with at least one contact
  double slip_distance_mm = 0;            ///< integral of the mean tangential contact-point speed
};

struct SimResult {
  std::string status;                     ///< see the file comment
  std::string reason;                     ///< one sentence for people
  int steps_climbed = 0;                  ///< risers that every rear hub is past
  double time_s = 0;                      ///< simulated time at the end of the run
  std::optional<double> climb_time_s;     ///< when "climbed"
  double speed_rad_s = 0, duration_s = 0;
  std::vector<AttitudeSample> attitude;   ///< 100 Hz from t = 0
  std::vector<double> body_x_mm, body_z_mm;  ///< body frame origin (hub-line midpoint), per sample
  std::vector<double> front_wheel_angle_rad; ///< first module's hinge angle, per sample
  std::vector<int> steps_climbed_series;  ///< steps_climbed as it stood at each sample
  /// Hub centre of each module (layout.wheel_names order) per sample: world (x, z), mm,
  /// i.e. the kinematic model's planar frame once x is taken from the first riser.
  std::vector<std::vector<planar::Vec2>> hub_path_mm;
  std::size_t window_from = 0, window_to = 0;  ///< samples with every hub on the flight
  std::size_t period_samples = 0;         ///< one spoke pitch at the measured wheel speed
  std::vector<WheelStats> wheels;
  int mujoco_warnings = 0;                ///< MuJoCo warning count (0 expected)
  double slope_rad = 0;                   ///< stair slope atan(H / L)
  MjcfLayout layout;
  std::optional<SimRecording> recording;  ///< with SimRequest::record: solids and poses at each sample
};

/// Runs the simulation. InputError naming the flag for invalid or unreachable settings:
/// `--tread`, `--riser` outside (0, 10000] / (0, 1000] mm, `--steps` outside
/// [0, kMaxStairSteps], `--extension` outside the stroke, `--wheelbase` below two maximum
/// wheel radii, `--speed` non-positive or above the motor's no-load speed at the wheel,
/// `--duration` outside (0, kMaxDuration_s]; `--robot` without a "dynamics" section.
/// std::runtime_error when MuJoCo rejects the generated model (an internal failure).
SimResult simulate(const Robot& robot, const SimRequest& req);

/// The summary printed by `wheelleg simulate --json`: status, steps, times, the smoothness
/// block (same shape as `wheelleg smoothness --json`, over the window), per-wheel torque and
/// slip, the MuJoCo version and every setting.
nlohmann::json simulation_summary_json(const Robot& robot, const SimResult& r);

/// MuJoCo's version string (mj_versionString()) and number (mj_version()).
std::string mujoco_version_string();
int mujoco_version_number();

}  // namespace wheelleg::sim
