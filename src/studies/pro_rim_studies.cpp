#include "wheelleg/studies/pro_rim_studies.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "paper_sources.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/rim_fit.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

const ProTransform& pro_of(const Robot& r) {
  if (!r.pro) throw InputError("--robot: robot \"" + r.name + "\" has no rim_transform section (SWhegPro rims)");
  return *r.pro;
}

nlohmann::json vec_json(const geom::Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

// A design bound [lower, upper]: finite, within +-1e4 (mm or deg), lower < upper. Equal
// bounds would fix a variable, which the normalised optimiser cannot take (0 / 0).
std::pair<double, double> bound_pair(const io::JsonNode& b, const char* key) {
  auto n = b.at(key);
  auto v = n.numbers(2);
  for (std::size_t i = 0; i < 2; ++i) n.at(i).number_in(-1e4, 1e4);
  if (!(v[0] < v[1]))
    n.fail("expected [lower, upper] with lower < upper, got [" + io::format_number(v[0]) + ", " +
           io::format_number(v[1]) + "]");
  return {v[0], v[1]};
}
}  // namespace

namespace {
double mc_max_mm() { return paper_data("claims").at("swhegpro_module_centre_mm").at("value").at(1).get<double>(); }
}  // namespace

RimTriangle rim_triangle(const Robot& robot) {
  const auto& p = pro_of(robot);
  RimTriangle t;
  t.centre_rod_mm = p.centre_rod_mm;
  t.base_mm = geom::Vec2(p.rod_base_x_mm, p.rod_base_y_mm);
  t.closed_rod_mm = p.closed_rod_mm;
  t.open_rod_mm = p.open_rod_mm;
  return t;
}

SLegDesign robot_sleg(const Robot& robot) {
  const auto& p = pro_of(robot);
  const RimTriangle t = rim_triangle(robot);
  const geom::Vec2 hub(p.hub_centre_x_mm, p.hub_centre_y_mm);
  SLegDesign d;
  d.rim_radius_mm = robot.specs.rim_radius_mm;
  d.hinge_mm = -hub;
  d.rod_base_mm = t.base_mm - hub;
  auto a = joint_position(t, t.closed_rod_mm);
  if (!a) throw InputError(robot.source + ": /rim_transform/closed_rod_mm: expected a rod length the triangle can assemble");
  d.joint_closed_mm = *a - hub;
  d.rim_gap_mm = p.rim_gap_mm;
  d.hub_radius_mm = p.hub_radius_mm;
  return d;
}

nlohmann::json rim_angle_at_rod(const Robot& robot, double rod_mm, const std::string& flag) {
  const RimTriangle t = rim_triangle(robot);
  auto a = joint_position(t, rod_mm);
  if (!a) {
    const auto r = assemblable_range(t);
    throw InputError(flag + ": a push rod of " + io::format_number(rod_mm) +
                     " mm cannot be assembled (the triangle closes only for " + io::format_number(r.min_mm) +
                     " to " + io::format_number(r.max_mm) + " mm)");
  }
  const double th = *theta_trans_rad(t, rod_mm);
  const bool inside = rod_mm >= t.closed_rod_mm - 1e-9 && rod_mm <= t.open_rod_mm + 1e-9;
  return {{"rod_mm", rod_mm}, {"joint_mm", vec_json(*a)}, {"theta_trans_deg", rad_to_deg(th)},
          {"status", inside ? "ok" : "outside_stroke"}};
}

nlohmann::json rod_for_rim_angle(const Robot& robot, double theta_deg, const std::string& flag) {
  const RimTriangle t = rim_triangle(robot);
  auto l = rod_for_theta_mm(t, deg_to_rad(theta_deg));
  if (!l) {
    const double lo = -rad_to_deg(theta_fix_rad(t)) - rad_to_deg(std::atan2(t.base_mm.y(), t.base_mm.x()));
    throw InputError(flag + ": an opening of " + io::format_number(theta_deg) +
                     " deg is outside the mechanism's range (" + io::format_number(lo) + " to " +
                     io::format_number(lo + 180.0) + " deg)");
  }
  nlohmann::json j = rim_angle_at_rod(robot, *l, flag);
  j["theta_trans_deg"] = theta_deg;
  return nlohmann::json{{"theta_trans_deg", theta_deg}, {"rod_mm", *l}, {"joint_mm", j["joint_mm"]},
                        {"status", j["status"]}};
}

