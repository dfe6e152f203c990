// Per-stair push-rod decisions with climb verdicts (see climb_plan.hpp).
#include "wheelleg/solvers/climb_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include <nlopt.hpp>

#include "nlopt_start.hpp"

#include "wheelleg/errors.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

std::string to_string(RodObjective o) {
  switch (o) {
    case RodObjective::TAim: return "t-aim";
    case RodObjective::Clearance: return "clearance";
    case RodObjective::Pitch: return "pitch";
  }
  return "?";
}

RodObjective parse_rod_objective(const std::string& flag, const std::string& text) {
  if (text == "t-aim") return RodObjective::TAim;
  if (text == "clearance") return RodObjective::Clearance;
  if (text == "pitch") return RodObjective::Pitch;
  throw InputError(flag + ": expected t-aim, clearance or pitch, got \"" + text + "\"");
}

ClimbVerdict verdict_of(const ClimbResult& c) {
  ClimbVerdict v;
  v.status = c.verdict();
  if (c.status != "ok") v.reason = c.reason;
  else if (!c.steady)
    v.reason = no_steady_state_reason(c);
  v.riser_contacts = c.riser_contacts;
  v.slip_mm = c.slip_mm;
  v.least_clearance_mm = c.riser_clearance_mm;
  v.max_friction_ratio = c.max_friction_ratio;
  v.max_torque_nm = c.max_torque_nm;
  return v;
}

ClimbResult climb_at(const Robot& robot, double tread_mm, double riser_mm, double x, ContactModel model,
                     std::optional<double> mu, ClimbDetail detail) {
  const Pro3Wheel wheel = pro3_wheel_for(robot, x);
  StairProfile st;
  st.tread_mm = tread_mm;
  st.riser_mm = riser_mm;
  st.steps = kClimbStepCap;
  ClimbOptions o = pro3_climb_options(robot, tread_mm, riser_mm, model, mu, true);
  o.verdict_only = detail == ClimbDetail::Verdict || detail == ClimbDetail::VerdictOk;
  o.simulate_transient = detail == ClimbDetail::Full;
  o.stop_when_not_ok = detail == ClimbDetail::SteadyWhereOk || detail == ClimbDetail::VerdictOk;
  return simulate_climb(wheel, st, o);
}

PitchMetrics pitch_metrics(const ClimbResult& c, double W) {
  PitchMetrics m;
  m.wheelbase_mm = W;
  if (c.verdict() != "ok") return m;
  const PeriodicTrajectory traj(c);
  const WheelbaseEval e = evaluate_wheelbase(traj, W, 360);
  m.available = true;
  m.pitch_rmse_deg = e.pitch_rmse_deg;
  m.delta_J_deg = e.cost_gap_deg;
  m.D_bar_deg = e.cost_mean_deviation_deg;
  m.centre_rmse_mm = e.rmse_mm;
  return m;
}

