#include "wheelleg/sim/hub_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wheelleg::sim {

namespace {
double distance_to_polyline(planar::Vec2 p, const std::vector<planar::Vec2>& line) {
  double best = INFINITY;
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, planar::distance(p, planar::Segment{line[i - 1], line[i]}));
  return line.size() == 1 ? planar::norm(p - line[0]) : best;
}
double distance_to_periodic(planar::Vec2 q, const PeriodicPath& ref) {
  const double k0 = std::floor((q.x - ref.cycle.front().x) / ref.period.x);
  double best = INFINITY;
  for (double k = k0 - 1; k <= k0 + 1; k += 1) best = std::min(best, distance_to_polyline(q - k * ref.period, ref.cycle));
  return best;
}

void check_reference(const PeriodicPath& ref) {
  if (ref.cycle.size() < 2 || !(ref.period.x > 0))
    throw std::invalid_argument("hub path comparison: a reference cycle of at least 2 points and a forward period");
}

/// Mean distance to the periodic path of every `stride`-th sample shifted by (dx, 0).
double mean_shifted(const std::vector<planar::Vec2>& path, const PeriodicPath& ref, double dx, std::size_t stride) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < path.size(); i += stride, ++n) sum += distance_to_periodic({path[i].x + dx, path[i].y}, ref);
  return n ? sum / static_cast<double>(n) : 0.0;
}
}  // namespace

PathDifference compare_to_periodic(const std::vector<planar::Vec2>& path, const PeriodicPath& ref) {
  check_reference(ref);
  PathDifference d;
  d.samples = path.size();
  if (path.size() < 2) return d;
  double xmin = INFINITY, xmax = -INFINITY;
  for (const auto& q : path) xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
  double cmin = INFINITY, cmax = -INFINITY;
  for (const auto& c : ref.cycle) cmin = std::min(cmin, c.x), cmax = std::max(cmax, c.x);
  // Whole copies k of the cycle inside the samples' x span.
  const double k_lo = std::ceil((xmin - cmin) / ref.period.x), k_hi = std::floor((xmax - cmax) / ref.period.x);
  if (k_hi < k_lo) return d;
  d.available = true;
  // Samples -> periodic path: the copies next to the sample's cycle index.
  double sum = 0;
  for (const auto& q : path) {
    const double best = distance_to_periodic(q, ref);
    d.to_reference_max_mm = std::max(d.to_reference_max_mm, best);
    sum += best;
  }
  d.to_reference_mean_mm = sum / static_cast<double>(path.size());
  // Periodic path -> samples: every point of every whole copy of the cycle in that span.
  d.whole_cycles = static_cast<int>(k_hi - k_lo) + 1;
  for (double k = k_lo; k <= k_hi; k += 1)
    for (const auto& c : ref.cycle) d.from_reference_max_mm = std::max(d.from_reference_max_mm, distance_to_polyline(c + k * ref.period, path));
  d.max_mm = std::max(d.to_reference_max_mm, d.from_reference_max_mm);
  return d;
}

AlignedDifference compare_aligned(const std::vector<planar::Vec2>& path, const PeriodicPath& ref, double max_shift_mm) {
  check_reference(ref);
  if (!(max_shift_mm > 0) || !std::isfinite(max_shift_mm)) throw std::invalid_argument("compare_aligned: max_shift_mm > 0");
  AlignedDifference a;
  // Coarse scan on every other sample, then a scan ten times finer around the best.
  double best = INFINITY;
  const double coarse = max_shift_mm / kAlignCoarseSteps;
  for (int i = -kAlignCoarseSteps; i <= kAlignCoarseSteps; ++i) {
    const double m = mean_shifted(path, ref, i * coarse, 2);
    if (m < best) best = m, a.shift_mm = i * coarse;
  }
  const double centre = a.shift_mm;
  for (int i = -10; i <= 10; ++i) {
    const double dx = std::clamp(centre + i * coarse / 10, -max_shift_mm, max_shift_mm);
    const double m = mean_shifted(path, ref, dx, 2);
    if (m < best) best = m, a.shift_mm = dx;
  }
  std::vector<planar::Vec2> shifted(path);
  for (auto& q : shifted) q.x += a.shift_mm;
  a.difference = compare_to_periodic(shifted, ref);
  return a;
}

}  // namespace wheelleg::sim
