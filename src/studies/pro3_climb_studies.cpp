#include "wheelleg/studies/pro3_climb_studies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "paper_sources.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/solvers/max_step.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

// Wheelbases a pro3_wheelbase problem may sweep (each is a full climb), as the CLI allows.
constexpr double kMaxStudySweepPoints = 5000;

nlohmann::json eval_json(const WheelbaseEval& e) {
  return {{"wheelbase_mm", e.wheelbase_mm},
          {"rmse_mm", e.rmse_mm},
          {"pitch_rmse_deg", e.pitch_rmse_deg},
          {"cost_mean_deviation_deg", e.cost_mean_deviation_deg},
          {"cost_gap_deg", e.cost_gap_deg},
          {"phase_mean_deg", e.phase_mean_deg},
          {"phase_min_deg", e.phase_min_deg},
          {"phase_max_deg", e.phase_max_deg}};
}

// Compact label for ids: 300 -> "300", 300.5 -> "300.5".
std::string label(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s = buf;
  if (s == "-0.000000") s = "0.000000";
  return s;
}
}  // namespace

nlohmann::json pro3_wheel_json(const Pro3Wheel& w) {
  nlohmann::json j = {{"spoke_reading", w.reading},
                      {"kind", to_string(w.kind)},
                      {"max_radius_mm", w.max_radius_mm},
                      {"tip_radius_mm", w.tip_radius_mm},
                      {"L0_mm", w.L0_mm},
                      {"L5_mm", w.L5_mm},
                      {"alpha6_deg", rad_to_deg(w.alpha6_rad)}};
  if (w.kind == SpokeReadingKind::PivotedArc) {
    j["alpha2_deg"] = rad_to_deg(w.alpha2_rad);
    j["hub_radius_mm"] = w.hub_radius_mm;
  }
  return j;
}

nlohmann::json climb_summary_json(const ClimbResult& c) {
  nlohmann::json j = {{"status", c.status},
                      {"tread_mm", c.stair.tread_mm},
                      {"riser_mm", c.stair.riser_mm},
                      {"steps", c.stair.steps},
                      {"extension_mm", c.wheel.extension_mm},
                      {"wheel", pro3_wheel_json(c.wheel)},
                      {"phases", c.phases.size()},
                      {"output_steps", c.samples.size()},
                      {"steady", c.steady},
                      {"spoke_riser", {{"hit", c.riser_hit},
                                       {"least_clearance_mm", c.riser_clearance_mm},
                                       {"at_step", c.riser_clearance_step}}}};
  j["verdict"] = c.verdict();
  j["contact_model"] = to_string(c.contact_model);
  j["steady_tolerance_mm"] = kSteadyTolerance_mm;
  j["steps_simulated"] = c.steps_simulated;
  if (c.contact_model == ContactModel::Friction)
    j["contacts"] = {{"friction_coefficient", c.loads.mu},
                     {"torque_limit_nm", c.loads.torque_limit_nmm / 1000.0},
                     {"riser_contacts", c.riser_contacts},
                     {"slip_mm", c.slip_mm},
                     {"max_friction_ratio", c.max_friction_ratio},
                     {"max_torque_nm", c.max_torque_nm},
                     {"max_push_n", c.max_push_n},
                     {"double_slides", c.slide_phases},
                     {"drops", c.drop_phases}};
  if (c.status != "ok") {
    j["reason"] = c.reason;
    j["jam"] = c.jam;
    j["where_x_mm"] = c.where_x_mm;
    j["where_step"] = c.where_step;
  }
  j["drift_mm"] = c.drift_mm;
  if (c.steady) j["steady_from_step"] = c.steady_from_step;
  if (c.steady_phi_end_rad > 0) {  // the simulation itself repeated within the tolerance
    j["steady_residual_mm"] = c.steady_residual_mm;
    j["steady_phi_deg"] = {rad_to_deg(c.steady_phi_start_rad), rad_to_deg(c.steady_phi_end_rad)};
  }
  if (c.orbit.analysed) j["periodic_orbit"] = periodic_orbit_json(c);
  if (!c.transient_jam.empty())
    j["transient"] = {{"jam", c.transient_jam}, {"reason", c.transient_reason}, {"where_step", c.transient_where_step}};
  if (c.status == "ok" && !c.steady) j["no_steady_state_reason"] = no_steady_state_reason(c);
  return j;
}

