#include "wheelleg/sim/sim_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::sim {

AttitudeSample attitude_of_quaternion(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  AttitudeSample s;
  s.roll_rad = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  s.pitch_rad = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  s.yaw_rad = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return s;
}

int named_id(const mjModel_* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model lacks \"" + name + "\"");
  return id;
}

void check_duration(double duration_s, double max_s) {
  if (!std::isfinite(duration_s) || duration_s < kMinDuration_s || duration_s > max_s)
    throw InputError("--duration: expected [" + io::format_number(kMinDuration_s) + ", " + io::format_number(max_s) +
                     "] s (at least one attitude sample), got " + io::format_number(duration_s));
}

long attitude_stride(double timestep_s) {
  const double stride = 1.0 / (kAttitudeRate_hz * timestep_s);
  if (std::fabs(stride - std::round(stride)) > 1e-9 || std::round(stride) < 1)
    throw InputError("--robot: dynamics/timestep_s must divide the " + io::format_number(1.0 / kAttitudeRate_hz) +
                     " s attitude period");
  return std::lround(stride);
}

StatusRules::StatusRules(const DynamicsParams& dyn, double back_limit_mm)
    : dyn_(dyn), back_limit_mm_(back_limit_mm),
      stall_samples_(static_cast<std::size_t>(std::lround(dyn.stall_window_s * kAttitudeRate_hz))) {}

bool StatusRules::check(const AttitudeSample& a, const std::vector<double>& xs, bool goal_reached,
                        const std::string& goal_reason) {
  const std::size_t n = xs.size();
  const double bx = xs.back();
  body_x_max_ = std::max(body_x_max_, bx);
  if (std::fabs(a.pitch_rad) > deg_to_rad(dyn_.tip_over_pitch_limit_deg) ||
      std::fabs(a.roll_rad) > deg_to_rad(dyn_.tip_over_roll_limit_deg)) {
    status_ = "tipped_over";
    reason_ = "body pitch " + io::format_number(rad_to_deg(a.pitch_rad), 4) + " deg, roll " +
              io::format_number(rad_to_deg(a.roll_rad), 4) + " deg beyond the limits (" +
              io::format_number(dyn_.tip_over_pitch_limit_deg) + ", " + io::format_number(dyn_.tip_over_roll_limit_deg) + " deg)";
  } else if (body_x_max_ - bx > back_limit_mm_) {
    status_ = "fell_back";
    reason_ = "the body moved " + io::format_number(body_x_max_ - bx, 4) + " mm back from the farthest it reached";
  } else if (goal_reached) {
    status_ = "climbed";
    reason_ = goal_reason;
  } else if (n > stall_samples_ && bx - xs[n - 1 - stall_samples_] < dyn_.stall_min_progress_mm) {
    status_ = "stalled";
    reason_ = "the body advanced " + io::format_number(bx - xs[n - 1 - stall_samples_], 4) + " mm in the last " +
              io::format_number(dyn_.stall_window_s) + " s";
  }
  return !status_.empty();
}

void StatusRules::finish(const std::string& reason) {
  if (!status_.empty()) return;
  status_ = "duration_reached";
  reason_ = reason;
}

}  // namespace wheelleg::sim
