#include "wheelleg/io/smoothness_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wheelleg/units.hpp"

namespace wheelleg::io {

nlohmann::json smoothness_report_json(const std::vector<AttitudeSample>& window, const SmoothnessRequest& req) {
  if (window.empty()) throw std::invalid_argument("smoothness_report_json: empty window");
  const std::vector<double> J = cost_series_rad(window, req.yaw);
  double mean = 0, rms = 0, lo = J.front(), hi = J.front();
  for (double j : J) mean += j, rms += j * j, lo = std::min(lo, j), hi = std::max(hi, j);
  mean /= static_cast<double>(J.size());
  rms = std::sqrt(rms / static_cast<double>(J.size()));

  std::size_t period = req.period_samples;
  std::string period_source = req.period_source;
  if (period == 0) {
    auto est = estimate_period_samples(J, 5, J.size() / 2);
    period = est.value_or(0);
    period_source = est ? "autocorrelation" : "none";
  }
  const CycleGaps gaps = mean_cycle_gap(J, period);
  nlohmann::json out = {
      {"status", gaps.cycles > 0 ? "ok" : "no_whole_cycle"},
      {"samples", J.size()},
      {"rate_hz", req.rate_hz},
      {"yaw_reference", req.yaw_name},
      {"J", {{"mean_deg", rad_to_deg(mean)}, {"rms_deg", rad_to_deg(rms)}, {"min_deg", rad_to_deg(lo)}, {"max_deg", rad_to_deg(hi)}}},
      {"cycles", {{"period_samples", period}, {"period_s", static_cast<double>(period) / req.rate_hz},
                  {"period_source", period_source}, {"count", gaps.cycles},
                  {"delta_J_bar_deg", gaps.cycles ? nlohmann::json(rad_to_deg(gaps.mean_gap_rad)) : nlohmann::json(nullptr)}}}};
  if (req.slope_deg) {
    const double slope_deg = *req.slope_deg;
    const double d = mean_deviation_rad(J, deg_to_rad(slope_deg));
    out["deviation"] = {{"slope_deg", slope_deg}, {"D_bar_deg", rad_to_deg(d)},
                        {"D_bar_pct", slope_deg != 0 ? nlohmann::json(100.0 * rad_to_deg(d) / slope_deg) : nlohmann::json(nullptr)}};
  }
  return out;
}

}  // namespace wheelleg::io