nlohmann::json periodic_orbit_json(const ClimbResult& c) {
  const ClimbOrbit& o = c.orbit;
  const nlohmann::json null;
  nlohmann::json j = {{"found", o.found},
                      {"stable", o.has_fixed_point && o.stable},
                      {"marginal", o.has_fixed_point && o.marginal},
                      {"multiplier", o.has_fixed_point ? nlohmann::json(o.multiplier) : null},
                      {"steps_to_settle", o.found ? nlohmann::json(o.steps_to_settle) : null},
                      {"method", o.method},
                      {"decides", o.decides},
                      {"fate", o.fate},
                      {"fast_drift", o.fast_drift},
                      {"drift_per_step_mm", o.drift_mm},
                      {"evaluations", o.evaluations},
                      {"section", {{"wheel_angle_deg", rad_to_deg(o.theta_section_rad)},
                                   {"step", o.section_step},
                                   {"approach_state_mm", o.start_state_mm}}}};
  if (!o.decides) j["not_deciding"] = o.not_deciding;
  if (o.has_fixed_point) {
    nlohmann::json f = {{"state_mm", o.fixed_point_mm}};
    if (!o.cycle.empty()) {
      f["contact"] = o.contact.kind();
      f["contact_from_nosing_mm"] = o.contact_from_nosing_mm;
    }
    j["fixed_point"] = f;
  } else {
    j["fixed_point"] = null;
  }
  if (std::isfinite(o.contact_along_spoke_mm) && std::isfinite(o.contact_along_spoke_next_mm))
    j["contact_along_spoke_mm"] = {o.contact_along_spoke_mm, o.contact_along_spoke_next_mm};
  if (o.scanned) {
    j["fixed_points"] = nlohmann::json::array();
    for (const auto& f : o.fixed_points)
      j["fixed_points"].push_back({{"state_mm", f.state_mm},
                                   {"multiplier", std::isfinite(f.multiplier) ? nlohmann::json(f.multiplier) : null},
                                   {"stable", f.stable},
                                   {"marginal", f.marginal}});
  }
  return j;
}

nlohmann::json wheelbase_report(const Robot& robot, const WheelbaseRequest& req,
                                WheelbaseStudy* study_out, ClimbResult* climb_out) {
  const Pro3Wheel wheel = pro3_wheel_for(robot, req.extension_mm);
  StairProfile st;
  st.tread_mm = req.tread_mm;
  st.riser_mm = req.riser_mm;
  st.steps = req.steps.value_or(kClimbStepCap);
  report_progress(req.progress, 0, 1, "climbing the stair");
  ClimbResult climb = simulate_climb(
      wheel, st, pro3_climb_options(robot, req.tread_mm, req.riser_mm, req.contact, req.friction, !req.steps));
  nlohmann::json j = {{"robot", robot.name},
                      {"tread_mm", req.tread_mm},
                      {"riser_mm", req.riser_mm},
                      {"extension_mm", wheel.extension_mm},
                      {"climb", climb_summary_json(climb)}};
  j["climb"].erase("status");
  if (climb.status != "ok" || !climb.steady) {
    // A climb that never settles has no steady cycle to measure: status "no_steady_state".
    j["status"] = climb.status != "ok" ? "cannot_climb" : "no_steady_state";
    j["reason"] = climb.status != "ok" ? climb.reason : no_steady_state_reason(climb);
    if (climb.status != "ok") j["where_x_mm"] = climb.where_x_mm;
    if (climb_out) *climb_out = std::move(climb);
    return j;
  }
  PeriodicTrajectory traj(climb);
  WheelbaseSweepOptions o;
  o.min_mm = req.min_mm;
  o.max_mm = req.max_mm;
  o.step_mm = req.step_mm;
  o.samples = req.samples;
  o.progress = req.progress;
  WheelbaseStudy s = solve_wheelbase(traj, wheel, o);
  j["status"] = "ok";
  j["optimum"] = eval_json(s.optimum);
  j["sweep_best"] = eval_json(s.sweep_best);
  j["sweep"] = nlohmann::json::array();
  for (const auto& e : s.sweep)
    j["sweep"].push_back({{"wheelbase_mm", e.wheelbase_mm}, {"rmse_mm", e.rmse_mm},
                          {"pitch_rmse_deg", e.pitch_rmse_deg}});
  j["bounds_mm"] = {s.lo_mm, s.hi_mm};
  j["step_mm"] = s.step_mm;
  j["lower_bound_rule"] = "two maximum wheel radii (" + num(wheelbase_lower_bound_mm(wheel)) + " mm)";
  j["solver"] = {{"algorithm", s.solver.algorithm},
                 {"evaluations", s.solver.evaluations},
                 {"status", s.solver.status},
                 {"converged", s.solver.converged}};
  j["metric"] =
      "RMSE of the body centre's perpendicular deviation from a line at the stair slope, best "
      "offset, over one steady 120-deg cycle of the front wheel (" +
      std::to_string(req.samples) + " uniform samples)";
  if (study_out) *study_out = std::move(s);
  if (climb_out) *climb_out = std::move(climb);
  return j;
}

