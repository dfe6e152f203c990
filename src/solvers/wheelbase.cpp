// Wheelbase identification (paper, section "Wheelbase Identification"). See wheelbase.hpp.
#include "wheelleg/solvers/wheelbase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

#include "nlopt_start.hpp"

#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

using planar::Vec2;

PeriodicTrajectory::PeriodicTrajectory(const ClimbResult& climb) : climb_(&climb) {
  if (!climb.steady) throw std::invalid_argument("the climb has no steady state");
  period_ = climb.wheel.spoke_pitch_rad();  // one step per spoke
  L_ = climb.stair.tread_mm;
  H_ = climb.stair.riser_mm;
  // The periodic orbit's cycle, or the latest whole simulated cycle verified periodic together
  // with the next one (ClimbResult::steady_hub).
  phi_base_ = climb.steady_cycle_start_rad();
}

double PeriodicTrajectory::slope_rad() const { return std::atan2(H_, L_); }

Vec2 PeriodicTrajectory::hub(double phi) const { return climb_->steady_hub(phi); }

namespace {
// The rear angle phi_r < phi_f with |hub(phi_f) - hub(phi_r)| = W, searched from `guess`
// (walking in 1 deg steps to a bracket, then Illinois regula falsi to 1e-12 rad). Returns
// NaN when the walk passes `phi_min` (the trajectory does not reach that far back).
template <typename HubFn>
double rear_angle(const HubFn& hub, double phi_f, double W, double guess, double phi_min) {
  const Vec2 f = hub(phi_f);
  auto delta = [&](double phi_r) { return planar::norm(f - hub(phi_r)) - W; };
  const double h = 1.0 * kPi / 180.0;
  double a = std::max(phi_min, std::min(guess, phi_f)), da = delta(a);
  double b = a, db = da;
  if (da < 0) {  // too close: walk back until at least W away
    while (db < 0) {
      if (b <= phi_min) return std::numeric_limits<double>::quiet_NaN();
      a = b; da = db; b = std::max(phi_min, b - h); db = delta(b);
    }
    std::swap(a, b);
    std::swap(da, db);  // a: far (>= 0), b: near (< 0)
  } else {       // far enough: walk forward until closer than W
    while (db >= 0) {
      a = b; da = db; b = std::min(phi_f, b + h); db = delta(b);
      if (b >= phi_f) break;
    }
  }
  int side = 0;
  for (int it = 0; it < 200 && std::fabs(b - a) > 1e-12; ++it) {
    const double c = (a * db - b * da) / (db - da);
    const double dc = delta(c);
    if (dc == 0) return c;
    if (dc > 0) { a = c; da = dc; if (side == -1) db *= 0.5; side = -1; }
    else { b = c; db = dc; if (side == 1) da *= 0.5; side = 1; }
  }
  return 0.5 * (a + b);
}
}  // namespace

