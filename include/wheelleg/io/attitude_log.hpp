#pragma once
/// @file attitude_log.hpp
/// Reader for IMU attitude logs in the SWheg CSV layout (../shared/data/swheg-logs/README.md):
/// a header row naming at least `yaw`, `pitch`, `roll` (radians; ZYX Euler) and optionally
/// `cost` (the original scripts' 1000 (pitch^2 + roll^2)); one sample per row, no time column.
#include <optional>
#include <string>
#include <vector>

#include "wheelleg/models/smoothness.hpp"

namespace wheelleg::io {

struct AttitudeLog {
  std::string path;
  std::vector<AttitudeSample> samples;
  std::vector<double> logged_cost;  ///< the `cost` column when present, else empty
};

/// The SWheg scripts' logged cost, 1000 (pitch^2 + roll^2) with angles in radians (not the
/// paper's J; docs/paper-notes.md section 8).
inline double swheg_logged_cost(const AttitudeSample& s) {
  return 1000.0 * (s.pitch_rad * s.pitch_rad + s.roll_rad * s.roll_rad);
}

/// A log in the SWheg layout `cost,yaw,pitch,roll` (radians, cost = swheg_logged_cost), one
/// row per sample, numbers in shortest round-trip form (the same samples give the same
/// bytes). read_attitude_log reads it back unchanged.
std::string attitude_log_csv(const std::vector<AttitudeSample>& samples);

/// Reads a log. A missing file, a missing column, or a non-numeric / non-finite cell throws
/// InputError "<file>: line N: column 'pitch': expected a finite number, got ...".
AttitudeLog read_attitude_log(const std::string& path);

}  // namespace wheelleg::io
