// Design problems and the evaluation of one candidate (see design/problem.hpp).
#include "wheelleg/design/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/solvers/max_step.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::design {

namespace {
struct MetricInfo {
  Metric metric;
  const char* name;
  const char* unit;
  bool population;
};
constexpr MetricInfo kMetrics[kMetricCount] = {
    {Metric::ClimbableFraction, "climbable_fraction", "1", true},
    {Metric::MeanRmse, "mean_rmse_mm", "mm", true},
    {Metric::WorstRmse, "worst_rmse_mm", "mm", true},
    {Metric::MeanDeltaJ, "mean_delta_J_deg", "deg", true},
    {Metric::LeastClearance, "least_clearance_mm", "mm", true},
    {Metric::MaxSingleStep, "max_single_step_mm", "mm", false},
    {Metric::WheelMaxRadius, "wheel_max_radius_mm", "mm", false},
    {Metric::WheelInterference, "wheel_interference_mm", "mm", false},
    {Metric::RimArc, "rim_arc_mm", "mm", false},
    {Metric::LegMaxRadius, "leg_max_radius_mm", "mm", false},
    {Metric::RimInterference, "rim_interference_mm", "mm", false},
    {Metric::RimViolation, "rim_limits_violation", "1", false},
};
const MetricInfo& info(Metric m) { return kMetrics[static_cast<int>(m)]; }
bool is_rim_metric(Metric m) {
  return m == Metric::RimArc || m == Metric::LegMaxRadius || m == Metric::RimInterference || m == Metric::RimViolation;
}
}  // namespace

std::string to_string(Metric m) { return info(m).name; }
std::string metric_unit(Metric m) { return info(m).unit; }
bool metric_needs_population(Metric m) { return info(m).population; }

Metric parse_metric(const io::JsonNode& node) {
  const std::string s = node.string();
  std::string known;
  for (const auto& i : kMetrics) {
    if (s == i.name) return i.metric;
    known += (known.empty() ? "" : ", ") + std::string(i.name);
  }
  node.fail_expected("a metric (" + known + ")");
}

std::vector<Metric> DesignProblem::reported_metrics() const {
  std::vector<Metric> m;
  auto add = [&m](Metric x) {
    if (std::find(m.begin(), m.end(), x) == m.end()) m.push_back(x);
  };
  add(objective.metric);
  for (const auto& c : constraints) add(c.metric);
  if (pareto.present) add(pareto.second.metric);
  if (population) {
    add(Metric::ClimbableFraction);
    add(Metric::MeanRmse);
    add(Metric::LeastClearance);
  }
  return m;
}