io::ReplayTable climb_table(const ClimbResult& c, std::optional<double> wheelbase_mm) {
  io::ReplayTable t;
  const std::size_t n = c.samples.size();
  auto number = [&](const char* name, const char* label, const char* unit, int decimals) -> std::vector<std::optional<double>>& {
    auto& col = t.add_number(name, label, unit, decimals);
    col.numbers.reserve(n);
    return col.numbers;
  };
  auto& phi = number("wheel_angle_deg", "wheel angle", "deg", 6);
  auto& hx = number("hub_x_mm", "front hub x", "mm", 6);
  auto& hy = number("hub_y_mm", "front hub y", "mm", 6);
  auto& cx = number("contact_x_mm", "contact x", "mm", 6);
  auto& cy = number("contact_y_mm", "contact y", "mm", 6);
  auto& kind = t.add_label("contact_kind", "contact").labels;
  auto& spoke = number("contact_spoke", "spoke in contact", "", 0);
  auto& step = number("contact_step", "stair step in contact", "", 0);
  for (const auto& s : c.samples) {
    phi.push_back(rad_to_deg(s.phi_rad));
    hx.push_back(s.hub.x);
    hy.push_back(s.hub.y);
    cx.push_back(s.contact.x);
    cy.push_back(s.contact.y);
    kind.push_back(s.info.kind());
    spoke.push_back(s.info.spoke);
    step.push_back(s.info.step);
  }
  if (c.contact_model == ContactModel::Friction) {
    auto& motion = t.add_label("motion", "motion").labels;
    for (const auto& s : c.samples) motion.push_back(to_string(s.motion));
  }
  if (wheelbase_mm) {
    const std::vector<std::optional<BodySample>> rear = climb_two_wheel(c, *wheelbase_mm);
    auto& ra = number("rear_wheel_angle_deg", "rear wheel angle", "deg", 6);
    auto& rx = number("rear_hub_x_mm", "rear hub x", "mm", 6);
    auto& ry = number("rear_hub_y_mm", "rear hub y", "mm", 6);
    auto& pitch = number("body_pitch_deg", "body pitch", "deg", 6);
    auto& phase = number("phase_difference_deg", "phase difference", "deg", 6);
    auto& cost = number("cost_J_deg", "cost J", "deg", 6);
    for (const auto& b : rear) {
      auto cell = [&](double v) { return b ? std::optional<double>(v) : std::nullopt; };
      ra.push_back(cell(b ? rad_to_deg(b->rear_phi_rad) : 0));
      rx.push_back(cell(b ? b->rear_hub.x : 0));
      ry.push_back(cell(b ? b->rear_hub.y : 0));
      pitch.push_back(cell(b ? rad_to_deg(b->pitch_rad) : 0));
      phase.push_back(cell(b ? rad_to_deg(b->front_phi_rad - b->rear_phi_rad) : 0));
      cost.push_back(cell(b ? rad_to_deg(std::fabs(b->pitch_rad)) : 0));
    }
  }
  return t;
}

std::string climb_csv(const ClimbResult& c, std::optional<double> wheelbase_mm) {
  return io::replay_table_csv(climb_table(c, wheelbase_mm));
}