// Paper, section "Wheelbase Identification": "all wheels will follow the same ideal
// trajectory"; the RMSE of the motion is minimised. The cost J(phi, theta, psi) =
// sqrt(phi^2 + theta^2 + psi^2) (section "Wheels Number Selection") is |pitch| here, and
// D-bar / Delta-J follow Eqs. "Deviation" and "Delta J" (section "Moving Smoothness").
WheelbaseEval evaluate_wheelbase(const PeriodicTrajectory& t, double W, int samples,
                                 std::vector<BodySample>* series) {
  if (!(W > 0) || !std::isfinite(W) || samples < 8)
    throw std::invalid_argument("evaluate_wheelbase: wheelbase must be > 0, samples >= 8");
  const double S = t.slope_rad();
  const Vec2 n{-std::sin(S), std::cos(S)};
  const auto N = static_cast<std::size_t>(samples);
  std::vector<BodySample> v(N);
  // Initial guess: the period covers the slope length sqrt(L^2 + H^2) in 120 deg.
  const double per_rad = std::hypot(t.tread_mm(), t.riser_mm()) / t.period_rad();
  double guess = t.phi_base_rad() - W / per_rad;
  for (std::size_t j = 0; j < N; ++j) {
    BodySample& b = v[j];
    b.front_phi_rad = t.phi_base_rad() + t.period_rad() * static_cast<double>(j) / static_cast<double>(N);
    b.rear_phi_rad = rear_angle([&t](double p) { return t.hub(p); }, b.front_phi_rad, W, guess,
                                -std::numeric_limits<double>::infinity());
    guess = b.rear_phi_rad + t.period_rad() / static_cast<double>(N);
    b.front_hub = t.hub(b.front_phi_rad);
    b.rear_hub = t.hub(b.rear_phi_rad);
    b.centre = 0.5 * (b.front_hub + b.rear_hub);
    const Vec2 d = b.front_hub - b.rear_hub;
    b.pitch_rad = std::atan2(d.y, d.x);
    b.deviation_mm = planar::dot(n, b.centre);
  }
  double mean = 0;
  for (const auto& b : v) mean += b.deviation_mm;
  mean /= static_cast<double>(N);
  WheelbaseEval e;
  e.wheelbase_mm = W;
  double ss = 0, sp = 0, ph = 0, phmin = 1e300, phmax = -1e300;
  std::vector<double> J;  // the paper's cost, Eq. (1), with roll = yaw = 0 on a straight stair
  J.reserve(N);
  for (auto& b : v) {
    b.deviation_mm -= mean;
    ss += b.deviation_mm * b.deviation_mm;
    sp += (b.pitch_rad - S) * (b.pitch_rad - S);
    J.push_back(cost_J(0.0, b.pitch_rad, 0.0));
    const double p = b.front_phi_rad - b.rear_phi_rad;
    ph += p;
    phmin = std::min(phmin, p);
    phmax = std::max(phmax, p);
  }
  const double dn = static_cast<double>(N);
  e.rmse_mm = std::sqrt(ss / dn);
  e.pitch_rmse_deg = rad_to_deg(std::sqrt(sp / dn));
  e.cost_mean_deviation_deg = rad_to_deg(mean_deviation_rad(J, S));
  e.cost_gap_deg = rad_to_deg(mean_cycle_gap(J, N).mean_gap_rad);  // one steady cycle
  e.phase_mean_deg = rad_to_deg(ph / dn);
  e.phase_min_deg = rad_to_deg(phmin);
  e.phase_max_deg = rad_to_deg(phmax);
  if (series) *series = std::move(v);
  return e;
}

double wheelbase_lower_bound_mm(const Pro3Wheel& wheel) { return 2.0 * wheel.max_radius_mm; }

double wheelbase_default_upper_mm(double lo_mm, double tread_mm, double riser_mm) {
  return lo_mm + std::hypot(tread_mm, riser_mm);
}

std::string nlopt_result_name(int code) {
  switch (code) {
    case 1: return "SUCCESS";
    case 2: return "STOPVAL_REACHED";
    case 3: return "FTOL_REACHED";
    case 4: return "XTOL_REACHED";
    case 5: return "MAXEVAL_REACHED";
    case 6: return "MAXTIME_REACHED";
    case -1: return "FAILURE";
    case -2: return "INVALID_ARGS";
    case -3: return "OUT_OF_MEMORY";
    case -4: return "ROUNDOFF_LIMITED";
    case -5: return "FORCED_STOP";
    default: return "UNKNOWN(" + std::to_string(code) + ")";
  }
}

namespace {
struct ObjData {
  const PeriodicTrajectory* t;
  int samples;
};
double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  (void)grad;  // derivative-free
  const auto* d = static_cast<const ObjData*>(data);
  return evaluate_wheelbase(*d->t, x[0], d->samples).rmse_mm;
}
}  // namespace

