// Study "pro3_climb" (see climb_verdict_study.hpp).
#include "wheelleg/studies/climb_verdict_study.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <functional>
#include <vector>

#include "paper_sources.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"

namespace wheelleg {

namespace {

struct Range {
  double t0, t1, r0, r1, step;
  std::vector<std::pair<double, double>> stairs() const {
    std::vector<std::pair<double, double>> v;
    const auto nt = static_cast<int>(std::floor((t1 - t0) / step + 1e-9)), nr = static_cast<int>(std::floor((r1 - r0) / step + 1e-9));
    for (int i = 0; i <= nt; ++i)
      for (int j = 0; j <= nr; ++j) v.emplace_back(t0 + step * i, r0 + step * j);
    return v;
  }
};

Range parse_range(const io::JsonNode& n) {
  n.only_keys({"tread_mm", "riser_mm", "step_mm"});
  (void)n.at("tread_mm").numbers(2), (void)n.at("riser_mm").numbers(2);
  Range g{problem_stair_tread(n.at("tread_mm").at(0)), problem_stair_tread(n.at("tread_mm").at(1)),
          problem_stair_riser(n.at("riser_mm").at(0)), problem_stair_riser(n.at("riser_mm").at(1)),
          n.at("step_mm").number_in(0.1, 100)};
  if (!(g.t1 >= g.t0)) n.at("tread_mm").fail_expected("[lo, hi] with lo <= hi");
  if (!(g.r1 >= g.r0)) n.at("riser_mm").fail_expected("[lo, hi] with lo <= hi");
  if ((g.t1 - g.t0) / g.step * (g.r1 - g.r0) / g.step > 2e4) n.at("step_mm").fail_expected("a step giving at most 2e4 stairs");
  return g;
}
// "climbs_and_settles" = yes/no, with the numbers behind the verdict: where it stopped, or
// the steady state's periodicity residual against its bound (stair_climb.hpp).
Decision climb_decision(const ClimbResult& c) {
  std::string note;
  if (c.status != "ok")
    note = "cannot_climb at step " + std::to_string(c.where_step) + " of " + std::to_string(c.stair.steps) +
           " (hub x " + io::format_number(c.where_x_mm, 5) + " mm, jam " + c.jam + "): " + c.reason;
  else if (!c.steady)
    note = "no steady state: " + no_steady_state_reason(c);
  else if (c.orbit.analysed && c.orbit.decides)
    note = "periodic orbit " + io::format_number(c.orbit.fixed_point_mm, 4) + " mm from the nosing, multiplier " +
           io::format_number(c.orbit.multiplier, 4) + ", within " + io::format_number(kSteadyTolerance_mm) +
           " mm of it from step " + std::to_string(c.orbit.steps_to_settle);
  else
    note = "steady from step " + std::to_string(c.steady_from_step) + ", periodicity residual " +
           io::format_number(c.steady_residual_mm, 3) + " mm <= " + io::format_number(kSteadyTolerance_mm) + " mm";
  return flag_decision("climbs_and_settles", c.verdict() == "ok", note);
}

// The map's drift on a stair that does not settle, read on the wheel: how far the contact at
// the section moves along its spoke per step (positive: towards the tip).
nlohmann::json drift_details(const ClimbResult& c) {
  const ClimbOrbit& o = c.orbit;
  nlohmann::json j = {{"drift_mm", c.drift_mm}};
  if (!o.analysed) return j;
  j["map_drift_per_step_mm"] = o.drift_mm;
  j["map_fate"] = o.fate;
  if (std::isfinite(o.contact_along_spoke_mm) && std::isfinite(o.contact_along_spoke_next_mm)) {
    j["contact_along_spoke_mm"] = {o.contact_along_spoke_mm, o.contact_along_spoke_next_mm};
    j["contact_towards_tip_per_step_mm"] = o.contact_along_spoke_next_mm - o.contact_along_spoke_mm;
  }
  return j;
}
}  // namespace

// Sections "Moving Smoothness" and "Verification of Transformation Controlling Method": which
// stairs the robot climbs, fully opened or at T_Aim, and how smoothly (Delta-J of the body).
StudyOutput run_pro3_climb_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"stairs", "fully_opened", "t_aim", "unstable", "shrink", "shrink_ratio_min", "climbable_fraction_min",
               "ranges", "reading_step_mm"});
  // Every key first: the climbs below take minutes, a bad value must fail before them.
  const double frac_min = p.at("climbable_fraction_min").number_in(0.0, 1.0);
  const double rstep = p.at("reading_step_mm").number_in(0.5, 50);
  const double ratio_min = p.at("shrink_ratio_min").number_in(0.0, 100.0);
  const auto ranges = p.at("ranges");
  ranges.only_keys({"A", "B", "C"});
  std::map<std::string, Range> range_of;
  for (const auto& name : ranges.keys()) range_of[name] = parse_range(ranges.at(name));
  if (range_of.count("A")) {
    Range g = range_of.at("A");
    g.step = rstep;
    if ((g.t1 - g.t0) / g.step * (g.r1 - g.r0) / g.step > 2e4)
      p.at("reading_step_mm").fail_expected("a step giving at most 2e4 stairs over the A range");
  }
  const std::vector<ProblemStair> stair_list = parse_problem_stairs(p.at("stairs"));
  // The lists name stairs of /stairs.
  auto list = [&](const char* key) {
    std::vector<std::string> v;
    const auto n = p.at(key);
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string id = n.at(i).string();
      bool known = false;
      for (const auto& s : stair_list) known = known || s.id == id;
      if (!known) n.at(i).fail_expected("an id listed in /stairs");
      v.push_back(id);
    }
    return v;
  };
  const auto fully_opened_ids = list("fully_opened"), t_aim_ids = list("t_aim"), unstable_ids = list("unstable"),
             shrink_ids = list("shrink");
  const Robot robot = study_robot(ctx, "swhegpro3");
  const ClimbableStroke stroke = climbable_stroke(robot);
  const Pro3Interval iv = robot_pro3_interval(robot, ctx.problem_file + ": /robot");
  const SpanInverse inv(*robot.pro3, iv);
  const double W = robot.specs.hip_to_hip_mm;
  auto t_aim_x = [&](double L, double H) {
    RodStatus st;
    return std::clamp(inv.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm);
  };

  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["contact_model"] = "friction";
  out.result["friction_coefficient"] = robot.contact.friction_coefficient;
  out.result["wheelbase_for_pitch_mm"] = W;
  out.result["climbable_stroke_mm"] = {stroke.lo_mm, stroke.hi_mm};
  // The paper's stairs, fully opened and at T_Aim.
  std::map<std::string, std::pair<double, double>> stair_of;
  nlohmann::json rows = nlohmann::json::array();
  struct StairRun {
    ClimbResult open, aim;
    double x_aim = 0;
  };
  std::vector<std::string> ids;
  for (const ProblemStair& s : stair_list) {
    stair_of[s.id] = {s.tread_mm, s.riser_mm};
    ids.push_back(s.id);
  }
  const auto runs = parallel_map<StairRun>(ids.size(), [&](std::size_t i) {
    const auto [L, H] = stair_of.at(ids[i]);
    StairRun r;
    r.x_aim = t_aim_x(L, H);
    r.open = climb_at(robot, L, H, stroke.hi_mm);
    r.aim = climb_at(robot, L, H, r.x_aim);
    return r;
  });
  std::map<std::string, const StairRun*> run_of;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    run_of[ids[i]] = &runs[i];
    const auto [L, H] = stair_of.at(ids[i]);
    const PitchMetrics po = pitch_metrics(runs[i].open, W), pa = pitch_metrics(runs[i].aim, W);
    rows.push_back({{"id", ids[i]},
                    {"tread_mm", L},
                    {"riser_mm", H},
                    {"type", to_string(classify_stair({L, H}))},
                    {"fully_opened", {{"extension_mm", stroke.hi_mm},
                                      {"climb", climb_verdict_json(verdict_of(runs[i].open))},
                                      {"pitch", pitch_metrics_json(po)}}},
                    {"t_aim", {{"extension_mm", runs[i].x_aim},
                               {"climb", climb_verdict_json(verdict_of(runs[i].aim))},
                               {"pitch", pitch_metrics_json(pa)}}}});
  }
  out.result["stairs"] = rows;
  auto need = [&](const std::string& id) -> const StairRun& { return *run_of.at(id); };
  const auto& ref = paper_data("claims").at("swhegpro3_climbed_stairs");
  const std::string src = ref.at("source").get<std::string>();
  const std::string verdict_reason = "the friction climb model's verdict (paper-notes section 15): the hub reaches the "
                                     "landing and settles into a periodic gait";
  for (const auto& id : fully_opened_ids) {
    const StairRun& r = need(id);
    out.claims.push_back(boolean_claim("climb.fully_opened." + id, "the fully opened wheel climbs " + id + " and settles into a periodic gait",
                                       "the robot climbs " + id + " (field and simulation)", true, climb_decision(r.open),
                                       verdict_reason, src));
  }
  for (const auto& id : t_aim_ids) {
    const StairRun& r = need(id);
    out.claims.push_back(boolean_claim("climb.t_aim." + id,
                                       "at the paper's T_Aim extension (" + io::format_number(r.x_aim, 5) + " mm) the wheel climbs " + id,
                                       "the robot climbs " + id + " with the wheel shrunk to T_Aim (simulation)", true,
                                       climb_decision(r.aim), verdict_reason, paper_source::kVerification));
  }
  for (const auto& id : unstable_ids) {
    const StairRun& r = need(id);
    const nlohmann::json drift = drift_details(r.open);
    out.claims.push_back(boolean_claim("climb.unstable." + id, "the fully opened wheel does not settle into a periodic climb on " + id,
                                       "climbing " + id + " is not stable: the spokes are too short and miss a step", false,
                                       climb_decision(r.open), verdict_reason, paper_source::kSmoothness, drift));
    // The paper's mechanism, "the contact point goes closer and closer to the spoke's end", as
    // the step-to-step map states it: the contact's move along the spoke per step.
    const double towards = drift.value("contact_towards_tip_per_step_mm", std::nan(""));
    out.claims.push_back(bound_claim(
        "climb.unstable." + id + ".contact_drift",
        "the step-to-step map's drift on " + id + " fully opened, read on the wheel: the contact at the section moves "
        "towards the spoke's tip from one step to the next (" + io::format_number(std::fabs(r.open.orbit.drift_mm), 4) +
            " mm per step " + (r.open.orbit.drift_mm >= 0 ? "forward" : "back") + " along the treads)",
        "the contact point goes closer and closer to the spoke's end, until the spoke misses a step",
        Decision{"contact_towards_tip_per_step_mm", towards, Comparator::Above, 0, 0, "mm",
                 "map fate " + r.open.orbit.fate + "; " + no_steady_state_reason(r.open) + r.open.reason},
        "a drift towards the tip is the paper's mechanism; any positive move per step, nothing tuned",
        paper_source::kSmoothness, drift));
  }
  for (const auto& id : shrink_ids) {
    const StairRun& r = need(id);
    const PitchMetrics po = pitch_metrics(r.open, W), pa = pitch_metrics(r.aim, W);
    const bool both = po.available && pa.available && pa.delta_J_deg > 0;
    const double ratio = both ? po.delta_J_deg / pa.delta_J_deg : std::nan("");
    nlohmann::json details = {{"fully_opened", r.open.verdict()}, {"t_aim", r.aim.verdict()}};
    if (both) {
      details["delta_J_fully_opened_deg"] = po.delta_J_deg;
      details["delta_J_t_aim_deg"] = pa.delta_J_deg;
    }
    out.claims.push_back(bound_claim(
        "climb.shrink." + id,
        "Delta-J of the body pitch (kinematic, wheelbase " + std::to_string(static_cast<int>(W)) +
            " mm) fully opened over that at T_Aim, at least " + io::format_number(ratio_min),
        "the optimal shrink wheel improves smoothness by more than 300 %",
        Decision{"delta_J_ratio_fully_opened_to_t_aim", ratio, Comparator::AtLeast, ratio_min, 0, "",
                 both ? "Delta-J " + io::format_number(po.delta_J_deg, 4) + " deg fully opened, " +
                            io::format_number(pa.delta_J_deg, 4) + " deg at T_Aim"
                      : "needs both climbs (fully opened: " + r.open.verdict() + ", T_Aim: " + r.aim.verdict() + ")"},
        "shrink_ratio_min of the problem file: '>300 %' read as a ratio of 3 (the paper's own C1 numbers give 2.87)",
        paper_source::kVerification, details));
  }
  // Fractions of the stair ranges that climb: the quadtree verdict map of climb_table.hpp
  // (exact climbs on a lattice and wherever the verdict changes, checked on a sample).
  nlohmann::json fr = nlohmann::json::object();
  // Every stair of the grid is climbed (verdict only), on both cores: climbs[i] says whether
  // stair i of g.stairs() climbs; the fraction counts them.
  auto climb_map = [&](const Range& g, const std::function<bool(std::size_t, double, double)>& climbs) {
    const auto st = g.stairs();
    return parallel_map<char>(st.size(), [&](std::size_t i) { return static_cast<char>(climbs(i, st[i].first, st[i].second)); });
  };
  auto fraction_of = [](const std::vector<char>& ok, nlohmann::json& info) {
    std::size_t n = 0;
    for (char c : ok) n += c ? 1 : 0;
    info = {{"stairs", ok.size()}, {"climbing", n}};
    return ok.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(ok.size());
  };
  auto map_fraction = [&](const Range& g, const std::function<bool(double, double)>& climbs, nlohmann::json& info) {
    return fraction_of(climb_map(g, [&](std::size_t, double L, double H) { return climbs(L, H); }), info);
  };
  // clearance / pitch: a stair counts when one of the objective's seed extensions climbs
  // (choose_extension returns "no_climbing_extension" otherwise).
  auto some_seed_climbs = [&](double L, double H) {
    for (int i = 0; i < kPlanStarts; ++i) {
      const double x = stroke.lo_mm + (stroke.hi_mm - stroke.lo_mm) * (i + 0.5) / kPlanStarts;
      if (climb_at(robot, L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).verdict() == "ok") return true;
    }
    return false;
  };
  auto open_climbs = [&](double L, double H) { return climb_at(robot, L, H, stroke.hi_mm, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).verdict() == "ok"; };
  auto aim_climbs = [&](double L, double H) { return climb_at(robot, L, H, t_aim_x(L, H), ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).verdict() == "ok"; };
  double a_fraction = 0;
  for (const char* name : {"A", "B", "C"}) {
    if (!range_of.count(name)) continue;
    const Range g = range_of.at(name);
    nlohmann::json fj = {{"tread_mm", {g.t0, g.t1}}, {"riser_mm", {g.r0, g.r1}}, {"step_mm", g.step}};
    nlohmann::json info;
    const auto open = climb_map(g, [&](std::size_t, double L, double H) { return open_climbs(L, H); });
    fj["fully_opened"] = fraction_of(open, info);
    fj["fully_opened_map"] = info;
    if (std::string(name) == "A") {
      a_fraction = fj["fully_opened"].get<double>();
    } else {
      const auto aim = climb_map(g, [&](std::size_t, double L, double H) { return aim_climbs(L, H); });
      fj["t_aim"] = fraction_of(aim, info);
      fj["t_aim_map"] = info;
      // The two maps above are reused: only stairs that neither climbs try the seeds.
      const double any = fraction_of(
          climb_map(g, [&](std::size_t i, double L, double H) { return open[i] || aim[i] || some_seed_climbs(L, H); }), info);
      fj["clearance"] = any;
      fj["pitch"] = any;
      fj["clearance_pitch_map"] = info;
      fj["note"] = "clearance and pitch: stairs on which some extension among the objective's seeds (or full, or T_Aim) climbs";
    }
    fr[name] = fj;
  }
  out.result["climbable_fraction"] = fr;
  out.claims.push_back(bound_claim(
      "climb.fraction.A.fully_opened",
      "the fully opened wheel climbs at least " + std::to_string(static_cast<int>(frac_min * 100)) +
          " % of the A range (1 mm grid) and settles",
      "A-type stairs, the most common, are climbed with outstanding performance",
      Decision{"climbing_fraction_of_A_range", a_fraction, Comparator::AtLeast, frac_min, 0, "", ""},
      "climbable_fraction_min of the problem file: 'outstanding' read as nearly every A stair", paper_source::kSmoothness));
  // The A range under every spoke reading of the robot file.
  if (range_of.count("A") && robot.pro3) {
    Range g = range_of.at("A");
    g.step = rstep;
    nlohmann::json rj = nlohmann::json::array();
    for (const auto& [name, off] : robot.pro3->spoke_readings) {
      Robot rr = robot;
      rr.pro3->spoke_reading = name;
      rr.pro3->spoke_offset_mm = off;
      nlohmann::json info;
      const double f = map_fraction(
          g, [&](double L, double H) { return climb_at(rr, L, H, stroke.hi_mm, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).verdict() == "ok"; }, info);
      const Pro3Wheel w = make_pro3_wheel(*rr.pro3, stroke.hi_mm);
      rj.push_back({{"reading", name}, {"spoke_offset_mm", off}, {"tip_radius_mm", w.tip_radius_mm},
                    {"A_fully_opened_fraction", f}, {"step_mm", rstep}, {"map", info}});
    }
    out.result["spoke_readings"] = rj;
  }
  return out;
}

}  // namespace wheelleg
