#pragma once
/// @file sim_run.hpp
/// The run plumbing both robots' simulations share (sim/simulate.hpp for SWhegPro3,
/// sim/swhegpro_simulate.hpp for SWhegPro): attitude from the body quaternion, named ids,
/// the 100 Hz sample stride, and the status rules. MuJoCo's types are forward-declared only.
///
/// Status rules (checked at every attitude sample; thresholds from the robot file's
/// "dynamics" section), in this order, the first that holds ending the run:
///   - "tipped_over": |pitch| > tip_over_pitch_limit_deg or |roll| > tip_over_roll_limit_deg;
///   - "fell_back": the body is more than `back_limit_mm` behind the farthest it has reached;
///   - "climbed": the caller's goal holds (every hub on the top landing);
///   - "stalled": the body advanced less than stall_min_progress_mm over stall_window_s.
/// A run that reaches none of them before its duration ends "duration_reached".
#include <cstddef>
#include <string>
#include <vector>

#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/robot.hpp"

struct mjModel_;

namespace wheelleg::sim {

/// Attitude sample rate, Hz (the SWheg logs' rate).
inline constexpr double kAttitudeRate_hz = 100.0;
/// Shortest duration a request may ask for, s: one attitude sample.
inline constexpr double kMinDuration_s = 1.0 / kAttitudeRate_hz;

/// Checks `--duration` against [kMinDuration_s, max_s] (at least one attitude sample).
/// InputError naming --duration otherwise.
void check_duration(double duration_s, double max_s);

/// ZYX Euler angles (yaw about z, pitch about y, roll about x) of a unit quaternion in
/// MuJoCo's order (w, x, y, z), radians.
AttitudeSample attitude_of_quaternion(const double* q);

/// The id of a named model element (mjtObj `type`); std::runtime_error when the generated
/// model lacks it (an internal failure).
int named_id(const mjModel_* m, int type, const std::string& name);

/// Integration steps per 100 Hz attitude sample. InputError naming --robot when the robot
/// file's timestep does not divide the sample period.
long attitude_stride(double timestep_s);

/// The status rules of the file comment over one run's samples.
class StatusRules {
 public:
  StatusRules(const DynamicsParams& dyn, double back_limit_mm);
  /// Call once per sample, after appending body_x_mm to `body_x_history` (the whole run's
  /// samples so far). Returns true when a rule ends the run; status() and reason() say which.
  bool check(const AttitudeSample& a, const std::vector<double>& body_x_history, bool goal_reached,
             const std::string& goal_reason);
  const std::string& status() const { return status_; }
  const std::string& reason() const { return reason_; }
  /// Marks the run as ended by its duration (when no rule ended it).
  void finish(const std::string& reason);

 private:
  const DynamicsParams& dyn_;
  double back_limit_mm_;
  std::size_t stall_samples_;
  double body_x_max_ = -1e300;
  std::string status_, reason_;
};

}  // namespace wheelleg::sim