namespace {

// The node a pointer names, or null.
const nlohmann::json* at_pointer(const nlohmann::json& doc, const std::string& pointer) {
  try {
    const nlohmann::json::json_pointer p(pointer);
    if (!doc.contains(p)) return nullptr;
    return &doc.at(p);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

// Pointer of the number itself: the pointer, or pointer + "/value" for a labelled assumption.
std::string number_pointer(const nlohmann::json& doc, const std::string& pointer) {
  const nlohmann::json* v = at_pointer(doc, pointer);
  if (v && v->is_object() && v->contains("value") && v->contains("assumption")) return pointer + "/value";
  return pointer;
}

std::string unit_suffix(const std::string& pointer) {
  const std::string key = pointer.substr(pointer.rfind('/') + 1);
  const auto u = key.rfind('_');
  return u == std::string::npos ? "" : key.substr(u + 1);
}

Objective parse_objective(const io::JsonNode& n) {
  n.only_keys({"metric", "sense"});
  Objective o;
  o.metric = parse_metric(n.at("metric"));
  o.maximize = n.at("sense").string_of({"minimize", "maximize"}) == "maximize";
  return o;
}

RimProblem parse_rim_limits(const io::JsonNode& rim, const Robot& robot) {
  rim.only_keys({"limits", "path_steps"});
  // The rim study's own reader validates the limits; bounds, solver and trade-off are not used
  // here (the design variables replace them) and get fixed placeholders.
  nlohmann::json p = {{"bounds", {{"centre_rod_mm", {30, 80}}, {"rod_base_x_mm", {70, 130}},
                                  {"rod_base_y_mm", {-70, 0}}, {"open_angle_deg", {2, 60}}}},
                      {"limits", rim.at("limits").raw()},
                      {"path_steps", rim.at("path_steps").raw()},
                      {"solver", {{"algorithm", "COBYLA"}, {"max_evaluations", 10}, {"xtol_rel", 1e-7}, {"seeds", nlohmann::json::array()}}},
                      {"tradeoff", {{"max_radius_mm", {{"from", 100}, {"to", 100}, {"step", 1}}}, {"seeds", {1}}}}};
  const io::JsonNode node(p, rim.file(), rim.pointer());
  return parse_rim_setup(node, robot).problem;
}

}  // namespace

DesignProblem parse_design_problem(const io::JsonNode& p, const nlohmann::json& robot_doc,
                                   const std::string& robot_label, const std::string& base_dir) {
  p.only_keys({"variables", "population", "objective", "constraints", "rod_objective", "contact", "rim", "solver",
               "pareto"});
  DesignProblem pb;
  pb.file = p.file();
  pb.robot_doc = robot_doc;
  pb.robot_label = robot_label;
  pb.paper_robot = io::parse_robot(robot_doc, robot_label);
  const auto vars = p.at("variables");
  if (vars.size() < 1 || vars.size() > static_cast<std::size_t>(kMaxVariables))
    vars.fail_expected("1 to " + std::to_string(kMaxVariables) + " design variables");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const auto v = vars.at(i);
    v.only_keys({"pointer", "lower", "upper", "unit"});
    DesignVariable d;
    d.pointer = v.at("pointer").string();
    const nlohmann::json* target = at_pointer(robot_doc, d.pointer);
    if (d.pointer.empty() || d.pointer[0] != '/' || !target)
      v.at("pointer").fail_expected("a JSON pointer to a number of the robot file " + robot_label);
    const nlohmann::json* num = at_pointer(robot_doc, number_pointer(robot_doc, d.pointer));
    if (!num || !num->is_number())
      v.at("pointer").fail_expected("a JSON pointer to a number (or a labelled assumption) of " + robot_label);
    for (std::size_t j = 0; j < pb.variables.size(); ++j)
      if (pb.variables[j].pointer == d.pointer) v.at("pointer").fail("the same pointer as /variables/" + std::to_string(j));
    d.paper_value = num->get<double>();
    d.lower = v.at("lower").number_in(-kMaxLength_mm, kMaxLength_mm);
    d.upper = v.at("upper").number_in(-kMaxLength_mm, kMaxLength_mm);
    if (!(d.upper > d.lower)) v.at("upper").fail_expected("a value above /lower");
    d.unit = v.at("unit").string();
    const std::string suffix = unit_suffix(d.pointer);
    const bool unitless = d.unit == "1";
    if (unitless ? (suffix == "mm" || suffix == "deg" || suffix == "kg") : suffix != d.unit)
      v.at("unit").fail_expected(unitless ? "the unit in the key's name (\"" + suffix + "\")"
                                          : "the unit in the key's name (\"" + suffix + "\", or \"1\" for none)");
    pb.variables.push_back(d);
  }
  if (p.has("population")) pb.population = parse_population(p.at("population"), base_dir);
  pb.objective = parse_objective(p.at("objective"));
  if (p.has("constraints")) {
    const auto cs = p.at("constraints");
    if (cs.size() > 32) cs.fail_expected("at most 32 constraints");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const auto c = cs.at(i);
      c.only_keys({"metric", "sense", "limit"});
      Constraint k;
      k.metric = parse_metric(c.at("metric"));
      k.at_most = c.at("sense").string_of({"<=", ">="}) == "<=";
      k.limit = c.at("limit").number_in(-kMaxLength_mm, kMaxLength_mm);
      pb.constraints.push_back(k);
    }
  }
  if (p.has("rod_objective")) {
    const auto r = p.at("rod_objective");
    try {
      pb.rod_objective = parse_rod_objective(r.pointer(), r.string());
    } catch (const InputError&) {
      r.fail_expected("t-aim, clearance or pitch");
    }
  }
  if (p.has("contact"))
    pb.contact = p.at("contact").string_of({"friction", "rigid"}) == "rigid" ? ContactModel::Rigid : ContactModel::Friction;
  if (p.has("rim")) pb.rim = parse_rim_limits(p.at("rim"), pb.paper_robot);
  if (p.has("solver")) {
    const auto s = p.at("solver");
    s.only_keys({"global", "global_evaluations", "local", "local_evaluations", "xtol_rel", "seeds", "population_size"});
    SolverSettings& o = pb.solver;
    if (s.has("global")) o.global_algorithm = s.at("global").string_of({"GN_ISRES", "GN_DIRECT_L"});
    if (s.has("global_evaluations")) o.global_evaluations = s.at("global_evaluations").integer_in(0, 1000000);
    if (s.has("local")) o.local_algorithm = s.at("local").string_of({"LN_COBYLA", "LN_BOBYQA", "none"});
    if (s.has("local_evaluations")) o.local_evaluations = s.at("local_evaluations").integer_in(0, 1000000);
    if (s.has("xtol_rel")) o.xtol_rel = s.at("xtol_rel").number_in(1e-14, 0.5);
    if (s.has("population_size")) o.population_size = s.at("population_size").integer_in(0, 100000);
    if (s.has("seeds")) {
      const auto seeds = s.at("seeds");
      if (seeds.size() < 1 || seeds.size() > 10000) seeds.fail_expected("1 to 10000 seeds");
      o.seeds.clear();
      for (std::size_t i = 0; i < seeds.size(); ++i)
        o.seeds.push_back(static_cast<std::uint64_t>(seeds.at(i).integer_in(0, 2000000000)));
    }
    if (o.global_evaluations + o.local_evaluations < 1) s.fail("the solver has no evaluations to spend");
  }
  if (p.has("pareto")) {
    const auto pa = p.at("pareto");
    pa.only_keys({"metric", "sense", "from", "to", "points"});
    pb.pareto.present = true;
    pb.pareto.second = parse_objective(io::JsonNode(nlohmann::json{{"metric", pa.at("metric").raw()},
                                                                   {"sense", pa.at("sense").raw()}},
                                                    pa.file(), pa.pointer()));
    pb.pareto.from = pa.at("from").number_in(-kMaxLength_mm, kMaxLength_mm);
    pb.pareto.to = pa.at("to").number_in(-kMaxLength_mm, kMaxLength_mm);
    if (pb.pareto.from == pb.pareto.to) pa.at("to").fail_expected("a value other than /from");
    pb.pareto.points = pa.has("points") ? pa.at("points").integer_in(2, 1000) : 0;
    if (pb.pareto.second.metric == pb.objective.metric) pa.at("metric").fail_expected("a metric other than the objective's");
  }
  for (Metric m : pb.reported_metrics()) {
    if (metric_needs_population(m) && !pb.population)
      p.fail("metric " + to_string(m) + " needs a \"population\"");
    if (metric_needs_population(m) && !pb.paper_robot.pro3)
      p.fail("metric " + to_string(m) + " needs a SWhegPro3 robot (wheel_linkage)");
    if (is_rim_metric(m) && !pb.rim) p.fail("metric " + to_string(m) + " needs \"rim\" limits");
  }
  if (pb.population && !pb.paper_robot.pro3) p.at("population").fail("a stair population needs a SWhegPro3 robot");
  return pb;
}

