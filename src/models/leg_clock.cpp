#include "wheelleg/models/leg_clock.hpp"

#include <cmath>

#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {
double turn_per_period(const LegClock& c) { return c.mode == LegMode::RHex ? 2 * kPi : kPi; }

void require_valid(const LegClock& c) {
  if (const char* why = leg_clock_problem(c)) throw std::invalid_argument(why);
}

// Time since the last touchdown, in [0, T_c), and the number of whole periods elapsed.
double cycle_time(const LegClock& c, double t, double offset, double& periods) {
  double u = (t - offset) / c.period_s;
  periods = std::floor(u);
  return (u - periods) * c.period_s;
}
}  // namespace

const char* leg_clock_problem(const LegClock& c) {
  if (!(std::isfinite(c.period_s) && c.period_s > 0)) return "period T_c must be positive";
  if (!(std::isfinite(c.stance_s) && c.stance_s > 0 && c.stance_s < c.period_s))
    return "stance time t_s must lie strictly between 0 and T_c";
  if (c.stance_s < kMinLegPhase_s) return "stance time t_s must be at least 1 ms (one period of the M3508 motor controller's 1 kHz loop)";
  if (c.period_s - c.stance_s < kMinLegPhase_s)
    return "flight time T_c - t_s must be at least 1 ms (one period of the M3508 motor controller's 1 kHz loop)";
  const double sweep = c.theta_f_rad - c.theta_s_rad;
  if (!(std::isfinite(sweep) && sweep > 0 && sweep < turn_per_period(c)))
    return "stance arc theta_f - theta_s must lie strictly between 0 and the turn per period (2 pi RHex, pi SWheg)";
  return nullptr;
}

// Paper, "Legged Mode Motion": clock-driven trajectory with theta_s, theta_f, t_s, T_c.
double leg_clock_angle_rad(const LegClock& c, double t, double offset) {
  require_valid(c);
  double periods = 0;
  const double tau = cycle_time(c, t, offset, periods);
  const double sweep = c.theta_f_rad - c.theta_s_rad;
  const double base = c.theta_s_rad + periods * turn_per_period(c);
  if (tau < c.stance_s) return base + sweep * tau / c.stance_s;
  return base + sweep + (turn_per_period(c) - sweep) * (tau - c.stance_s) / (c.period_s - c.stance_s);
}

double leg_clock_rate_rad_s(const LegClock& c, double t, double offset) {
  require_valid(c);
  double periods = 0;
  const double tau = cycle_time(c, t, offset, periods);
  const double sweep = c.theta_f_rad - c.theta_s_rad;
  return tau < c.stance_s ? sweep / c.stance_s : (turn_per_period(c) - sweep) / (c.period_s - c.stance_s);
}

bool leg_in_stance(const LegClock& c, double t, double offset) {
  require_valid(c);
  double periods = 0;
  return cycle_time(c, t, offset, periods) < c.stance_s;
}

}  // namespace wheelleg
