#pragma once
/// @file attitude_log.hpp
/// Reader for IMU attitude logs in the SWheg CSV layout (../shared/data/swheg-logs/README.md):
/// a header row naming at least `yaw`, `pitch`, `roll` (radians; ZYX Euler) and optionally
/// `cost` (the original scripts' 1000 (pitch^2 + roll^2)); one sample per row, no time column.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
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

/// Most samples a log may hold (about 14 h at 100 Hz); a longer log is an input error.
inline constexpr std::size_t kMaxAttitudeSamples = 5'000'000;

/// Physical bounds of a cell (checked on reading, so no metric ever squares a 1e308).
/// Pitch and roll: at most one turn in magnitude, rad. ZYX Euler angles give pitch in
/// [-pi/2, pi/2] and roll in (-pi, pi]; some IMUs report [0, 2 pi).
inline constexpr double kMaxTiltAngle_rad = 2 * 3.14159265358979323846;
/// Yaw: an unwrapped heading of at most 10,000 turns in magnitude, rad.
inline constexpr double kMaxYawAngle_rad = 1e4 * kMaxTiltAngle_rad;
/// The cost column, 1000 (pitch^2 + roll^2): at most 1e5 (two angles of one turn give 79,000),
/// and not negative.
inline constexpr double kMaxLoggedCost = 1e5;

/// Reads a log. A missing file, a missing column, a row whose cell count differs from the
/// header's (a comma decimal "0,5" splits a cell in two), a non-numeric / non-finite cell
/// (plain decimal or exponent form only: no spaces, no "inf", no hex), a cell outside its
/// physical bound (kMaxTiltAngle_rad, kMaxYawAngle_rad, [0, kMaxLoggedCost]) or more than
/// kMaxAttitudeSamples rows throws InputError "<file>: line N: ...".
AttitudeLog read_attitude_log(const std::string& path);

/// The same for a log already in memory; `path` labels the errors.
AttitudeLog parse_attitude_log(std::string_view text, const std::string& path);

}  // namespace wheelleg::io
