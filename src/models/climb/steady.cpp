// Steady state of a climb (see climb/steady.hpp).
#include "wheelleg/models/climb/steady.hpp"

#include <algorithm>
#include <cmath>

#include "wheelleg/models/climb/contact.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::climb {

using planar::Vec2;

// Section "Wheelbase Identification": "all wheels will follow the same ideal trajectory";
// the periodic part of that trajectory is what the wheelbase study measures.
SteadyState analyse_steady_state(const std::vector<SteadySample>& samples, double output_step_rad, double L,
                                 double H, double x_last, double tol,
                                 const std::function<Vec2(double)>& hub_at, double pitch_rad) {
  SteadyState out;
  const double pitch = pitch_rad;
  const std::size_t shift = static_cast<std::size_t>(std::llround(pitch / output_step_rad));
  const bool exact_shift = std::fabs(static_cast<double>(shift) * output_step_rad - pitch) < 1e-9;
  std::size_t run_start = 0, best_start = 0, best_len = 0;
  double worst = 0, best_worst = 0;
  bool in_run = false;
  for (std::size_t i = 0; i + shift < samples.size(); ++i) {
    const Vec2 a = samples[i].hub;
    const Vec2 b = exact_shift ? samples[i + shift].hub : hub_at(samples[i].phi_rad + pitch);
    const double r = planar::norm(b - a - Vec2{L, H});
    // Both ends and the contact must lie on the stair proper, not on the approach/landing.
    const bool on_stair = samples[i].contact.x > 0 && samples[i + shift].contact.x < x_last &&
                          samples[i + shift].part != StairPart::Landing && samples[i].part != StairPart::Ground;
    if (on_stair) out.drift_mm = r;
    if (r <= tol && on_stair) {
      if (!in_run) { in_run = true; run_start = i; worst = 0; }
      worst = std::max(worst, r);
      const std::size_t len = i - run_start + 1;
      if (len > best_len) { best_len = len; best_start = run_start; best_worst = worst; }
    } else {
      in_run = false;
    }
  }
  if (best_len > shift) {
    out.steady = true;
    out.phi_start_rad = samples[best_start].phi_rad;
    out.phi_end_rad = samples[best_start + best_len - 1].phi_rad + pitch;
    out.residual_mm = best_worst;
    out.from_step = clamped_int(std::floor(samples[best_start].hub.x / L)) + 1;
  }
  return out;
}

bool repeats_over_two_cycles(const std::function<Vec2(double)>& hub_at, double phi_now, double step, double L,
                             double H, double tol, double pitch_rad) {
  const double pitch = pitch_rad;
  // A few output steps more than one cycle of starting angles, so that the analysis of the
  // output samples (a run longer than one cycle) sees the same steady state.
  const double span = pitch + 4 * step;
  const double a = phi_now - pitch - span;
  if (a < 0) return false;
  const int n = static_cast<int>(std::ceil(span / step));
  for (int i = 0; i <= n; ++i) {
    const double phi = a + span * static_cast<double>(i) / static_cast<double>(n);
    if (planar::norm(hub_at(phi + pitch) - hub_at(phi) - Vec2{L, H}) > tol) return false;
  }
  return true;
}

}  // namespace wheelleg::climb