ContactPhase contact_phase(const ClimbSample& s) {
  if (s.info.stair_part == StairPart::Riser) return ContactPhase::RiserContact;
  switch (s.motion) {
    case MotionKind::Pivot:
    case MotionKind::Roll: return ContactPhase::Stick;
    case MotionKind::DoubleSlide: return ContactPhase::Slide;
    case MotionKind::Drop: return ContactPhase::Drop;
  }
  return ContactPhase::Stick;
}

const char* contact_phase_colour(ContactPhase p) {
  switch (p) {
    case ContactPhase::Stick: return "#2ca02c";
    case ContactPhase::Slide: return "#ff7f0e";
    case ContactPhase::Drop: return "#d62728";
    case ContactPhase::RiserContact: return "#1f77b4";
  }
  return "#000000";
}

std::string to_string(ContactPhase p) {
  switch (p) {
    case ContactPhase::Stick: return "stick";
    case ContactPhase::Slide: return "slide";
    case ContactPhase::Drop: return "drop";
    case ContactPhase::RiserContact: return "riser contact";
  }
  return "stick";
}

std::string sweep_csv(const WheelbaseStudy& s) {
  std::ostringstream os;
  os << "wheelbase_mm,rmse_mm,pitch_rmse_deg,cost_mean_deviation_deg,cost_gap_deg,phase_mean_deg\n";
  for (const auto& e : s.sweep)
    os << num(e.wheelbase_mm) << ',' << num(e.rmse_mm) << ',' << num(e.pitch_rmse_deg) << ','
       << num(e.cost_mean_deviation_deg) << ',' << num(e.cost_gap_deg) << ','
       << num(e.phase_mean_deg) << "\n";
  return os.str();
}

