#include "wheelleg/studies/rod_length_study.hpp"

#include <algorithm>
#include <cmath>

#include "wheelleg/errors.hpp"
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
constexpr const char* kVerification = "section 'Verification of Transformation Controlling Method'";
constexpr const char* kControl = "section 'Wheel Module Control', Eq. (T_Aim) and T(x) = T_Aim";
constexpr const char* kSmoothness = "section 'Moving Smoothness' (SWhegPro3 Performance), Fig. 'Pro3 Stair Test'(c)";
// "Essentially fully opened" and "little adjustment": the rod retracts from the top of the
// valid interval by at most this fraction of the interval's length. Fixed before computing.
constexpr double kLittleFraction = 0.10;
}  // namespace

StudyOutput run_rod_length_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"stairs", "type_range_step_mm"});
  const double scan_step = p.has("type_range_step_mm") ? p.at("type_range_step_mm").number_in(0.01, 50) : 1.0;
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

  auto stairs = p.at("stairs");
  nlohmann::json high_stairs = nlohmann::json::object();
  bool high_all_little = true;
  std::size_t high_count = 0;
  for (std::size_t i = 0; i < stairs.size(); ++i) {
    auto s = stairs.at(i);
    s.only_keys({"id", "tread_mm", "riser_mm"});
    const std::string id = s.at("id").string();
    const double tread = s.at("tread_mm").positive(), riser = s.at("riser_mm").positive();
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
                                     {"retraction_from_full_mm", retraction},
                                     {"target_T_mm", r.target_span_mm},
                                     {"T_at_max_extension_mm", iv.span_hi_mm}};
    // The solve itself: the paper defines the optimal length as the x with T(x) = T_Aim.
    const bool solved = r.solver.converged &&
                        (r.status != RodStatus::Ok || std::fabs(r.residual_mm) <= 1e-9);
    out.claims.push_back(qualitative_claim(
        "rodlength.extension." + id, "optimal push-rod extension x* with T(x*) = T_Aim for stair " + id,
        "the x with T(x) = T_Aim is the optimal push-rod length (clamped to the stroke if out of reach)",
        {{"extension_mm", r.extension_mm}, {"rod_length_mm", r.rod_length_mm}, {"residual_mm", r.residual_mm},
         {"status", to_string(r.status)}, {"converged", r.solver.converged}},
        solved, "mm", kControl));
    // The paper's qualitative statement for the stair's type.
    if (type == "A") {
      out.claims.push_back(qualitative_claim(
          "rodlength.status." + id, "stair " + id + " (A-type) is climbed with the wheel essentially fully opened",
          "A-type stairs are climbed with the fully opened wheel", computed, retraction <= little_mm, "mm",
          kVerification));
    } else if (type == "B") {
      out.claims.push_back(qualitative_claim(
          "rodlength.status." + id, "stair " + id + " (B-type): the spokes are too short even fully opened",
          "on B1 \"the length of spokes is insufficient\" (unstable climb)", computed,
          r.status == RodStatus::BeyondMaxExtension, "mm", kSmoothness));
    } else if (type == "C") {
      out.claims.push_back(qualitative_claim(
          "rodlength.status." + id, "stair " + id + " (C-type) needs a shorter rod than fully opened",
          "C-type stairs need the optimal shrunk wheel (a shorter rod)", computed,
          r.status == RodStatus::Ok && retraction > little_mm, "mm", kVerification));
    }
    if (riser >= 135) {
      ++high_count;
      high_stairs[id] = retraction;
      high_all_little = high_all_little && retraction <= little_mm;
    }
  }
  if (high_count > 0) {
    out.claims.push_back(qualitative_claim(
        "rodlength.little_adjustment.paper_stairs",
        "paper stairs with riser >= 135 mm: the optimal rod is within 10% of the valid interval of full extension",
        "adjusting the wheel brings little on stairs of 135 mm or higher",
        {{"retraction_from_full_mm", high_stairs}, {"threshold_mm", little_mm}}, high_all_little, "mm",
        kVerification));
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
  out.claims.push_back(qualitative_claim(
      "rodlength.little_adjustment.type_ranges",
      "every A/B-type stair (riser 135-165 mm): the optimal rod is within 10% of the valid interval of full extension",
      "adjusting the wheel brings little on stairs of 135 mm or higher", scan, ab_n > 0 && ab_max <= little_mm, "mm",
      kVerification));
  return out;
}

}  // namespace wheelleg
