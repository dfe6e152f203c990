#pragma once
/// @file smoothness.hpp
/// The paper's motion-smoothness metrics on body attitude (IMU) series:
///   J(phi, theta, psi) = sqrt(phi^2 + theta^2 + psi^2)            (Eq. 1, "Wheels Number Selection")
///   D_bar = (1/T) sum_i (J_i - S)                                 (Eq. "Deviation")
///   DeltaJ_bar = (1/N) sum_cycles (J_max - J_min)                 (Eq. "Delta J")
/// Angles in radians. Yaw is a heading, not a disturbance: it is referenced first (see
/// YawReference), otherwise J would be dominated by the direction the robot happens to face.
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace wheelleg {

struct AttitudeSample {
  double roll_rad = 0;   ///< phi
  double pitch_rad = 0;  ///< theta
  double yaw_rad = 0;    ///< psi (heading)
};

/// How yaw enters J: deviation from the mean heading, from a least-squares linear trend
/// (a robot that turns slowly), or not at all (the paper's SWhegPro3 stair case, where
/// "the yaw angle and the roll angle equal 0").
enum class YawReference { Mean, LinearTrend, Ignore };

/// Eq. (1). Templated so it can be differentiated; all arguments in radians.
template <typename T>
T cost_J(const T& roll, const T& pitch, const T& yaw) {
  using std::sqrt;
  return sqrt(roll * roll + pitch * pitch + yaw * yaw);
}

/// J_i for every sample, radians. Yaw is unwrapped (continuous across +-pi) before the
/// reference is removed.
std::vector<double> cost_series_rad(const std::vector<AttitudeSample>& samples, YawReference yaw);

/// Eq. (Deviation): mean of (J_i - S); slope_rad is the stair slope S. Requires a non-empty J.
double mean_deviation_rad(const std::vector<double>& J, double slope_rad);

struct CycleGaps {
  std::size_t period_samples = 0;
  std::size_t cycles = 0;          ///< N whole cycles used (a trailing partial cycle is dropped)
  double mean_gap_rad = 0;         ///< DeltaJ_bar
  std::vector<double> gaps_rad;    ///< J_max - J_min of each cycle
};

/// Eq. (Delta J) over consecutive whole cycles of `period_samples` starting at sample 0.
/// Requires period_samples >= 2 and at least one whole cycle; otherwise cycles = 0.
CycleGaps mean_cycle_gap(const std::vector<double>& J, std::size_t period_samples);

/// The fundamental period of a series, in samples: the first lag in [min_lag, max_lag] whose
/// normalised autocorrelation is a positive local maximum within 10 % of the highest such
/// peak (multiples of the period peak almost as high). nullopt when the series is constant
/// or has no peak.
std::optional<std::size_t> estimate_period_samples(const std::vector<double>& x, std::size_t min_lag,
                                                   std::size_t max_lag);

/// The estimate with its confidence: the normalised (unbiased) autocorrelation of the series
/// at the chosen lag, in (0, 1]; near 1 the series repeats itself closely with that period,
/// below about 0.5 the "period" is weak and the cycle metrics depend on the window.
struct PeriodEstimate {
  std::size_t period_samples = 0;
  double autocorrelation = 0;
};
std::optional<PeriodEstimate> estimate_period(const std::vector<double>& x, std::size_t min_lag, std::size_t max_lag);

}  // namespace wheelleg