StudyOutput run_pro3_wheelbase_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"tread_mm", "riser_mm", "extension_mm", "steps", "step_mm", "samples_per_cycle",
               "clearly_worse_ratio", "phase_series_points", "check_stairs"});
  const Robot robot = study_robot(ctx, "swhegpro3");
  WheelbaseRequest req;
  // Bounded as the CLI bounds them: the stair sizes of models/stair.hpp, and a sweep of at most
  // kMaxStudySweepPoints wheelbases.
  req.tread_mm = problem_stair_tread(p.at("tread_mm"));
  req.riser_mm = problem_stair_riser(p.at("riser_mm"));
  if (p.has("extension_mm")) {
    try {
      req.extension_mm = p.at("extension_mm").number();
      (void)pro3_wheel_for(robot, req.extension_mm, p.file() + ": " + p.pointer() + "/extension_mm");
    } catch (const InputError&) {
      p.at("extension_mm").fail_expected("an extension within the robot's push-rod stroke");
    }
  }
  if (p.has("steps")) req.steps = p.at("steps").integer_in(1, 1000);
  if (p.has("step_mm")) {
    req.step_mm = p.at("step_mm").number_in(1e-3, 100.0);
    // The default sweep spans sqrt(L^2 + H^2) above its lower bound.
    const double points = std::hypot(req.tread_mm, req.riser_mm) / req.step_mm + 1;
    if (points > kMaxStudySweepPoints)
      p.at("step_mm").fail_expected("a step giving at most " + std::to_string(static_cast<int>(kMaxStudySweepPoints)) +
                                    " sweep points (this one gives " + std::to_string(static_cast<long long>(points)) + ")");
  }
  if (p.has("samples_per_cycle")) req.samples = p.at("samples_per_cycle").integer_in(8, 100000);
  const double worse_ratio = p.at("clearly_worse_ratio").number_in(1.0, 100.0);
  const int series_points = p.has("phase_series_points") ? p.at("phase_series_points").integer_in(8, 100000) : 120;
  const std::vector<ProblemStair> check_stairs =
      p.has("check_stairs") ? parse_problem_stairs(p.at("check_stairs")) : std::vector<ProblemStair>{};

  StudyOutput out;
  WheelbaseStudy s;
  ClimbResult climb;
  out.result = wheelbase_report(robot, req, &s, &climb);
  const std::string tag = label(req.tread_mm) + "x" + label(req.riser_mm);
  const auto& ref = paper_data("claims");
  const double paper_opt = ref.at("swhegpro3_optimal_wheelbase_mm").at("value").get<double>();
  const auto worse = ref.at("swhegpro3_worse_wheelbases_mm").at("value").get<std::vector<double>>();
  const bool ok = out.result.at("status") == "ok";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.claims.push_back(numeric_claim("wheelbase.optimum." + tag,
                                     "wheelbase minimising the body-centre RMSE on the " + tag + " mm stair",
                                     paper_opt, ok ? s.optimum.wheelbase_mm : nan, 5.0, "mm",
                                     "the paper states 510 mm, compared at 10 mm spacing (460/510/560); our sweep resolves 1 mm, the issue allows +-5 mm",
                                     paper_source::kWheelbase));
  if (ok) {
    PeriodicTrajectory traj(climb);
    nlohmann::json comps = nlohmann::json::array();
    auto series_json = [&](double W) {
      std::vector<BodySample> ser;
      const WheelbaseEval e = evaluate_wheelbase(traj, W, series_points, &ser);
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& b : ser)
        rows.push_back({{"cycle_fraction", (b.front_phi_rad - traj.phi_base_rad()) / traj.period_rad()},
                        {"front_wheel_deg", rad_to_deg(b.front_phi_rad)},
                        {"rear_wheel_deg", rad_to_deg(b.rear_phi_rad)},
                        {"phase_difference_deg", rad_to_deg(b.front_phi_rad - b.rear_phi_rad)},
                        {"body_pitch_deg", rad_to_deg(b.pitch_rad)},
                        {"cost_J_deg", rad_to_deg(std::fabs(b.pitch_rad))},
                        {"centre_deviation_mm", b.deviation_mm}});
      return std::make_pair(e, rows);
    };
    for (double W : worse) {
      const auto [e, rows] = series_json(W);
      nlohmann::json cj = eval_json(e);
      cj["cost_series"] = rows;
      comps.push_back(cj);
      const double ratio = e.rmse_mm / s.optimum.rmse_mm;
      out.claims.push_back(bound_claim(
          "wheelbase.worse." + label(W),
          "a " + label(W) + " mm wheelbase climbs clearly worse than the optimum "
              "(RMSE at least " + label(worse_ratio) + " x the optimum's)",
          "460 mm and 560 mm climb worse than the optimal wheelbase",
          Decision{"rmse_ratio_to_optimum", ratio, Comparator::AtLeast, worse_ratio, 0, "",
                   "RMSE " + io::format_number(e.rmse_mm, 4) + " mm against " + io::format_number(s.optimum.rmse_mm, 4) +
                       " mm at " + io::format_number(s.optimum.wheelbase_mm, 4) + " mm"},
          "clearly_worse_ratio of the problem file, fixed before computing: the paper gives no figure",
          paper_source::kWheelbase, {{"rmse_mm", e.rmse_mm}, {"optimum_rmse_mm", s.optimum.rmse_mm}}));
    }
    out.result["comparisons"] = comps;
    const auto [eo, rows] = series_json(s.optimum.wheelbase_mm);
    out.result["phase_difference"] = {
        {"wheelbase_mm", s.optimum.wheelbase_mm},
        {"note", "front minus rear wheel angle over one steady cycle; time is proportional to the front wheel angle"},
        {"series", rows}};
    (void)eo;
  } else {
    for (double W : worse)
      out.claims.push_back(bound_claim(
          "wheelbase.worse." + label(W), "wheelbase comparison",
          "460 mm and 560 mm climb worse than the optimal wheelbase",
          Decision{"rmse_ratio_to_optimum", nan, Comparator::AtLeast, worse_ratio, 0, "", "the 300 x 160 climb failed"},
          "clearly_worse_ratio of the problem file", paper_source::kWheelbase, {{"reason", out.result.at("reason")}}));
  }
  // Spoke-riser check over the listed stairs (paper figure "Situations should be considered
  // to determine the wheel parameters").
  if (p.has("check_stairs")) {
    nlohmann::json checks = nlohmann::json::array();
    const Pro3Wheel wheel = pro3_wheel_for(robot, req.extension_mm);
    for (const ProblemStair& e : check_stairs) {
      StairProfile st;
      st.tread_mm = e.tread_mm;
      st.riser_mm = e.riser_mm;
      st.steps = req.steps.value_or(kClimbStepCap);
      const ClimbResult c =
          simulate_climb(wheel, st, pro3_climb_options(robot, st.tread_mm, st.riser_mm, req.contact, req.friction, !req.steps));
      nlohmann::json cj = climb_summary_json(c);
      cj["id"] = e.id;
      checks.push_back(cj);
    }
    out.result["spoke_riser_check"] = checks;
  }
  return out;
}

