#include "wheelleg/models/smoothness.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {
std::vector<double> unwrap(const std::vector<AttitudeSample>& s) {
  std::vector<double> y(s.size());
  double offset = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) {
      double d = s[i].yaw_rad - s[i - 1].yaw_rad;
      if (d > kPi) offset -= 2 * kPi;
      else if (d < -kPi) offset += 2 * kPi;
    }
    y[i] = s[i].yaw_rad + offset;
  }
  return y;
}
}  // namespace

// Eq. (1) over a series, with the heading referenced as documented in the header.
std::vector<double> cost_series_rad(const std::vector<AttitudeSample>& samples, YawReference ref) {
  const std::size_t n = samples.size();
  std::vector<double> yaw = unwrap(samples);
  std::vector<double> yaw_dev(n, 0.0);
  if (n > 0 && ref == YawReference::Mean) {
    double mean = std::accumulate(yaw.begin(), yaw.end(), 0.0) / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) yaw_dev[i] = yaw[i] - mean;
  } else if (n > 1 && ref == YawReference::LinearTrend) {
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double t = static_cast<double>(i);
      st += t, sy += yaw[i], stt += t * t, sty += t * yaw[i];
    }
    double dn = static_cast<double>(n);
    double slope = (dn * sty - st * sy) / (dn * stt - st * st);
    double icept = (sy - slope * st) / dn;
    for (std::size_t i = 0; i < n; ++i) yaw_dev[i] = yaw[i] - (icept + slope * static_cast<double>(i));
  }
  std::vector<double> J(n);
  for (std::size_t i = 0; i < n; ++i) J[i] = cost_J(samples[i].roll_rad, samples[i].pitch_rad, yaw_dev[i]);
  return J;
}

// Eq. (Deviation).
double mean_deviation_rad(const std::vector<double>& J, double slope_rad) {
  double sum = 0;
  for (double j : J) sum += j - slope_rad;
  return sum / static_cast<double>(J.size());
}

// Eq. (Delta J).
CycleGaps mean_cycle_gap(const std::vector<double>& J, std::size_t period) {
  CycleGaps g;
  g.period_samples = period;
  if (period < 2) return g;
  g.cycles = J.size() / period;
  for (std::size_t c = 0; c < g.cycles; ++c) {
    double lo = J[c * period], hi = lo;
    for (std::size_t i = c * period; i < (c + 1) * period; ++i) lo = std::min(lo, J[i]), hi = std::max(hi, J[i]);
    g.gaps_rad.push_back(hi - lo);
  }
  if (g.cycles > 0)
    g.mean_gap_rad = std::accumulate(g.gaps_rad.begin(), g.gaps_rad.end(), 0.0) / static_cast<double>(g.cycles);
  return g;
}

std::optional<std::size_t> estimate_period_samples(const std::vector<double>& x, std::size_t min_lag,
                                                   std::size_t max_lag) {
  const auto e = estimate_period(x, min_lag, max_lag);
  if (!e) return std::nullopt;
  return e->period_samples;
}

std::optional<PeriodEstimate> estimate_period(const std::vector<double>& x, std::size_t min_lag, std::size_t max_lag) {
  const std::size_t n = x.size();
  if (n < 4 || min_lag < 1) return std::nullopt;
  max_lag = std::min(max_lag, n / 2);
  if (max_lag <= min_lag) return std::nullopt;
  double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n);
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  if (var <= 0) return std::nullopt;
  auto r = [&](std::size_t lag) {
    double s = 0;
    for (std::size_t i = 0; i + lag < n; ++i) s += (x[i] - mean) * (x[i + lag] - mean);
    return s / var * static_cast<double>(n) / static_cast<double>(n - lag);  // unbiased
  };
  std::vector<double> ac(max_lag + 2, 0.0);
  for (std::size_t k = min_lag - 1; k <= max_lag + 1 && k < n; ++k) ac[k] = r(k);
  // Multiples of the period are peaks of (nearly) the same height: take the first peak
  // within 10 % of the highest one, which is the fundamental period.
  std::vector<std::size_t> peaks;
  double best_v = 0;
  for (std::size_t k = min_lag; k <= max_lag; ++k) {
    if (ac[k] > 0 && ac[k] >= ac[k - 1] && ac[k] > ac[k + 1]) {
      peaks.push_back(k);
      best_v = std::max(best_v, ac[k]);
    }
  }
  for (std::size_t k : peaks)
    if (ac[k] >= 0.9 * best_v) return PeriodEstimate{k, std::min(1.0, ac[k])};
  return std::nullopt;
}

}  // namespace wheelleg