nlohmann::json patch_robot(const DesignProblem& pb, const std::vector<double>& x) {
  nlohmann::json doc = pb.robot_doc;
  for (std::size_t i = 0; i < pb.variables.size(); ++i)
    doc[nlohmann::json::json_pointer(number_pointer(doc, pb.variables[i].pointer))] = x[i];
  return doc;
}

Robot apply_candidate(const DesignProblem& pb, const std::vector<double>& x) {
  if (x.size() != pb.variables.size())
    throw std::invalid_argument("apply_candidate: " + std::to_string(x.size()) + " values for " +
                                std::to_string(pb.variables.size()) + " variables");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) throw InputError("candidate: " + pb.variables[i].pointer + ": expected a finite number");
  Robot r = io::parse_robot(patch_robot(pb, x), "candidate");
  r.source = pb.robot_label + " (patched)";
  return r;
}

StairOutcome evaluate_stair(const DesignProblem& pb, const Robot& robot, const PopulationStair& s) {
  StairOutcome o;
  const ExtensionChoice ch =
      choose_extension(robot, s.tread_mm, s.riser_mm, pb.rod_objective, pb.contact, std::nullopt, robot.specs.hip_to_hip_mm,
                       ClimbDetail::Steady);
  o.rod_status = ch.status;
  o.extension_mm = ch.extension_mm;
  o.verdict = ch.climb.status;
  o.least_clearance_mm = ch.climb.least_clearance_mm;
  o.pitch_available = ch.pitch.available;
  o.centre_rmse_mm = ch.pitch.centre_rmse_mm;
  o.pitch_rmse_deg = ch.pitch.pitch_rmse_deg;
  o.delta_J_deg = ch.pitch.delta_J_deg;
  return o;
}