ClimbableStroke climbable_stroke(const Robot& robot) {
  const Pro3Linkage& k = require_pro3(robot);
  // Where make_pro3_wheel builds the wheel: the chain reading needs L5 >= 1 mm (L5 grows with
  // x on the assembled branch), the pivoted reading 0 <= alpha2 <= theta0 (the whole stroke).
  double lo = k.stroke_min_mm, hi = k.stroke_max_mm;
  auto buildable = [&](double x) {
    try {
      (void)make_pro3_wheel(k, x);
      return true;
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  if (!buildable(hi)) throw InputError("--robot: the SWhegPro3 wheel cannot be built at full extension");
  if (!buildable(lo)) {
    double a = lo, b = hi;
    for (int i = 0; i < 100 && b - a > 1e-9; ++i) {
      const double m = 0.5 * (a + b);
      (buildable(m) ? b : a) = m;
    }
    lo = b;
  }
  return {lo, hi};
}

namespace {
constexpr double kPenalty = 1e3;

struct Objective {
  const Robot* robot;
  double tread, riser, W;
  RodObjective objective;
  ContactModel model;
  std::optional<double> mu;
  ExtensionClimbMemo* memo;
  std::mutex* memo_mutex;  // guards `memo` where starts run in parallel (nullptr: one thread)
  int evaluations = 0;
  ExtensionClimbMemo::Values climb_values(double x) const {
    if (memo) {
      std::unique_lock<std::mutex> lock;
      if (memo_mutex) lock = std::unique_lock<std::mutex>(*memo_mutex);
      if (const auto it = memo->by_extension_mm.find(x); it != memo->by_extension_mm.end()) return it->second;
    }
    // Only an "ok" climb's clearance and pitch are used (any other scores kPenalty): a climb
    // known not to be ok stops early, with the same objective value.
    const ClimbResult c = climb_at(*robot, tread, riser, x, model, mu, ClimbDetail::SteadyWhereOk);
    ExtensionClimbMemo::Values v;
    v.ok = c.verdict() == "ok";
    v.clearance_mm = c.riser_clearance_mm;
    // The pitch only where it is wanted, or for a memo's other objective (one pitch evaluation).
    if (v.ok && (memo || objective == RodObjective::Pitch)) {
      const PitchMetrics p = pitch_metrics(c, W);
      v.pitch_available = p.available;
      v.pitch_rmse_deg = p.pitch_rmse_deg;
    }
    if (memo) {
      std::unique_lock<std::mutex> lock;
      if (memo_mutex) lock = std::unique_lock<std::mutex>(*memo_mutex);
      memo->by_extension_mm.emplace(x, v);  // a value computed twice at once is the same value
    }
    return v;
  }
  // Minimised: -clearance or pitch RMSE; a stair that does not climb scores kPenalty.
  double value(double x) {
    ++evaluations;
    const ExtensionClimbMemo::Values v = climb_values(x);
    if (!v.ok) return kPenalty;
    if (objective == RodObjective::Clearance) return -v.clearance_mm;
    return v.pitch_available ? v.pitch_rmse_deg : kPenalty;
  }
};
void bind_memo(ExtensionClimbMemo& m, const Robot& robot, double tread, double riser, double W, ContactModel model,
               std::optional<double> mu) {
  if (m.robot == nullptr) {
    m.robot = &robot, m.tread_mm = tread, m.riser_mm = riser, m.wheelbase_mm = W, m.model = model, m.mu = mu;
    return;
  }
  if (m.robot != &robot || m.tread_mm != tread || m.riser_mm != riser || m.wheelbase_mm != W || m.model != model ||
      m.mu != mu)
    throw std::invalid_argument("choose_extension: the climb memo belongs to another robot, stair, model or wheelbase");
}
double nlopt_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  return static_cast<Objective*>(data)->value(x[0]);
}

struct PlanStart {
  double f = 0, x = 0;
  int code = 0, evaluations = 0;
};
// One start of the multistart: BOBYQA from x0 over [lo, hi] (its own copy of the objective).
PlanStart run_plan_start(Objective obj, double x0, double lo, double hi, double width) {
  const detail::Start1d r =
      detail::bounded_start_1d(nlopt::LN_BOBYQA, nlopt_objective, &obj, lo, hi, x0, 0.5 * width / kPlanStarts, 1e-3, 40);
  return {r.f, r.x, r.code, obj.evaluations};
}
}  // namespace

// Section "Wheel Module Control": x with T(x) = T_Aim is the paper's optimal length; the
// clearance and pitch objectives go beyond the paper (docs/paper-notes.md §15).
ExtensionChoice choose_extension(const Robot& robot, double tread, double riser, RodObjective objective,
                                 ContactModel model, std::optional<double> mu, double wheelbase_mm, ClimbDetail detail,
                                 ExtensionClimbMemo* memo, unsigned threads) {
  if (!(tread > 0) || !(riser > 0) || !std::isfinite(tread) || !std::isfinite(riser))
    throw std::invalid_argument("choose_extension: stair sizes must be finite and positive");
  const double W = wheelbase_mm > 0 ? wheelbase_mm : robot.specs.hip_to_hip_mm;
  ExtensionChoice ch;
  ch.objective = objective;
  const ClimbableStroke stroke = climbable_stroke(robot);
  if (objective == RodObjective::TAim) {
    const Pro3Interval iv = robot_pro3_interval(robot, "--robot");
    const RodLengthResult r = solve_rod_length(*robot.pro3, iv, tread, riser);
    ch.status = to_string(r.status);
    ch.extension_mm = std::clamp(r.extension_mm, stroke.lo_mm, stroke.hi_mm);
    ch.objective_value = r.residual_mm;
    ch.solver = {r.solver.algorithm, r.solver.iterations, r.solver.termination, r.solver.converged};
  } else {
    if (memo) bind_memo(*memo, robot, tread, riser, W, model, mu);
    const double lo = stroke.lo_mm, hi = stroke.hi_mm, width = hi - lo;
    // Each start is its own BOBYQA run (the memo only saves climbs): the starts run on
    // `threads` and are compared in seed order, so the choice does not depend on the threads.
    std::mutex memo_mutex;
    const Objective obj{&robot, tread, riser, W, objective, model, mu, memo, threads == 1 ? nullptr : &memo_mutex};
    const std::vector<PlanStart> starts = parallel_map<PlanStart>(
        kPlanStarts,
        [&](std::size_t i) { return run_plan_start(obj, lo + width * (static_cast<double>(i) + 0.5) / kPlanStarts, lo, hi, width); },
        threads);
    double best_f = std::numeric_limits<double>::infinity(), best_x = hi;
    int best_code = 0, evaluations = 0;
    for (const PlanStart& st : starts) {
      evaluations += st.evaluations;
      if (st.f < best_f - 1e-12) best_f = st.f, best_x = st.x, best_code = st.code;
    }
    ch.solver.algorithm = "NLopt LN_BOBYQA multistart from " + std::to_string(kPlanStarts) +
                          " evenly spaced seeds over the climbable stroke [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "] mm; an extension that does not climb scores " +
                          std::to_string(static_cast<int>(kPenalty));
    ch.solver.evaluations = evaluations;
    ch.solver.status = nlopt_result_name(best_code);
    ch.solver.converged = best_code >= 1 && best_code <= 4;
    ch.extension_mm = best_x;
    if (best_f >= kPenalty) {
      ch.status = "no_climbing_extension";
      ch.solver.converged = false;
    } else {
      ch.status = "ok";
      ch.objective_value = objective == RodObjective::Clearance ? -best_f : best_f;
    }
  }
  const ClimbResult c = climb_at(robot, tread, riser, ch.extension_mm, model, mu, detail);
  ch.climb = verdict_of(c);
  ch.pitch = pitch_metrics(c, W);
  return ch;
}

}  // namespace wheelleg
