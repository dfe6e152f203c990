#include "wheelleg/studies/rod_length_study.hpp"

#include <algorithm>
#include <cmath>

#include "paper_sources.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"

namespace wheelleg {

nlohmann::json rod_length_to_json(const RodLengthResult& r) {
  return {{"tread_mm", r.tread_mm},
          {"riser_mm", r.riser_mm},
          {"target_T_mm", r.target_span_mm},
          {"extension_mm", r.extension_mm},
          {"rod_length_mm", r.rod_length_mm},
          {"achieved_T_mm", r.achieved_span_mm},
          {"residual_mm", r.residual_mm},
          {"status", to_string(r.status)},
          {"d_extension_d_tread", r.d_extension_d_tread},
          {"d_extension_d_riser", r.d_extension_d_riser},
          {"d_T_d_extension", r.d_span_d_extension},
          {"valid_extension_mm", {r.interval.lo_mm, r.interval.hi_mm}},
          {"solver",
           {{"algorithm", r.solver.algorithm},
            {"iterations", r.solver.iterations},
            {"converged", r.solver.converged},
            {"termination", r.solver.termination}}}};
}

nlohmann::json climb_verdict_json(const ClimbVerdict& v) {
  nlohmann::json j = {{"status", v.status},
                      {"riser_contacts", v.riser_contacts},
                      {"slip_mm", v.slip_mm},
                      {"least_clearance_mm", v.least_clearance_mm},
                      {"max_friction_ratio", v.max_friction_ratio},
                      {"max_torque_nm", v.max_torque_nm}};
  if (!v.reason.empty()) j["reason"] = v.reason;
  return j;
}

nlohmann::json pitch_metrics_json(const PitchMetrics& p) {
  nlohmann::json j = {{"available", p.available}, {"wheelbase_mm", p.wheelbase_mm}};
  if (p.available) {
    j["pitch_rmse_deg"] = p.pitch_rmse_deg;
    j["delta_J_deg"] = p.delta_J_deg;
    j["D_bar_deg"] = p.D_bar_deg;
    j["centre_rmse_mm"] = p.centre_rmse_mm;
  }
  return j;
}

nlohmann::json extension_choice_json(const ExtensionChoice& c) {
  return {{"objective", to_string(c.objective)},
          {"status", c.status},
          {"extension_mm", c.extension_mm},
          {"objective_value", c.objective_value},
          {"solver",
           {{"algorithm", c.solver.algorithm},
            {"evaluations", c.solver.evaluations},
            {"status", c.solver.status},
            {"converged", c.solver.converged}}},
          {"climb", climb_verdict_json(c.climb)},
          {"pitch", pitch_metrics_json(c.pitch)}};
}

namespace {
// "Essentially fully opened" and "little adjustment": the rod retracts from the top of the
// valid interval by at most this fraction of the interval's length. Fixed before computing.
constexpr double kLittleFraction = 0.10;
/// Most grid stairs of the type-range scan (about a second of extension solves).
constexpr double kMaxTypeScanPoints = 1e6;
}  // namespace

StudyOutput run_rod_length_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"stairs", "type_range_step_mm"});
  const double scan_step = p.has("type_range_step_mm") ? p.at("type_range_step_mm").number_in(0.01, 50) : 1.0;
  const std::vector<ProblemStair> stairs = parse_problem_stairs(p.at("stairs"));
  // The type-range scan below: tread 240-450 mm by riser 80-165 mm at this step.
  const double scan_points = (std::floor(210.0 / scan_step + 1e-9) + 1) * (std::floor(85.0 / scan_step + 1e-9) + 1);
  if (scan_points > kMaxTypeScanPoints)
    p.at("type_range_step_mm").fail_expected("a step giving at most 1e6 grid stairs over the A/B/C ranges (" +
                                             io::format_number(scan_points, 4) + " at this step)");
  const Robot robot = study_robot(ctx, "swhegpro3");
  const Pro3Interval iv = robot_pro3_interval(robot, ctx.problem_file + ": /robot");
  const Pro3Linkage& k = *robot.pro3;
  const double little_mm = kLittleFraction * (iv.hi_mm - iv.lo_mm);

  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["valid_extension_mm"] = {iv.lo_mm, iv.hi_mm};
  out.result["T_at_max_extension_mm"] = iv.span_hi_mm;
  out.result["little_adjustment_threshold_mm"] = little_mm;
  out.result["stairs"] = nlohmann::json::array();

  nlohmann::json high_stairs = nlohmann::json::object();
  std::size_t high_count = 0;
  for (const ProblemStair& s : stairs) {
    const std::string& id = s.id;
    const double tread = s.tread_mm, riser = s.riser_mm;
    const RodLengthResult r = solve_rod_length(k, iv, tread, riser);
    const std::string type = to_string(classify_stair({tread, riser}));
    nlohmann::json row = rod_length_to_json(r);
    row["id"] = id;
    row["type"] = type;
    const double retraction = iv.hi_mm - r.extension_mm;
    row["retraction_from_full_mm"] = retraction;
    out.result["stairs"].push_back(row);

    const nlohmann::json computed = {{"status", to_string(r.status)},
                                     {"extension_mm", r.extension_mm},
                                     {"rod_length_mm", r.rod_length_mm},
                                     {"retraction_from_full_mm", retraction},
                                     {"target_T_mm", r.target_span_mm},
                                     {"T_at_max_extension_mm", iv.span_hi_mm}};
    // The solve itself: the paper defines the optimal length as the x with T(x) = T_Aim. A
    // solver meeting its own equation is a consistency check. In reach, |T(x*) - T_Aim| must
    // vanish; out of reach, x* is clamped to the stroke end and the residual keeps its sign.
    Decision solve;
    if (r.status == RodStatus::Ok)
      solve = Decision{"abs_residual_T_minus_T_Aim_mm", std::fabs(r.residual_mm), Comparator::AtMost, 1e-9, 0, "mm",
                       r.solver.converged ? "" : "the solver did not converge"};
    else
      solve = Decision{"residual_T_minus_T_Aim_mm", r.residual_mm,
                       r.status == RodStatus::BeyondMaxExtension ? Comparator::Below : Comparator::Above, 0, 0, "mm",
                       "T_Aim out of reach (" + to_string(r.status) + "): x* clamped to " + io::format_number(r.extension_mm) + " mm"};
    if (!r.solver.converged) solve.value = std::nan("");
    out.claims.push_back(consistency(bound_claim(
        "rodlength.extension." + id, "optimal push-rod extension x* with T(x*) = T_Aim for stair " + id,
        "the x with T(x) = T_Aim is the optimal push-rod length (clamped to the stroke if out of reach)", solve,
        "1e-9 mm: the bisection's own tolerance on T", paper_source::kWheelControl, computed)));
    // The paper's qualitative statement for the stair's type.
    const std::string little_reason = "10 % of the valid extension interval (" + io::format_number(little_mm) +
                                      " mm): 'little adjustment', chosen before computing (paper-notes section 11)";
    if (type == "A") {
      out.claims.push_back(bound_claim(
          "rodlength.status." + id, "stair " + id + " (A-type) is climbed with the wheel essentially fully opened",
          "A-type stairs are climbed with the fully opened wheel",
          Decision{"retraction_from_full_mm", retraction, Comparator::AtMost, little_mm, 0, "mm", ""}, little_reason,
          paper_source::kVerification, computed));
    } else if (type == "B") {
      out.claims.push_back(bound_claim(
          "rodlength.status." + id, "stair " + id + " (B-type): the spokes are too short even fully opened",
          "on B1 \"the length of spokes is insufficient\" (unstable climb)",
          Decision{"T_at_max_extension_minus_T_Aim_mm", iv.span_hi_mm - r.target_span_mm, Comparator::Below, 0, 0, "mm",
                   ""},
          "the fully opened span must fall short of T_Aim", paper_source::kSmoothnessStairTest, computed));
    } else if (type == "C") {
      out.claims.push_back(bound_claim(
          "rodlength.status." + id, "stair " + id + " (C-type) needs a shorter rod than fully opened",
          "C-type stairs need the optimal shrunk wheel (a shorter rod)",
          Decision{"retraction_from_full_mm", r.status == RodStatus::Ok ? retraction : std::nan(""), Comparator::Above,
                   little_mm, 0, "mm", r.status == RodStatus::Ok ? "" : "T_Aim out of reach"},
          little_reason, paper_source::kVerification, computed));
    }
    if (riser >= 135) {
      ++high_count;
      high_stairs[id] = retraction;
    }
  }
  if (high_count > 0) {
    double worst = 0;
    std::string worst_id;
    for (const auto& [sid, v] : high_stairs.items())
      if (v.get<double>() >= worst) worst = v.get<double>(), worst_id = sid;
    out.claims.push_back(bound_claim(
        "rodlength.little_adjustment.paper_stairs",
        "paper stairs with riser >= 135 mm: the optimal rod is within 10% of the valid interval of full extension",
        "adjusting the wheel brings little on stairs of 135 mm or higher",
        Decision{"max_retraction_from_full_mm", worst, Comparator::AtMost, little_mm, 0, "mm", "largest on " + worst_id},
        "10 % of the valid extension interval (paper-notes section 11)", paper_source::kVerification,
        {{"retraction_from_full_mm", high_stairs}}));
  }

  // The whole A- and B-type ranges (riser >= 135 mm) against the C-type range, on a grid.
  double ab_max = 0, ab_at_t = 0, ab_at_h = 0, c_max = 0, c_at_t = 0, c_at_h = 0;
  std::size_t ab_n = 0, ab_little = 0, ab_beyond = 0, c_n = 0;
  SpanInverse inv(k, iv);
  RodStatus st;
  const auto nt = static_cast<std::size_t>(std::floor((450.0 - 240.0) / scan_step + 1e-9)) + 1;
  const auto nh = static_cast<std::size_t>(std::floor((165.0 - 80.0) / scan_step + 1e-9)) + 1;
  for (std::size_t a = 0; a < nt; ++a) {
    const double t = 240.0 + scan_step * static_cast<double>(a);
    for (std::size_t b = 0; b < nh; ++b) {
      const double h = 80.0 + scan_step * static_cast<double>(b);
      const StairType ty = classify_stair({t, h});
      if (ty == StairType::None) continue;
      const double retraction = iv.hi_mm - inv.extension_for_stair(t, h, st);
      if (ty == StairType::C) {
        ++c_n;
        if (retraction > c_max) c_max = retraction, c_at_t = t, c_at_h = h;
      } else {
        ++ab_n;
        ab_little += retraction <= little_mm ? 1 : 0;
        ab_beyond += st == RodStatus::BeyondMaxExtension ? 1 : 0;
        if (retraction > ab_max) ab_max = retraction, ab_at_t = t, ab_at_h = h;
      }
    }
  }
  const nlohmann::json scan = {
      {"grid_step_mm", scan_step},
      {"ab_stairs", ab_n},
      {"ab_max_retraction_mm", ab_max},
      {"ab_max_retraction_at", {{"tread_mm", ab_at_t}, {"riser_mm", ab_at_h}}},
      {"ab_fraction_within_threshold", ab_n ? static_cast<double>(ab_little) / static_cast<double>(ab_n) : 0.0},
      {"ab_fraction_beyond_max_extension", ab_n ? static_cast<double>(ab_beyond) / static_cast<double>(ab_n) : 0.0},
      {"c_stairs", c_n},
      {"c_max_retraction_mm", c_max},
      {"c_max_retraction_at", {{"tread_mm", c_at_t}, {"riser_mm", c_at_h}}},
      {"threshold_mm", little_mm}};
  out.result["type_range_scan"] = scan;
  out.claims.push_back(bound_claim(
      "rodlength.little_adjustment.type_ranges",
      "every A/B-type stair (riser 135-165 mm): the optimal rod is within 10% of the valid interval of full extension",
      "adjusting the wheel brings little on stairs of 135 mm or higher",
      Decision{"max_retraction_from_full_mm", ab_n > 0 ? ab_max : std::nan(""), Comparator::AtMost, little_mm, 0, "mm",
               "largest at " + io::format_number(ab_at_t) + " x " + io::format_number(ab_at_h) + " mm, over " +
                   std::to_string(ab_n) + " A/B stairs on a " + io::format_number(scan_step) + " mm grid"},
      "10 % of the valid extension interval (paper-notes section 11)", paper_source::kVerification, scan));
  return out;
}

}  // namespace wheelleg
