#pragma once
/// @file smoothness_report.hpp
/// The JSON block of the paper's smoothness metrics (J, D_bar, DeltaJ_bar; paper Eq. 1,
/// "Deviation", "Delta J"; docs/paper-notes.md section 8) over one window of attitude
/// samples. One home for `wheelleg smoothness --json` and `wheelleg simulate --json`, so
/// both print the same shape from the same code.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/smoothness.hpp"

namespace wheelleg::io {

struct SmoothnessRequest {
  YawReference yaw = YawReference::Mean;
  std::string yaw_name = "mean";          ///< printed as "yaw_reference"
  std::size_t period_samples = 0;         ///< 0: estimate by autocorrelation (lags 5 .. n/2)
  std::string period_source = "given";    ///< printed when period_samples > 0
  std::optional<double> slope_deg;        ///< stair slope S, degrees: enables "deviation" (D_bar)
  double rate_hz = 100.0;                 ///< sample rate, for "period_s"
};

/// {"status": "ok" | "no_whole_cycle", "samples", "rate_hz", "yaw_reference",
///  "J": {"mean_deg", "rms_deg", "min_deg", "max_deg"},
///  "cycles": {"period_samples", "period_s", "period_source", "period_confidence" (the
///  autocorrelation at the estimated lag; null for a given period), "count", "delta_J_bar_deg"
///  (null without a whole cycle)}, "warnings": [text: fewer than three cycles, a weak period, the
///  halves of the window disagreeing about the period], and with a slope "deviation": {"slope_deg", "D_bar_deg",
///  "D_bar_pct" (null for S = 0)}}. Angles in degrees. Throws std::invalid_argument when
/// `window` is empty.
nlohmann::json smoothness_report_json(const std::vector<AttitudeSample>& window, const SmoothnessRequest& req);

}  // namespace wheelleg::io
