#include "wheelleg/solvers/max_step.hpp"

#include <cmath>
#include <stdexcept>

namespace wheelleg {

namespace {
ClimbResult climb_one(const Pro3Wheel& wheel, double riser_mm, const MaxStepOptions& o, int& count) {
  StairProfile st;
  st.tread_mm = o.landing_mm;
  st.riser_mm = riser_mm;
  st.steps = 1;
  ++count;
  ClimbOptions co;
  co.contact = o.contact;
  if (o.contact == ContactModel::Friction)
    co.loads = climb::pro3_wheel_loads(*o.robot, std::atan2(riser_mm, o.robot->specs.hip_to_hip_mm),
                                       o.robot->specs.hip_to_hip_mm);
  return simulate_climb(wheel, st, co);
}
}  // namespace

// Paper, "Comprehensive Performance Experiments": highest single step (geometric bound).
MaxStepResult max_single_step(const Pro3Wheel& wheel, const MaxStepOptions& o) {
  if (!(o.landing_mm > 0 && o.scan_step_mm > 0 && o.scan_from_mm > 0 && o.resolution_mm > 0))
    throw std::invalid_argument("max_single_step: options must be positive");
  if (o.contact == ContactModel::Friction && !o.robot)
    throw std::invalid_argument("max_single_step: the friction model needs the robot");
  MaxStepResult r;
  r.scan_to_mm = 2.0 * wheel.max_radius_mm;
  double ok_h = 0, fail_h = 0;
  std::string reason;
  for (double h = o.scan_from_mm; h <= r.scan_to_mm + 1e-9; h += o.scan_step_mm) {
    ClimbResult c = climb_one(wheel, h, o, r.climbs_simulated);
    if (c.status == "ok") {
      ok_h = h;
      continue;
    }
    fail_h = h;
    reason = c.reason;
    break;
  }
  if (fail_h == 0) {
    r.status = "no_limit_found";
    r.max_riser_mm = ok_h;
    return r;
  }
  while (fail_h - ok_h > o.resolution_mm) {
    const double mid = 0.5 * (ok_h + fail_h);
    ClimbResult c = climb_one(wheel, mid, o, r.climbs_simulated);
    if (c.status == "ok") {
      ok_h = mid;
    } else {
      fail_h = mid;
      reason = c.reason;
    }
  }
  r.max_riser_mm = ok_h;
  r.first_failing_riser_mm = fail_h;
  r.limiting_reason = reason;
  return r;
}

}  // namespace wheelleg