std::vector<StairOutcome> evaluate_stairs(const DesignProblem& pb, const Robot& robot, std::size_t begin,
                                          std::size_t end, int threads, const ProgressFn& progress) {
  const auto& stairs = pb.population->stairs;
  end = std::min(end, stairs.size());
  const std::size_t n = end > begin ? end - begin : 0;
  ProgressCounter bar(progress, n);
  const unsigned t = static_cast<unsigned>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(n, 1))));
  return parallel_map<StairOutcome>(
      n,
      [&](std::size_t i) {
        StairOutcome o = evaluate_stair(pb, robot, stairs[begin + i]);
        bar.add();
        return o;
      },
      t);
}

void aggregate_population(const Population& pop, const std::vector<StairOutcome>& stairs, DesignMetrics& m) {
  m.values.resize(kMetricCount);
  double w_all = 0, w_ok = 0, rmse = 0, dj = 0, worst = 0, least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stairs.size(); ++i) {
    const double w = pop.stairs[i].weight;
    w_all += w;
    const StairOutcome& s = stairs[i];
    if (s.verdict != "ok" || !s.pitch_available) continue;
    w_ok += w;
    rmse += w * s.centre_rmse_mm;
    dj += w * s.delta_J_deg;
    worst = std::max(worst, s.centre_rmse_mm);
    least = std::min(least, s.least_clearance_mm);
  }
  auto set = [&m](Metric k, std::optional<double> v) { m.values[static_cast<std::size_t>(k)] = v; };
  set(Metric::ClimbableFraction, w_all > 0 ? std::optional<double>(w_ok / w_all) : std::nullopt);
  const bool any = w_ok > 0;
  set(Metric::MeanRmse, any ? std::optional<double>(rmse / w_ok) : std::nullopt);
  set(Metric::WorstRmse, any ? std::optional<double>(worst) : std::nullopt);
  set(Metric::MeanDeltaJ, any ? std::optional<double>(dj / w_ok) : std::nullopt);
  set(Metric::LeastClearance, any ? std::optional<double>(least) : std::nullopt);
}

namespace {
RimProblem rim_problem_for(const DesignProblem& pb, const Robot& robot) {
  RimProblem rp = *pb.rim;
  const ProTransform& pro = *robot.pro;
  rp.rim_radius_mm = robot.specs.rim_radius_mm;
  rp.hub_centre_mm = geom::Vec2(pro.hub_centre_x_mm, pro.hub_centre_y_mm);
  rp.rim_gap_mm = pro.rim_gap_mm;
  rp.hub_radius_mm = pro.hub_radius_mm;
  return rp;
}
}  // namespace

