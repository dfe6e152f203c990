#include "wheelleg/studies/sim_studies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wheelleg/errors.hpp"
#include "wheelleg/sim/simulate.hpp"

namespace wheelleg {

namespace {

struct SimPoint {
  nlohmann::json summary;          ///< simulation_summary_json
  std::string status;
  double delta_J_bar_deg = NAN;    ///< NaN without a whole cycle on the flight
  double D_bar_deg = NAN;
  double delta_J_sem_deg = NAN;    ///< standard error of the per-cycle gaps
};

SimPoint run_point(const Robot& robot, const sim::SimRequest& req) {
  const sim::SimResult r = sim::simulate(robot, req);
  SimPoint p;
  p.summary = sim::simulation_summary_json(robot, r);
  p.status = r.status;
  const auto& s = p.summary["smoothness"];
  if (s.is_object() && !s["cycles"]["delta_J_bar_deg"].is_null()) {
    p.delta_J_bar_deg = s["cycles"]["delta_J_bar_deg"].get<double>();
    p.D_bar_deg = s["deviation"]["D_bar_deg"].get<double>();
  }
  return p;
}

nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// A compact row for the report: the full summaries stay in "runs".
nlohmann::json row(const SimPoint& p) {
  return {{"status", p.status},
          {"steps_climbed", p.summary["steps_climbed"]},
          {"time_s", p.summary["time_s"]},
          {"D_bar_deg", num_or_null(p.D_bar_deg)},
          {"delta_J_bar_deg", num_or_null(p.delta_J_bar_deg)},
          {"J_mean_deg", p.summary["smoothness"].is_object() ? p.summary["smoothness"]["J"]["mean_deg"] : nlohmann::json(nullptr)},
          {"cycles", p.summary["smoothness"].is_object() ? p.summary["smoothness"]["cycles"]["count"] : nlohmann::json(0)}};
}

}  // namespace

// Paper, "Wheelbase Identification" (Webots J for 460/510/560 mm), "Moving Smoothness"
// (A1/A2 simulated D_bar and DeltaJ_bar), "Parameters of the Wheels" (B1): redone in MuJoCo.
StudyOutput run_sim_stairs_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"steps", "duration_s", "speed_rad_s", "wheelbase", "stairs", "tolerance", "unstable_stair"});
  const Robot robot = study_robot(ctx, "swhegpro3");
  sim::SimRequest base;
  base.stair.steps = p.at("steps").integer_in(1, sim::kMaxStairSteps);
  base.duration_s = p.at("duration_s").number_in(1.0, sim::kMaxDuration_s);
  if (p.has("speed_rad_s")) base.speed_rad_s = p.at("speed_rad_s").positive();
  const auto tol = p.at("tolerance");
  tol.only_keys({"D_bar_deg", "delta_J_bar_deg", "reason"});
  const double tol_D = tol.at("D_bar_deg").positive(), tol_gap = tol.at("delta_J_bar_deg").positive();
  const std::string tol_reason = tol.at("reason").string();

  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["mujoco_version"] = sim::mujoco_version_string();
  out.result["steps"] = base.stair.steps;
  out.result["tolerance"] = {{"D_bar_deg", tol_D}, {"delta_J_bar_deg", tol_gap}, {"reason", tol_reason}};

  // ---- wheelbase comparison on one stair
  const auto wb = p.at("wheelbase");
  wb.only_keys({"tread_mm", "riser_mm", "compare_mm", "sweep_mm", "paper_best_mm"});
  sim::SimRequest wreq = base;
  wreq.stair.tread_mm = wb.at("tread_mm").positive();
  wreq.stair.riser_mm = wb.at("riser_mm").positive();
  const double paper_best = wb.at("paper_best_mm").positive();
  std::vector<double> wheelbases;
  for (const char* key : {"compare_mm", "sweep_mm"}) {
    if (!wb.has(key)) continue;
    const auto list = wb.at(key);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const double w = list.at(i).positive();
      bool seen = false;
      for (double v : wheelbases) seen = seen || v == w;
      if (!seen) wheelbases.push_back(w);
    }
  }
  std::sort(wheelbases.begin(), wheelbases.end());
  nlohmann::json curve = nlohmann::json::array();
  std::vector<SimPoint> wpoints;
  for (double w : wheelbases) {
    sim::SimRequest q = wreq;
    q.wheelbase_mm = w;
    wpoints.push_back(run_point(robot, q));
    nlohmann::json r = row(wpoints.back());
    r["wheelbase_mm"] = w;
    curve.push_back(r);
  }
  out.result["wheelbase"] = {{"tread_mm", wreq.stair.tread_mm}, {"riser_mm", wreq.stair.riser_mm},
                             {"metric", "delta_J_bar_deg (mean per-cycle J range while every hub is on the flight)"},
                             {"curve", curve}};
  auto gap_at = [&](double w) -> double {
    for (std::size_t i = 0; i < wheelbases.size(); ++i)
      if (wheelbases[i] == w) return wpoints[i].status == "climbed" ? wpoints[i].delta_J_bar_deg : NAN;
    return NAN;
  };
  const double g_best = gap_at(paper_best);
  const auto cmp = wb.at("compare_mm");
  for (std::size_t i = 0; i < cmp.size(); ++i) {
    const double w = cmp.at(i).positive();
    if (w == paper_best) continue;
    const double g = gap_at(w);
    const std::string id = "sim.wheelbase." + std::to_string(static_cast<int>(std::lround(w)));
    out.claims.push_back(bound_claim(
        id, "MuJoCo climb of " + std::to_string(static_cast<int>(wreq.stair.tread_mm)) + " x " +
                std::to_string(static_cast<int>(wreq.stair.riser_mm)) + " mm: DeltaJ_bar at this wheelbase exceeds the one at " +
                std::to_string(static_cast<int>(paper_best)) + " mm (both climbs must succeed)",
        "a " + std::to_string(static_cast<int>(w)) + " mm wheelbase is less stable than 510 mm",
        Decision{"delta_J_bar_deg", std::isfinite(g_best) ? g : NAN, Comparator::Above, g_best, 0, "deg", ""},
        "the paper ranks the wheelbases without a margin", "section 'Wheelbase Identification'"));
  }
  double best_w = NAN, best_g = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < wheelbases.size(); ++i) {
    const double g = gap_at(wheelbases[i]);
    if (std::isfinite(g) && g < best_g) best_g = g, best_w = wheelbases[i];
  }
  out.claims.push_back(bound_claim(
      "sim.wheelbase.most_stable", "wheelbase with the lowest simulated DeltaJ_bar over the compared and swept wheelbases",
      "510 mm is the most stable wheelbase",
      Decision{"most_stable_wheelbase_mm", best_w, Comparator::Equals, paper_best, 0, "mm", ""},
      "one of the swept wheelbases, compared exactly", "section 'Wheelbase Identification'",
      {{"delta_J_bar_deg", num_or_null(best_g)}}));

  // ---- stairs: fully opened D_bar and DeltaJ_bar against the paper's simulated values
  const auto& cases = paper_data("claims").at("deviation_and_gap_deg");
  const auto stairs = p.at("stairs");
  nlohmann::json srows = nlohmann::json::array();
  std::vector<std::pair<std::string, SimPoint>> spoints;
  for (std::size_t i = 0; i < stairs.size(); ++i) {
    const auto e = stairs.at(i);
    e.only_keys({"id", "tread_mm", "riser_mm", "paper_case"});
    sim::SimRequest q = base;
    q.stair.tread_mm = e.at("tread_mm").positive();
    q.stair.riser_mm = e.at("riser_mm").positive();
    const std::string id = e.at("id").string();
    spoints.emplace_back(id, run_point(robot, q));
    const SimPoint& pt = spoints.back().second;
    nlohmann::json r = row(pt);
    r["id"] = id;
    r["tread_mm"] = q.stair.tread_mm;
    r["riser_mm"] = q.stair.riser_mm;
    srows.push_back(r);
    if (!e.has("paper_case")) continue;
    const std::string pc = e.at("paper_case").string();
    const nlohmann::json* ref = nullptr;
    for (const auto& c : cases.at("cases"))
      if (c.at("id") == pc) ref = &c;
    if (!ref) e.at("paper_case").fail_expected("a case id of data/paper/claims.json deviation_and_gap_deg");
    const std::string src = cases.at("source").get<std::string>() + " (" + pc + ")";
    const bool ok = pt.status == "climbed";
    Claim d = numeric_claim("sim.stair." + id + ".D_bar", "MuJoCo, fully opened: D_bar on " + id + " (the climb must succeed)",
                            ref->at("D_bar_deg").get<double>(), ok ? pt.D_bar_deg : NAN, tol_D, "deg", tol_reason, src);
    Claim g = numeric_claim("sim.stair." + id + ".delta_J_bar", "MuJoCo, fully opened: DeltaJ_bar on " + id + " (the climb must succeed)",
                            ref->at("delta_J_bar_deg").get<double>(), ok ? pt.delta_J_bar_deg : NAN, tol_gap, "deg", tol_reason, src);
    d.pass = d.pass && ok && std::isfinite(pt.D_bar_deg);
    g.pass = g.pass && ok && std::isfinite(pt.delta_J_bar_deg);
    if (!std::isfinite(pt.D_bar_deg)) d.computed_value = nullptr;
    if (!std::isfinite(pt.delta_J_bar_deg)) g.computed_value = nullptr;
    out.claims.push_back(d);
    out.claims.push_back(g);
  }
  out.result["stairs"] = srows;

  // ---- the stair the paper finds unstable (spokes too short)
  if (p.has("unstable_stair")) {
    const std::string uid = p.at("unstable_stair").string();
    const SimPoint* u = nullptr;
    double worst_other = -INFINITY;
    for (const auto& [id, pt] : spoints) {
      if (id == uid) u = &pt;
      else if (std::isfinite(pt.delta_J_bar_deg)) worst_other = std::max(worst_other, pt.delta_J_bar_deg);
    }
    if (!u) p.at("unstable_stair").fail_expected("the id of one of \"stairs\"");
    // Unstable: it does not climb the flight, or it shakes more than every other stair.
    const bool unstable = u->status != "climbed" || (std::isfinite(u->delta_J_bar_deg) && u->delta_J_bar_deg > worst_other);
    out.claims.push_back(boolean_claim(
        "sim.stair." + uid + ".unstable",
        "MuJoCo, fully opened: " + uid + " does not climb the flight, or its DeltaJ_bar exceeds every other simulated stair's",
        "B1 is unstable: the spokes are too short", true,
        flag_decision("unstable", unstable,
                      "status " + u->status + ", DeltaJ_bar " + (std::isfinite(u->delta_J_bar_deg) ? std::to_string(u->delta_J_bar_deg) : "none") +
                          " deg against at most " + std::to_string(worst_other) + " deg on the other stairs"),
        "no margin: the paper gives none", "section 'Parameters of the Wheels'",
        {{"status", u->status}, {"steps_climbed", u->summary["steps_climbed"]}}));
  }
  // Full summaries (settings, torques, slip) of every run, for the record.
  nlohmann::json runs = nlohmann::json::object();
  for (std::size_t i = 0; i < wheelbases.size(); ++i)
    runs["wheelbase_" + std::to_string(static_cast<int>(std::lround(wheelbases[i])))] = wpoints[i].summary;
  for (const auto& [id, pt] : spoints) runs["stair_" + id] = pt.summary;
  out.result["runs"] = runs;
  return out;
}

}  // namespace wheelleg