// Paper, section "Wheelbase Identification": sweep the wheelbase, take the RMSE minimum;
// the lower bound keeps the wheels from interfering (section "Wheels Number Selection": the
// robot must be long enough "to avoid wheels from interfering with each other").
WheelbaseStudy solve_wheelbase(const PeriodicTrajectory& t, const Pro3Wheel& wheel,
                               const WheelbaseSweepOptions& o) {
  WheelbaseStudy s;
  const double bound = wheelbase_lower_bound_mm(wheel);
  s.lo_mm = o.min_mm > 0 ? o.min_mm : bound;
  s.hi_mm = o.max_mm > 0 ? o.max_mm : wheelbase_default_upper_mm(s.lo_mm, t.tread_mm(), t.riser_mm());
  s.step_mm = o.step_mm;
  if (!std::isfinite(s.lo_mm) || !std::isfinite(s.hi_mm) || !(s.hi_mm > s.lo_mm))
    throw std::invalid_argument("wheelbase range is empty or inverted");
  if (!(o.step_mm > 0) || !std::isfinite(o.step_mm))
    throw std::invalid_argument("wheelbase step must be positive");
  if (s.lo_mm < bound - 1e-9)
    throw std::invalid_argument("wheelbase lower bound below two maximum wheel radii");
  const double n_f = std::floor((s.hi_mm - s.lo_mm) / o.step_mm + 1e-9) + 1;
  if (n_f < 2 || n_f > 1e7) throw std::invalid_argument("wheelbase sweep needs 2 .. 1e7 points");
  const auto n = static_cast<std::size_t>(n_f);
  const int starts = std::max(1, o.starts);
  const std::size_t units = n + static_cast<std::size_t>(starts);
  s.sweep.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.sweep.push_back(evaluate_wheelbase(t, s.lo_mm + o.step_mm * static_cast<double>(i), o.samples));
    report_progress(o.progress, i + 1, units, "sweep");
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (s.sweep[i].rmse_mm < s.sweep[best].rmse_mm) best = i;
  s.sweep_best = s.sweep[best];

  // NLopt stage, independent of the sweep: LN_COBYLA (derivative-free, bounded to the whole
  // range) from `starts` evenly spaced seeds, since RMSE(W) has several local minima over a
  // wide range. The sweep is only a cross-check of its result (test
  // Wheelbase.SweepMinimumAndNloptOptimumAgree).
  const double width = s.hi_mm - s.lo_mm;
  ObjData data{&t, o.samples};
  s.solver.algorithm = "NLopt LN_COBYLA multistart from " + std::to_string(starts) +
                       " evenly spaced seeds, each bounded to the whole range";
  double best_f = std::numeric_limits<double>::infinity(), best_x = s.sweep_best.wheelbase_mm;
  int best_code = 0;
  for (int i = 0; i < starts; ++i) {
    const double x0 = s.lo_mm + width * (static_cast<double>(i) + 0.5) / static_cast<double>(starts);
    const detail::Start1d r = detail::bounded_start_1d(nlopt::LN_COBYLA, objective, &data, s.lo_mm, s.hi_mm, x0,
                                                       0.5 * width / static_cast<double>(starts), 1e-4, 500);
    s.solver.evaluations += r.evaluations;
    report_progress(o.progress, n + static_cast<std::size_t>(i) + 1, units, "NLopt starts");
    if (r.f < best_f - 1e-15) {
      best_f = r.f;
      best_x = r.x;
      best_code = r.code;
    }
  }
  s.solver.status = nlopt_result_name(best_code);
  s.solver.converged = best_code >= 1 && best_code <= 4;
  s.optimum = evaluate_wheelbase(t, best_x, o.samples);
  return s;
}

}  // namespace wheelleg

namespace wheelleg {

// Paper, section "Motor Control System": the dynamic phase difference between the front
// and rear wheels while climbing (figure "Dynamic phase difference").
std::vector<std::optional<BodySample>> climb_two_wheel(const ClimbResult& climb, double W) {
  if (!(W > 0) || !std::isfinite(W)) throw std::invalid_argument("climb_two_wheel: wheelbase must be > 0");
  std::vector<std::optional<BodySample>> out;
  out.reserve(climb.samples.size());
  auto hub = [&climb](double p) { return climb.hub_at(p); };
  double guess = 0;
  bool have = false;
  for (const auto& s : climb.samples) {
    // Only once the front hub is W away from the start of the trajectory.
    if (planar::norm(s.hub - climb.samples.front().hub) < W) {
      out.emplace_back();
      continue;
    }
    const double r = rear_angle(hub, s.phi_rad, W, have ? guess : 0.0, 0.0);
    if (!std::isfinite(r)) {
      out.emplace_back();
      continue;
    }
    BodySample b;
    b.front_phi_rad = s.phi_rad;
    b.rear_phi_rad = r;
    b.front_hub = s.hub;
    b.rear_hub = climb.hub_at(r);
    b.centre = 0.5 * (b.front_hub + b.rear_hub);
    const Vec2 d = b.front_hub - b.rear_hub;
    b.pitch_rad = std::atan2(d.y, d.x);
    out.emplace_back(b);
    guess = r;
    have = true;
  }
  return out;
}

}  // namespace wheelleg