DesignMetrics evaluate_metrics(const DesignProblem& pb, const Robot& robot, const std::vector<Metric>& needed,
                               int threads) {
  DesignMetrics m;
  m.values.assign(kMetricCount, std::nullopt);
  auto set = [&m](Metric k, double v) { m.values[static_cast<std::size_t>(k)] = v; };
  auto need = [&needed](Metric k) { return std::find(needed.begin(), needed.end(), k) != needed.end(); };
  try {
    bool population = false, rim = false;
    for (Metric k : needed) population = population || metric_needs_population(k), rim = rim || is_rim_metric(k);
    if (robot.pro3) {
      (void)climbable_stroke(robot);  // throws InputError when the wheel cannot be built
      const Pro3Wheel open = make_pro3_wheel(*robot.pro3, robot.pro3->stroke_max_mm);
      set(Metric::WheelMaxRadius, open.max_radius_mm);
      set(Metric::WheelInterference, robot.specs.hip_to_hip_mm - 2 * open.max_radius_mm);
      if (need(Metric::MaxSingleStep)) {
        MaxStepOptions o;
        o.contact = pb.contact;
        o.robot = &robot;
        set(Metric::MaxSingleStep, max_single_step(open, o).max_riser_mm);
      }
    }
    if (rim) {
      const RimTriangle t = rim_triangle(robot);
      const auto open = theta_trans_rad(t, t.open_rod_mm);
      if (!open) throw InputError("candidate: the push rod cannot reach open_rod_mm");
      const RimDesign d{t.centre_rod_mm, t.base_mm.x(), t.base_mm.y(), *open};
      const RimEvaluation e = evaluate_rim_design(rim_problem_for(pb, robot), d);
      set(Metric::RimArc, e.objective_mm);
      set(Metric::LegMaxRadius, e.leg_max_radius_mm);
      double violation = 0;
      for (const auto& c : e.constraints) {
        if (c.name == "interference_clearance_mm") set(Metric::RimInterference, c.value);
        const double over = c.sense == "<=" ? c.value - c.limit : c.limit - c.value;
        violation += std::max(0.0, over) / std::max(1.0, std::fabs(c.limit));
      }
      if (!e.interference_free) violation += 1;  // an exact contact somewhere on the path
      set(Metric::RimViolation, violation);
    }
    if (population) {
      m.stairs = evaluate_stairs(pb, robot, 0, pb.population->stairs.size(), threads);
      aggregate_population(*pb.population, m.stairs, m);
    }
  } catch (const InputError& e) {
    m.valid = false;
    m.error = e.what();
  } catch (const UnassemblableDesign& e) {
    m.valid = false;
    m.error = std::string("candidate: ") + e.field() + ": " + e.what();
  } catch (const std::invalid_argument& e) {
    m.valid = false;
    m.error = std::string("candidate: ") + e.what();
  }
  if (!m.valid) m.values.assign(kMetricCount, std::nullopt), m.stairs.clear();
  return m;
}

DesignMetrics evaluate_candidate(const DesignProblem& pb, const std::vector<double>& x,
                                 const std::vector<Metric>& needed, int threads) {
  Robot r;
  try {
    r = apply_candidate(pb, x);
  } catch (const InputError& e) {
    DesignMetrics m;
    m.valid = false;
    m.error = e.what();
    m.values.assign(kMetricCount, std::nullopt);
    return m;
  }
  return evaluate_metrics(pb, r, needed, threads);
}

nlohmann::json metrics_json(const DesignMetrics& m, const std::vector<Metric>& metrics) {
  nlohmann::json j = nlohmann::json::object();
  for (Metric k : metrics) {
    const auto v = m.value(k);
    j[to_string(k)] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  }
  return j;
}

}  // namespace wheelleg::design