MappingSummary summarize_mapping(const RimTriangle& t, double step_mm) {
  MappingSummary m;
  m.theta_fix_rad = theta_fix_rad(t);
  m.open_angle_rad = *theta_trans_rad(t, t.open_rod_mm);
  std::vector<double> x, y;
  const double span = t.open_rod_mm - t.closed_rod_mm;
  const auto n = static_cast<int>(std::ceil(span / step_mm - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double l = std::min(t.open_rod_mm, t.closed_rod_mm + step_mm * i);
    x.push_back(l);
    y.push_back(*theta_trans_rad(t, l));
  }
  const LineFit f = fit_line(x, y);
  m.slope_rad_per_mm = f.slope;
  m.intercept_rad = f.intercept;
  m.max_dev_rad = f.max_abs_residual;
  m.max_dev_at_mm = f.x_at_max_residual;
  m.rms_rad = f.rms_residual;
  m.points = f.points;
  m.fit_termination = f.termination;
  m.fit_converged = f.converged;
  return m;
}

StudyOutput run_rim_mapping_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"rod_step_mm", "linear_tolerance_deg", "hub_height_samples"});
  const double step = p.at("rod_step_mm").number_in(1e-3, 100.0);
  const double lin_tol_deg = p.at("linear_tolerance_deg").number_in(0.0, 90.0);
  const int samples = p.at("hub_height_samples").integer_in(8, 1000000);
  const Robot robot = study_robot(ctx, "swhegpro");
  const RimTriangle t = rim_triangle(robot);
  const MappingSummary m = summarize_mapping(t, step);
  StudyOutput out;
  auto& r = out.result;
  r["robot"] = robot.name;
  r["theta_fix_deg"] = rad_to_deg(m.theta_fix_rad);
  r["theta_fix_definition"] = "clockwise angle of OA below +x at the closed rod length, so theta_trans = 0 in wheel mode";
  r["closed_rod_mm"] = t.closed_rod_mm;
  r["open_rod_mm"] = t.open_rod_mm;
  r["stroke_mm"] = t.open_rod_mm - t.closed_rod_mm;
  const auto range = assemblable_range(t);
  r["assemblable_rod_mm"] = {range.min_mm, range.max_mm};
  r["open_angle_deg"] = rad_to_deg(m.open_angle_rad);
  r["linear_fit"] = {{"slope_deg_per_mm", rad_to_deg(m.slope_rad_per_mm)},
                     {"intercept_deg", rad_to_deg(m.intercept_rad)},
                     {"max_deviation_deg", rad_to_deg(m.max_dev_rad)},
                     {"max_deviation_at_rod_mm", m.max_dev_at_mm},
                     {"rms_deviation_deg", rad_to_deg(m.rms_rad)},
                     {"points", m.points},
                     {"rod_step_mm", step},
                     {"solver", "ceres DENSE_QR"},
                     {"termination", m.fit_termination}};
  // Branch analysis (docs/paper-notes.md): where "y_A < 0" stops being unique, where x_A = 0.
  const double phi_b = std::atan2(t.base_mm.y(), t.base_mm.x());
  const double a = t.centre_rod_mm, d = t.base_mm.norm();
  auto rod_at_gamma = [&](double g) { return std::sqrt(a * a + d * d - 2 * a * d * std::cos(g)); };
  const double l_unique = rod_at_gamma(-phi_b);
  const double l_x0 = rod_at_gamma(phi_b + kPi / 2);
  const auto jx0 = joint_position(t, l_x0);
  const double fix = m.theta_fix_rad;
  const double eps = 1e-6;
  const double paper_before = paper_theta_trans_rad(*joint_position(t, l_x0 - eps), fix);
  const double paper_after = paper_theta_trans_rad(*joint_position(t, l_x0 + eps), fix);
  r["branch"] = {{"both_joints_below_x_axis_for_rod_mm", {range.min_mm, l_unique}},
                 {"x_a_zero_at_rod_mm", l_x0},
                 {"x_a_zero_joint_mm", vec_json(*jx0)},
                 {"paper_formula_jump_deg", rad_to_deg(paper_after - paper_before)},
                 {"continuous_formula_jump_deg",
                  rad_to_deg(*theta_trans_rad(t, l_x0 + eps) - *theta_trans_rad(t, l_x0 - eps))}};
  // S-leg numbers.
  const SLegDesign sd = robot_sleg(robot);
  const ModulePose wheel = module_pose(sd, 0, 0);
  const ModulePose leg = module_pose(sd, m.open_angle_rad, m.open_angle_rad);
  const double wheel_r = max_radius_mm(wheel), leg_r = max_radius_mm(leg);
  const HubHeightRange hh = hub_height_range(leg, samples);
  const HubHeightRange hw = hub_height_range(wheel, samples);
  r["sleg"] = {{"wheel_radius_mm", wheel_r},
               {"leg_max_radius_mm", leg_r},
               {"compliant_arc_mm", compliant_arc_mm(sd)},
               {"hub_height_wheel_mm", {hw.min_mm, hw.max_mm}},
               {"hub_height_leg_mm", {hh.min_mm, hh.max_mm}},
               {"hub_height_samples", samples},
               {"joint_closed_hub_frame_mm", vec_json(sd.joint_closed_mm)},
               {"hinge_hub_frame_mm", vec_json(sd.hinge_mm)}};
  // Comparison only: the openings at which this model meets the paper's radii (an inverse
  // question about the paper's numbers, kept apart from the model's own results).
  for (const auto& [key, target] : {std::pair<const char*, double>{"spec_max_radius", robot.specs.max_radius_mm},
                                    std::pair<const char*, double>{"module_centre_max", mc_max_mm()}}) {
    if (auto th = opening_for_radius_rad(sd, target)) {
      auto& cmp = r["comparison_with_paper"];
      cmp[std::string("opening_for_") + key + "_deg"] = rad_to_deg(*th);
      const HubHeightRange hs = hub_height_range(module_pose(sd, *th, *th), samples);
      cmp[std::string("hub_height_at_") + key + "_opening_mm"] = {hs.min_mm, hs.max_mm};
      if (auto l = rod_for_theta_mm(t, *th)) cmp[std::string("rod_for_") + key + "_mm"] = *l;
    }
  }
  const double dev_deg = rad_to_deg(m.max_dev_rad);
  out.claims.push_back(bound_claim(
      "rim.mapping.linear_max_dev", "rod length -> rim angle is linear over the stroke (largest deviation of the exact mapping from the Ceres line fit)",
      "the mapping is linear", Decision{"max_deviation_from_line_deg", dev_deg, Comparator::AtMost, lin_tol_deg, 0, "deg", ""},
      "linear_tolerance_deg of the problem file: the paper gives no bound for 'linear'", paper_source::kTransformation));
  const std::string half_unit = "the table prints 0.1 m and 0.13 m: half a unit of the last digit is 5 mm";
  out.claims.push_back(numeric_claim("rim.spec.rim_radius", "wheel-mode radius of the module",
                                     robot.specs.rim_radius_mm, wheel_r, 5.0, "mm", half_unit, paper_source::kSpecTable));
  out.claims.push_back(numeric_claim("rim.spec.max_radius", "leg-mode maximum radius at the full stroke (the 100-130 mm stroke is a robot-file assumption; see paper-notes §13)",
                                     robot.specs.max_radius_mm, leg_r, 5.0, "mm", half_unit, paper_source::kSpecTable));
  const auto& mc = paper_data("claims").at("swhegpro_module_centre_mm").at("value");
  out.claims.push_back(numeric_claim("rim.module_centre.min", "lowest hub height of the S-leg turning on flat ground",
                                     mc.at(0).get<double>(), hh.min_mm, 5.0, "mm",
                                     "10 cm is printed to 1 cm: half a unit is 5 mm", paper_source::kTransformation));
  out.claims.push_back(numeric_claim("rim.module_centre.max", "highest hub height of the fully opened S-leg turning on flat ground (at the assumed stroke; 14.1 cm also exceeds the paper's own 13 cm maximum radius)",
                                     mc.at(1).get<double>(), hh.max_mm, 0.5, "mm",
                                     "14.1 cm is printed to 1 mm: half a unit is 0.5 mm", paper_source::kTransformation));
  return out;
}

