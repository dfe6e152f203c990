// Rim-compliance maximisation (paper, "Parameters of the Wheels"), NLopt COBYLA / AUGLAG.
#include "wheelleg/solvers/rim_optimize.hpp"
#include "wheelleg/units.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <nlopt.h>

namespace wheelleg {

namespace {
constexpr double kRadToDeg = 180.0 / kPi;
constexpr int kDims = 4;

std::array<double, kDims> to_array(const RimDesign& d) {
  return {d.centre_rod_mm, d.rod_base_x_mm, d.rod_base_y_mm, d.open_angle_rad};
}
RimDesign from_array(const double* v) { return {v[0], v[1], v[2], v[3]}; }

ConstraintValue make(const char* name, double value, double limit, bool at_most, std::string where = "") {
  ConstraintValue c;
  c.name = name;
  c.value = value;
  c.limit = limit;
  c.sense = at_most ? "<=" : ">=";
  const double violation = at_most ? value - limit : limit - value;
  c.satisfied = violation <= kFeasibleTol;
  c.active = std::abs(value - limit) <= kActiveTol;
  c.worst_at = std::move(where);
  return c;
}

/// Signed violation (<= 0 satisfied).
double violation(const ConstraintValue& c) {
  return c.sense == "<=" ? c.value - c.limit : c.limit - c.value;
}

std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double unit(std::uint64_t& s) { return static_cast<double>(splitmix64(s) >> 11) * 0x1.0p-53; }

struct Ctx {
  const RimProblem* pb;
  std::array<double, kDims> lo, hi;
  int evals = 0;
  std::size_t n_constraints = 0;
  // Cache of the last evaluation (NLopt asks objective and constraints at the same x).
  std::array<double, kDims> last_x{};
  bool have_last = false;
  std::vector<double> last_g;
  double last_obj = 0;

  RimDesign design(const double* u) const {
    std::array<double, kDims> v{};
    for (int i = 0; i < kDims; ++i) {
      const auto k = static_cast<std::size_t>(i);
      v[k] = lo[k] + u[i] * (hi[k] - lo[k]);
    }
    return from_array(v.data());
  }
  void eval(const double* u) {
    bool same = have_last;
    for (int i = 0; i < kDims && same; ++i) same = last_x[static_cast<std::size_t>(i)] == u[i];
    if (same) return;
    ++evals;
    for (int i = 0; i < kDims; ++i) last_x[static_cast<std::size_t>(i)] = u[i];
    have_last = true;
    last_g.assign(n_constraints, 1e3);
    try {
      const RimEvaluation e = evaluate_rim_design(*pb, design(u));
      last_obj = e.objective_mm;
      for (std::size_t i = 0; i < e.constraints.size() && i < n_constraints; ++i)
        last_g[i] = violation(e.constraints[i]);
    } catch (const UnassemblableDesign&) {
      last_obj = 0;  // constraints stay violated
    }
  }
};

double objective_cb(unsigned, const double* u, double*, void* data) {
  auto* c = static_cast<Ctx*>(data);
  c->eval(u);
  return c->last_obj;
}

struct ConstraintData {
  Ctx* ctx;
  std::size_t index;
};
double constraint_cb(unsigned, const double* u, double*, void* data) {
  auto* cd = static_cast<ConstraintData*>(data);
  cd->ctx->eval(u);
  return cd->ctx->last_g[cd->index];
}

std::string result_name(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "SUCCESS";
    case NLOPT_STOPVAL_REACHED: return "STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED: return "FTOL_REACHED";
    case NLOPT_XTOL_REACHED: return "XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED: return "MAXTIME_REACHED";
    case NLOPT_FAILURE: return "FAILURE";
    case NLOPT_INVALID_ARGS: return "INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: return "FORCED_STOP";
    default: return "UNKNOWN";
  }
}

RimStart run_start(const RimProblem& pb, const std::array<double, kDims>& u0_in,
                   std::optional<std::uint64_t> seed, std::size_t n_constraints) {
  Ctx ctx;
  ctx.pb = &pb;
  ctx.lo = to_array(pb.lower);
  ctx.hi = to_array(pb.upper);
  ctx.n_constraints = n_constraints;
  std::array<double, kDims> u = u0_in;
  const bool auglag = pb.algorithm == "AUGLAG";
  nlopt_opt opt = nlopt_create(auglag ? NLOPT_LN_AUGLAG : NLOPT_LN_COBYLA, kDims);
  nlopt_opt local = nullptr;
  double zeros[kDims] = {0, 0, 0, 0}, ones[kDims] = {1, 1, 1, 1};
  nlopt_set_lower_bounds(opt, zeros);
  nlopt_set_upper_bounds(opt, ones);
  nlopt_set_max_objective(opt, &objective_cb, &ctx);
  std::vector<ConstraintData> cdata(n_constraints);
  for (std::size_t i = 0; i < n_constraints; ++i) {
    cdata[i] = {&ctx, i};
    nlopt_add_inequality_constraint(opt, &constraint_cb, &cdata[i], 0.0);
  }
  nlopt_set_xtol_rel(opt, pb.xtol_rel);
  nlopt_set_maxeval(opt, pb.max_evaluations);
  nlopt_set_initial_step1(opt, 0.05);
  if (auglag) {
    local = nlopt_create(NLOPT_LN_SBPLX, kDims);
    nlopt_set_xtol_rel(local, pb.xtol_rel);
    nlopt_set_maxeval(local, pb.max_evaluations);
    nlopt_set_local_optimizer(opt, local);
  }
  double f = 0;
  const nlopt_result r = nlopt_optimize(opt, u.data(), &f);
  if (local) nlopt_destroy(local);
  nlopt_destroy(opt);

  RimStart s;
  s.seed = seed;
  s.start = ctx.design(u0_in.data());
  s.result = ctx.design(u.data());
  s.status = result_name(r);
  s.evaluations = ctx.evals;
  try {
    const RimEvaluation e = evaluate_rim_design(pb, s.result);
    s.objective_mm = e.objective_mm;
    s.feasible = e.feasible;
  } catch (const UnassemblableDesign&) {
    s.feasible = false;
  }
  return s;
}

double total_violation(const RimProblem& pb, const RimDesign& d) {
  try {
    double v = 0;
    for (const auto& c : evaluate_rim_design(pb, d).constraints) v += std::max(0.0, violation(c));
    return v;
  } catch (const UnassemblableDesign&) {
    return std::numeric_limits<double>::infinity();
  }
}
}  // namespace