StudyOutput run_pro3_max_step_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"extension_mm", "landing_mm", "scan_step_mm", "resolution_mm"});
  std::optional<double> ext;
  if (p.has("extension_mm")) ext = p.at("extension_mm").number();
  MaxStepOptions o;
  // Each scanned riser is a climb over the landing: both bounded (the paper's landing is 600 mm).
  o.landing_mm = p.at("landing_mm").number_in(1.0, 10000.0);
  o.scan_step_mm = p.at("scan_step_mm").number_in(0.01, 100.0);
  o.resolution_mm = p.at("resolution_mm").number_in(1e-4, 10.0);
  const Robot robot = study_robot(ctx, "swhegpro3");
  const Pro3Wheel wheel = pro3_wheel_for(robot, ext, p.file() + ": " + p.pointer() + "/extension_mm");
  const MaxStepResult r = max_single_step(wheel, o);
  StudyOutput out;
  out.result = {{"robot", robot.name},
                {"extension_mm", wheel.extension_mm},
                {"max_radius_mm", wheel.max_radius_mm},
                {"status", r.status},
                {"max_riser_mm", r.max_riser_mm},
                {"first_failing_riser_mm", r.first_failing_riser_mm},
                {"limiting_reason", r.limiting_reason},
                {"climbs_simulated", r.climbs_simulated},
                {"scan_to_mm", r.scan_to_mm},
                {"landing_mm", o.landing_mm},
                {"resolution_mm", o.resolution_mm}};
  const auto& ref = paper_data("claims").at("swhegpro3_max_single_step_mm");
  const double paper_mm = ref.at("value").get<double>();
  out.claims.push_back(bound_claim(
      "maxstep.swhegpro3.geometric_reach",
      "the fully opened wheel's geometry reaches the paper's highest single step (the paper "
      "blames friction and rear-wheel torque, not geometry, for failing higher)",
      "the robot climbs a 200 mm step",
      Decision{"max_riser_mm", r.status == "ok" ? r.max_riser_mm : std::nan(""), Comparator::AtLeast, paper_mm, 0, "mm",
               "rigid contact, resolution " + io::format_number(o.resolution_mm) + " mm"},
      "the paper's 200 mm step is a lower bound on what the geometry must reach", ref.at("source").get<std::string>(),
      {{"status", r.status}, {"first_failing_riser_mm", r.first_failing_riser_mm}}));
  // With friction and the motor's torque limit (docs/paper-notes.md §15): the paper's
  // explanation of its limit. It built the step from 2 cm foam pads and climbed 20 cm, not
  // 22 cm, so its limit lies in [200, 220) mm.
  MaxStepOptions of = o;
  of.contact = ContactModel::Friction;
  of.robot = &robot;
  const MaxStepResult rf = max_single_step(wheel, of);
  out.result["friction"] = {{"status", rf.status},
                            {"max_riser_mm", rf.max_riser_mm},
                            {"first_failing_riser_mm", rf.first_failing_riser_mm},
                            {"limiting_reason", rf.limiting_reason},
                            {"climbs_simulated", rf.climbs_simulated}};
  out.claims.push_back(bound_claim(
      "maxstep.swhegpro3.friction_torque",
      "with friction and the motor's torque limit the highest single step lies in [200, 220) mm "
      "(the paper stacked 2 cm foam pads: 20 cm climbed, 22 cm not)",
      "the robot climbs a 200 mm step and no higher, for lack of friction and rear-wheel torque",
      Decision{"max_riser_mm", rf.status == "ok" ? rf.max_riser_mm : std::nan(""), Comparator::InRange, paper_mm, paper_mm + 20.0,
               "mm", ""},
      "the paper's step grew in 2 cm foam pads: 20 cm climbed, 22 cm not", ref.at("source").get<std::string>(),
      {{"status", rf.status}, {"limiting_reason", rf.limiting_reason}, {"first_failing_riser_mm", rf.first_failing_riser_mm}}));
  return out;
}

}  // namespace wheelleg
