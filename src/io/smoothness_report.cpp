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
  nlohmann::json confidence = nullptr;
  nlohmann::json warnings = nlohmann::json::array();
  if (period == 0) {
    auto est = estimate_period(J, 5, J.size() / 2);
    period = est ? est->period_samples : 0;
    period_source = est ? "autocorrelation" : "none";
    if (est) {
      confidence = est->autocorrelation;
      if (est->autocorrelation < 0.5)
        warnings.push_back("weak period: autocorrelation " + std::to_string(est->autocorrelation).substr(0, 4) +
                           " at the estimated lag; give --period");
      // Windows of the same log must agree: the two halves of this window, estimated alone.
      const std::size_t half = J.size() / 2;
      if (half >= 4 * est->period_samples) {
        const std::vector<double> a(J.begin(), J.begin() + static_cast<std::ptrdiff_t>(half)),
            b(J.begin() + static_cast<std::ptrdiff_t>(half), J.end());
        const auto ea = estimate_period(a, 5, a.size() / 2), eb = estimate_period(b, 5, b.size() / 2);
        auto differs = [&](const std::optional<PeriodEstimate>& e) {
          return !e || std::abs(static_cast<double>(e->period_samples) - static_cast<double>(period)) >
                           0.1 * static_cast<double>(period);
        };
        if (differs(ea) || differs(eb))
          warnings.push_back("the halves of the window give other periods (" +
                             (ea ? std::to_string(ea->period_samples) : std::string("none")) + " and " +
                             (eb ? std::to_string(eb->period_samples) : std::string("none")) + " samples, whole window " +
                             std::to_string(period) + "); give --period");
      }
    }
  }
  const CycleGaps gaps = mean_cycle_gap(J, period);
  if (period > 0 && gaps.cycles < 3)
    warnings.push_back("the window holds " + std::to_string(gaps.cycles) +
                       " whole cycles, fewer than three: DeltaJ_bar rests on too few cycles");
  nlohmann::json out = {
      {"status", gaps.cycles > 0 ? "ok" : "no_whole_cycle"},
      {"samples", J.size()},
      {"rate_hz", req.rate_hz},
      {"yaw_reference", req.yaw_name},
      {"J", {{"mean_deg", rad_to_deg(mean)}, {"rms_deg", rad_to_deg(rms)}, {"min_deg", rad_to_deg(lo)}, {"max_deg", rad_to_deg(hi)}}},
      {"cycles", {{"period_samples", period}, {"period_s", static_cast<double>(period) / req.rate_hz},
                  {"period_source", period_source}, {"period_confidence", confidence}, {"count", gaps.cycles},
                  {"delta_J_bar_deg", gaps.cycles ? nlohmann::json(rad_to_deg(gaps.mean_gap_rad)) : nlohmann::json(nullptr)}}}};
  out["warnings"] = warnings;
  if (req.slope_deg) {
    const double slope_deg = *req.slope_deg;
    const double d = mean_deviation_rad(J, deg_to_rad(slope_deg));
    out["deviation"] = {{"slope_deg", slope_deg}, {"D_bar_deg", rad_to_deg(d)},
                        {"D_bar_pct", slope_deg != 0 ? nlohmann::json(100.0 * rad_to_deg(d) / slope_deg) : nlohmann::json(nullptr)}};
  }
  return out;
}

}  // namespace wheelleg::io