SLegDesign sleg_design(const RimProblem& pb, const RimDesign& x) {
  if (!(x.centre_rod_mm > 0)) throw UnassemblableDesign("centre_rod_mm", "the centre rod must be longer than 0");
  SLegDesign d;
  d.rim_radius_mm = pb.rim_radius_mm;
  d.rim_gap_mm = pb.rim_gap_mm;
  d.hub_radius_mm = pb.hub_radius_mm;
  d.hinge_mm = -pb.hub_centre_mm;  // O in the hub frame
  d.rod_base_mm = geom::Vec2(x.rod_base_x_mm, x.rod_base_y_mm) - pb.hub_centre_mm;
  // Joint A on the rim circle, a from O, counter-clockwise of the hinge end (law of cosines).
  const double h = d.hinge_mm.norm(), R = pb.rim_radius_mm, a = x.centre_rod_mm;
  const double c = (h * h + R * R - a * a) / (2 * h * R);
  if (!(c >= -1 && c <= 1))
    throw UnassemblableDesign("centre_rod_mm", "a centre rod of this length cannot reach the rim from the hinge");
  const double alpha = std::atan2(d.hinge_mm.y(), d.hinge_mm.x()) + std::acos(c);
  d.joint_closed_mm = geom::Vec2(R * std::cos(alpha), R * std::sin(alpha));
  return d;
}