// ------------------------------------------------------------------ rim compliance

RimDesign parse_rim_design(const io::JsonNode& n) {
  n.require_object();
  n.only_keys({"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "open_angle_deg"});
  RimDesign d;
  d.centre_rod_mm = n.at("centre_rod_mm").positive();
  d.rod_base_x_mm = n.at("rod_base_x_mm").number_in(-1e4, 1e4);
  d.rod_base_y_mm = n.at("rod_base_y_mm").number_in(-1e4, 1e4);
  d.open_angle_rad = deg_to_rad(n.at("open_angle_deg").number_in(0.0, 180.0));
  return d;
}

nlohmann::json rim_design_json(const RimDesign& d) {
  return {{"centre_rod_mm", d.centre_rod_mm}, {"rod_base_x_mm", d.rod_base_x_mm},
          {"rod_base_y_mm", d.rod_base_y_mm}, {"open_angle_deg", rad_to_deg(d.open_angle_rad)}};
}

nlohmann::json rim_evaluation_json(const RimEvaluation& e) {
  nlohmann::json cs = nlohmann::json::array();
  std::vector<std::string> violated;
  for (const auto& c : e.constraints) {
    nlohmann::json j = {{"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"sense", c.sense},
                        {"active", c.active}, {"satisfied", c.satisfied}};
    if (!c.worst_at.empty()) j["worst_at"] = c.worst_at;
    cs.push_back(j);
    if (!c.satisfied) violated.push_back(c.name);
  }
  if (!e.interference_free) violated.push_back("interference (exact contact)");
  return {{"objective_mm", e.objective_mm}, {"feasible", e.feasible}, {"interference_free", e.interference_free},
          {"leg_max_radius_mm", e.leg_max_radius_mm}, {"wheel_radius_mm", e.wheel_radius_mm},
          {"constraints", cs}, {"violated", violated}};
}

namespace {
/// Most seeds of one solver list, and most trade-off limits (each one optimisation run).
constexpr std::size_t kMaxRimSeeds = 1000;
}  // namespace

RimSetup parse_rim_setup(const io::JsonNode& p, const Robot& robot) {
  p.only_keys({"bounds", "limits", "path_steps", "solver", "tradeoff"});
  RimSetup s;
  s.robot = robot;
  const auto& pro = pro_of(robot);
  RimProblem& pb = s.problem;
  pb.rim_radius_mm = robot.specs.rim_radius_mm;
  pb.hub_centre_mm = geom::Vec2(pro.hub_centre_x_mm, pro.hub_centre_y_mm);
  pb.rim_gap_mm = pro.rim_gap_mm;
  pb.hub_radius_mm = pro.hub_radius_mm;
  auto b = p.at("bounds");
  b.only_keys({"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "open_angle_deg"});
  b.require_keys({"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "open_angle_deg"});
  auto [a0, a1] = bound_pair(b, "centre_rod_mm");
  auto [x0, x1] = bound_pair(b, "rod_base_x_mm");
  auto [y0, y1] = bound_pair(b, "rod_base_y_mm");
  auto [t0, t1] = bound_pair(b, "open_angle_deg");
  if (a0 <= 0) b.at("centre_rod_mm").fail_expected("a positive lower bound");
  if (t0 <= 0 || t1 >= 180) b.at("open_angle_deg").fail_expected("bounds inside (0, 180) deg");
  pb.lower = {a0, x0, y0, deg_to_rad(t0)};
  pb.upper = {a1, x1, y1, deg_to_rad(t1)};
  auto l = p.at("limits");
  l.only_keys({"min_clearance_mm", "max_radius_mm", "reach_band_mm", "actuator_min_mm", "actuator_max_mm",
               "transmission_min_deg", "transmission_max_deg", "min_lever_arm_mm"});
  pb.min_clearance_mm = l.at("min_clearance_mm").non_negative();
  pb.max_radius_mm = l.at("max_radius_mm").number_in(1.0, 10000.0);
  pb.reach_band_mm = l.at("reach_band_mm").non_negative();
  pb.actuator_min_mm = l.at("actuator_min_mm").positive();
  pb.actuator_max_mm = l.at("actuator_max_mm").positive();
  if (pb.actuator_max_mm < pb.actuator_min_mm) l.at("actuator_max_mm").fail_expected("a value >= actuator_min_mm");
  pb.transmission_min_rad = deg_to_rad(l.at("transmission_min_deg").number_in(0.0, 180.0));
  pb.transmission_max_rad = deg_to_rad(l.at("transmission_max_deg").number_in(0.0, 180.0));
  if (pb.transmission_max_rad < pb.transmission_min_rad)
    l.at("transmission_max_deg").fail_expected("a value >= transmission_min_deg");
  pb.min_lever_arm_mm = l.at("min_lever_arm_mm").non_negative();
  pb.path_steps = p.at("path_steps").integer_in(1, 200);
  auto sv = p.at("solver");
  sv.only_keys({"algorithm", "max_evaluations", "xtol_rel", "seeds"});
  pb.algorithm = sv.at("algorithm").string_of({"COBYLA", "AUGLAG"});
  pb.max_evaluations = sv.at("max_evaluations").integer_in(10, 1000000);
  pb.xtol_rel = sv.at("xtol_rel").number_in(1e-14, 1e-1);
  auto seeds = sv.at("seeds");
  if (seeds.size() > kMaxRimSeeds) seeds.fail_expected("at most " + std::to_string(kMaxRimSeeds) + " seeds");
  for (std::size_t i = 0; i < seeds.size(); ++i)
    pb.seeds.push_back(static_cast<std::uint64_t>(seeds.at(i).integer_in(0, 1000000000)));
  auto tr = p.at("tradeoff");
  tr.only_keys({"max_radius_mm", "seeds"});
  auto lim = tr.at("max_radius_mm");
  lim.only_keys({"from", "to", "step"});
  const double lo = lim.at("from").positive(), hi = lim.at("to").positive(), st = lim.at("step").positive();
  if (lo > hi) lim.at("from").fail_expected("a value <= /to");
  if ((hi - lo) / st + 1 > static_cast<double>(kMaxRimSeeds))
    lim.at("step").fail_expected("a step giving at most " + std::to_string(kMaxRimSeeds) + " limits");
  for (int i = 0; lo + st * i <= hi + 1e-9; ++i) s.tradeoff_limits_mm.push_back(lo + st * i);
  auto ts = tr.at("seeds");
  if (ts.size() > kMaxRimSeeds) ts.fail_expected("at most " + std::to_string(kMaxRimSeeds) + " seeds");
  for (std::size_t i = 0; i < ts.size(); ++i)
    s.tradeoff_seeds.push_back(static_cast<std::uint64_t>(ts.at(i).integer_in(0, 1000000000)));
  // The paper's design in the same model: 55 mm, B = (98.4, -21.5) mm. The paper gives no
  // leg-mode opening: we open it until its S-leg reaches the problem's max_radius_mm (the
  // specification), and also report it at the robot file's full stroke.
  const RimTriangle t = rim_triangle(robot);
  s.paper_full_stroke = {t.centre_rod_mm, t.base_mm.x(), t.base_mm.y(), *theta_trans_rad(t, t.open_rod_mm)};
  s.paper_design = s.paper_full_stroke;
  if (auto th = opening_for_radius_rad(robot_sleg(robot), pb.max_radius_mm)) s.paper_design.open_angle_rad = *th;
  return s;
}

RimSetup load_rim_setup(const std::string& path) {
  const std::string name = path.empty() ? "swhegpro_rim" : path;
  std::string text, file, base_dir;
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec)) {
    text = io::read_text_file(name);
    file = name;
    base_dir = std::filesystem::path(name).parent_path().string();
  } else if (auto b = builtin_file("problems/" + name + ".json")) {
    text = *b;
    file = "problems/" + name + ".json";
  } else {
    throw InputError("--problem: \"" + name + "\" is neither a readable file nor a built-in problem name");
  }
  const nlohmann::json doc = io::parse_json_text(text, file);
  io::JsonNode root(doc, file);
  root.only_keys({"schema", "study", "description", "robot", "compare_with_paper", "parameters"});
  root.at("schema").string_of({"wheelleg.problem/1"});
  root.at("study").string_of({"rim_compliance"});
  const Robot robot = root.has("robot") ? io::load_robot_named_at(root.at("robot"), base_dir) : io::load_robot("swhegpro");
  if (!robot.pro) root.at("robot").fail_expected("a robot with a rim_transform section");
  RimSetup s = parse_rim_setup(root.at("parameters"), robot);
  s.problem_file = file;
  return s;
}

nlohmann::json rim_evaluate_json(const RimSetup& s, const RimDesign& d, const std::string& file) {
  try {
    nlohmann::json j = rim_evaluation_json(evaluate_rim_design(s.problem, d));
    j["design"] = rim_design_json(d);
    return j;
  } catch (const UnassemblableDesign& e) {
    throw InputError(file + ": /" + e.field() + ": the design cannot be assembled: " + e.what());
  }
}

namespace {
nlohmann::json start_json(const RimStart& st) {
  return {{"seed", st.seed ? nlohmann::json(*st.seed) : nlohmann::json("paper_design")},
          {"start", rim_design_json(st.start)}, {"result", rim_design_json(st.result)},
          {"objective_mm", st.objective_mm}, {"feasible", st.feasible}, {"status", st.status},
          {"evaluations", st.evaluations}};
}
}  // namespace

nlohmann::json rim_optimize_json(const RimSetup& s) {
  const RimOptimum o = optimize_rim(s.problem, s.paper_design);
  nlohmann::json starts = nlohmann::json::array();
  for (const auto& st : o.starts) starts.push_back(start_json(st));
  const nlohmann::json ev = rim_evaluation_json(o.evaluation);
  nlohmann::json paper;
  try {
    paper = rim_evaluation_json(evaluate_rim_design(s.problem, s.paper_design));
  } catch (const UnassemblableDesign& e) {
    paper = {{"objective_mm", nullptr}, {"feasible", false}, {"constraints", nlohmann::json::array()},
             {"error", e.what()}};
  }
  paper["design"] = rim_design_json(s.paper_design);
  paper["opening_rule"] = "the paper gives no leg-mode opening: opened until the S-leg reaches max_radius_mm";
  nlohmann::json full;
  try {
    full = rim_evaluation_json(evaluate_rim_design(s.problem, s.paper_full_stroke));
  } catch (const UnassemblableDesign& e) {
    full = {{"feasible", false}, {"error", e.what()}};
  }
  full["design"] = rim_design_json(s.paper_full_stroke);
  nlohmann::json at_bound = nlohmann::json::array();
  {
    const double v[4] = {o.design.centre_rod_mm, o.design.rod_base_x_mm, o.design.rod_base_y_mm, o.design.open_angle_rad};
    const double lo[4] = {s.problem.lower.centre_rod_mm, s.problem.lower.rod_base_x_mm, s.problem.lower.rod_base_y_mm, s.problem.lower.open_angle_rad};
    const double hi[4] = {s.problem.upper.centre_rod_mm, s.problem.upper.rod_base_x_mm, s.problem.upper.rod_base_y_mm, s.problem.upper.open_angle_rad};
    const char* names[4] = {"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "open_angle_deg"};
    for (int i = 0; i < 4; ++i) {
      const double tol = 1e-6 * (hi[i] - lo[i]);
      if (v[i] <= lo[i] + tol) at_bound.push_back(std::string(names[i]) + " at lower bound");
      if (v[i] >= hi[i] - tol) at_bound.push_back(std::string(names[i]) + " at upper bound");
    }
  }
  return {{"design", rim_design_json(o.design)},
          {"objective_mm", o.evaluation.objective_mm},
          {"feasible", o.evaluation.feasible},
          {"interference_free", o.evaluation.interference_free},
          {"leg_max_radius_mm", o.evaluation.leg_max_radius_mm},
          {"constraints", ev["constraints"]},
          {"violated", ev["violated"]},
          {"bounds_active", at_bound},
          {"paper_design_evaluation", paper},
          {"paper_design_full_stroke_evaluation", full},
          {"path_sampling", {{"path_steps", s.problem.path_steps},
                             {"grid", "(path_steps + 1)^2 pairs (theta0, theta1) in [0, open_angle]^2; exact arc/segment tests per sample"}}},
          {"solver", {{"algorithm", o.algorithm}, {"evaluations", o.evaluations}, {"status", o.status},
                      {"converged", o.converged}, {"max_evaluations_per_start", s.problem.max_evaluations},
                      {"xtol_rel", s.problem.xtol_rel}, {"starts", starts}}}};
}

nlohmann::json rim_tradeoff_json(const RimSetup& s, const ProgressFn& progress) {
  nlohmann::json pts = nlohmann::json::array();
  std::string algorithm;
  const std::size_t n = s.tradeoff_limits_mm.size();
  report_progress(progress, 0, n, "");
  for (double lim : s.tradeoff_limits_mm) {
    RimProblem pb = s.problem;
    pb.max_radius_mm = lim;
    pb.seeds = s.tradeoff_seeds;
    const RimOptimum o = optimize_rim(pb, s.paper_design);
    algorithm = o.algorithm;
    // The leg must open into the band [limit - reach_band, limit]: each point is a target radius.
    pts.push_back({{"max_radius_limit_mm", lim}, {"reach_min_mm", lim - s.problem.reach_band_mm},
                   {"objective_mm", o.evaluation.objective_mm},
                   {"feasible", o.evaluation.feasible}, {"design", rim_design_json(o.design)},
                   {"leg_max_radius_mm", o.evaluation.leg_max_radius_mm},
                   {"status", o.status}, {"converged", o.converged}, {"evaluations", o.evaluations}});
    report_progress(progress, pts.size(), n, "");
  }
  return {{"points", pts}, {"reach_band_mm", s.problem.reach_band_mm},
          {"seeds", s.tradeoff_seeds}, {"algorithm", algorithm}};
}

StudyOutput run_rim_compliance_study(const io::JsonNode& p, const StudyContext& ctx) {
  const Robot robot = study_robot(ctx, "swhegpro");
  if (!robot.pro) p.fail("the study needs a robot with a rim_transform section");
  const RimSetup s = parse_rim_setup(p, robot);
  StudyOutput out;
  out.result = rim_optimize_json(s);
  out.result["tradeoff"] = rim_tradeoff_json(s);
  const bool converged = out.result["solver"]["converged"].get<bool>();
  const bool feas = out.result["feasible"].get<bool>() && converged;
  // The optimiser meeting its own constraints: internal consistency, not a paper number.
  out.claims.push_back(consistency(boolean_claim(
      "rim.optimum.feasible", "the optimised mechanism meets every constraint and the solver converged",
      "the chosen parameters avoid interference", true,
      flag_decision("feasible_and_converged", feas,
                    std::string("solver ") + (converged ? "converged" : "did not converge") + ", constraints " +
                        (out.result["feasible"].get<bool>() ? "all met" : "violated")),
      "every constraint of the compliance problem (paper-notes section 13) within the solver's tolerance",
      paper_source::kWheelParameters)));
  const auto& pe = out.result["paper_design_evaluation"];
  const double opt_obj = out.result["objective_mm"].get<double>();
  const double paper_obj = pe["objective_mm"].is_number() ? pe["objective_mm"].get<double>() : 0.0;
  // The optimiser beating a feasible design of the same model is a check of the optimiser,
  // not of the paper (the paper's design is not optimal in our model: paper-notes section 13).
  out.claims.push_back(consistency(bound_claim(
      "rim.optimum.vs_paper", "optimised compliant arc AC is at least the paper design's (same model)",
      "the paper chooses 55 mm and B = (98.4, -21.5) mm to maximise the compliant rim AC",
      Decision{"optimum_AC_mm", feas ? opt_obj : std::nan(""), Comparator::AtLeast, paper_obj - 1e-9, 0, "mm",
               "the paper design's AC in the same model is " + io::format_number(paper_obj) + " mm"},
      "an optimum must be at least as good as a feasible design; 1e-9 mm allows rounding", paper_source::kWheelParameters,
      {{"paper_design_mm", paper_obj}, {"paper_design_feasible", pe["feasible"]}, {"feasible_and_converged", feas}})));
  return out;
}

}  // namespace wheelleg