RimEvaluation evaluate_rim_design(const RimProblem& pb, const RimDesign& x) {
  // A non-finite design would slip through the min/max reductions below (NaN compares false).
  if (!std::isfinite(x.centre_rod_mm)) throw UnassemblableDesign("centre_rod_mm", "must be a finite number");
  if (!std::isfinite(x.rod_base_x_mm)) throw UnassemblableDesign("rod_base_x_mm", "must be a finite number");
  if (!std::isfinite(x.rod_base_y_mm)) throw UnassemblableDesign("rod_base_y_mm", "must be a finite number");
  if (!(x.open_angle_rad > 0) || x.open_angle_rad >= kPi)
    throw UnassemblableDesign("open_angle_deg", "the leg-mode opening must lie in (0, 180) deg");
  const SLegDesign d = sleg_design(pb, x);
  const int n = std::max(1, pb.path_steps);
  const double theta = x.open_angle_rad;
  RimEvaluation e;
  e.objective_mm = compliant_arc_mm(d);
  // Single-rod quantities over the stroke.
  double rod_min = 1e300, rod_max = -1e300, mu_min = 1e300, mu_max = -1e300, lever_min = 1e300;
  for (int i = 0; i <= n; ++i) {
    const double t = theta * i / n;
    const double l = rod_length_mm(d, t);
    if (l < 1e-9) throw UnassemblableDesign("rod_base_x_mm", "the push rod collapses to zero length on the path");
    rod_min = std::min(rod_min, l);
    rod_max = std::max(rod_max, l);
    const double mu = transmission_angle_rad(d, t);
    mu_min = std::min(mu_min, mu);
    mu_max = std::max(mu_max, mu);
    lever_min = std::min(lever_min, lever_arm_mm(d, t));
  }
  // Two-rim quantities over the (theta0, theta1) grid.
  double clear = 1e300, radius_path = 0;
  std::string clear_at;
  e.interference_free = true;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const ModulePose p = module_pose(d, theta * i / n, theta * j / n);
      const Clearance c = pose_clearance(d, p);
      if (c.intersecting) e.interference_free = false;
      if (c.min_mm < clear) {
        clear = c.min_mm;
        clear_at = std::string(c.pair) + " at theta0 = " + std::to_string(i) + "/" + std::to_string(n) +
                   ", theta1 = " + std::to_string(j) + "/" + std::to_string(n) + " of the opening";
      }
      radius_path = std::max(radius_path, max_radius_mm(p));
    }
  }
  e.leg_max_radius_mm = max_radius_mm(module_pose(d, theta, theta));
  e.wheel_radius_mm = max_radius_mm(module_pose(d, 0, 0));
  e.constraints = {
      make("interference_clearance_mm", clear, pb.min_clearance_mm, false, clear_at),
      make("leg_max_radius_mm", radius_path, pb.max_radius_mm, true),
      make("leg_reach_mm", e.leg_max_radius_mm, pb.max_radius_mm - pb.reach_band_mm, false),
      make("rod_min_mm", rod_min, pb.actuator_min_mm, false),
      make("rod_max_mm", rod_max, pb.actuator_max_mm, true),
      make("transmission_min_deg", mu_min * kRadToDeg, pb.transmission_min_rad * kRadToDeg, false),
      make("transmission_max_deg", mu_max * kRadToDeg, pb.transmission_max_rad * kRadToDeg, true),
      make("lever_arm_min_mm", lever_min, pb.min_lever_arm_mm, false),
  };
  e.feasible = e.interference_free &&
               std::all_of(e.constraints.begin(), e.constraints.end(), [](const ConstraintValue& c) { return c.satisfied; });
  return e;
}

bool nlopt_status_converged(const std::string& s) {
  return s == "SUCCESS" || s == "FTOL_REACHED" || s == "XTOL_REACHED" || s == "STOPVAL_REACHED";
}

RimOptimum optimize_rim(const RimProblem& pb, const RimDesign& paper_design) {
  const auto lo = to_array(pb.lower), hi = to_array(pb.upper);
  std::size_t n_constraints = 0;
  n_constraints = 8;
  std::vector<std::pair<std::optional<std::uint64_t>, std::array<double, kDims>>> starts;
  {
    const auto p = to_array(paper_design);
    std::array<double, kDims> u{};
    for (std::size_t i = 0; i < kDims; ++i) u[i] = std::clamp((p[i] - lo[i]) / (hi[i] - lo[i]), 0.0, 1.0);
    starts.emplace_back(std::nullopt, u);
  }
  for (std::uint64_t seed : pb.seeds) {
    std::uint64_t s = seed;
    std::array<double, kDims> u{};
    for (auto& v : u) v = unit(s);
    starts.emplace_back(seed, u);
  }
  RimOptimum out;
  out.algorithm = pb.algorithm == "AUGLAG" ? "NLOPT_LN_AUGLAG (local NLOPT_LN_SBPLX)" : "NLOPT_LN_COBYLA";
  int best = -1;
  for (const auto& [seed, u] : starts) {
    RimStart s = run_start(pb, u, seed, n_constraints);
    out.evaluations += s.evaluations;
    out.starts.push_back(s);
    const int idx = static_cast<int>(out.starts.size()) - 1;
    if (best < 0) { best = idx; continue; }
    const RimStart& b = out.starts[static_cast<std::size_t>(best)];
    const bool better = (s.feasible && !b.feasible) ||
                        (s.feasible == b.feasible && s.feasible && s.objective_mm > b.objective_mm + 1e-9) ||
                        (!s.feasible && !b.feasible && total_violation(pb, s.result) < total_violation(pb, b.result));
    if (better) best = idx;
  }
  const RimStart& b = out.starts[static_cast<std::size_t>(best)];
  out.design = b.result;
  out.evaluation = evaluate_rim_design(pb, b.result);
  out.status = b.status;
  out.converged = nlopt_status_converged(b.status);
  return out;
}

}  // namespace wheelleg
