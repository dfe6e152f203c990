#include "wheelleg/studies/sim_studies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/sim/hub_path.hpp"
#include "wheelleg/sim/mjcf_export.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

struct SimPoint {
  nlohmann::json summary;          ///< simulation_summary_json
  std::string status;
  double delta_J_bar_deg = NAN;    ///< NaN without a whole cycle on the flight
  double D_bar_deg = NAN;
  std::vector<std::vector<planar::Vec2>> window_hubs;  ///< per wheel, over the smoothness window,
                                                       ///< kinematic frame (x from the first riser)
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
  if (!r.layout.riser_x_mm.empty())
    for (const auto& path : r.hub_path_mm) {
      std::vector<planar::Vec2> w;
      for (std::size_t i = r.window_from; i < r.window_to; ++i) w.push_back({path[i].x - r.layout.riser_x_mm.front(), path[i].y});
      p.window_hubs.push_back(std::move(w));
    }
  return p;
}

/// One simulation, canonical: every optional setting filled in, so equal runs share one key.
struct SimJob {
  double tread_mm, riser_mm, extension_mm, wheelbase_mm;
  bool operator<(const SimJob& o) const {
    return std::tie(tread_mm, riser_mm, extension_mm, wheelbase_mm) < std::tie(o.tread_mm, o.riser_mm, o.extension_mm, o.wheelbase_mm);
  }
};

/// The runs of the study, each listed once (equal jobs share an index).
class SimBatch {
 public:
  std::size_t add(const SimJob& j) {
    auto it = index_.find(j);
    if (it != index_.end()) return it->second;
    jobs_.push_back(j);
    points_.emplace_back();
    return index_[j] = jobs_.size() - 1;
  }
  /// Jobs not simulated yet.
  std::vector<std::size_t> pending() const {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < jobs_.size(); ++i)
      if (!points_[i]) v.push_back(i);
    return v;
  }
  SimPoint simulate(std::size_t i, const Robot& robot, sim::SimRequest q) const {
    q.stair.tread_mm = jobs_[i].tread_mm;
    q.stair.riser_mm = jobs_[i].riser_mm;
    q.extension_mm = jobs_[i].extension_mm;
    q.wheelbase_mm = jobs_[i].wheelbase_mm;
    return run_point(robot, q);
  }
  void set(std::size_t i, SimPoint p) { points_[i] = std::move(p); }
  const SimPoint& at(std::size_t i) const { return points_.at(i).value(); }
  std::size_t size() const { return jobs_.size(); }

 private:
  std::vector<SimJob> jobs_;
  std::map<SimJob, std::size_t> index_;
  std::vector<std::optional<SimPoint>> points_;
};

RodObjective objective_of(const io::JsonNode& n) {
  const std::string text = n.string();
  for (RodObjective o : {RodObjective::TAim, RodObjective::Clearance, RodObjective::Pitch})
    if (to_string(o) == text) return o;
  n.fail_expected("a rod-length objective: t-aim, clearance or pitch");
}

/// The kinematic climb of a stair beside the dynamic one (models/stair_climb.hpp, friction).
struct KinematicClimb {
  std::string verdict, reason, jam;
  int where_step = 0;
  double drift_mm = 0;
  std::optional<sim::PeriodicPath> steady;  ///< one steady cycle, when the climb settles
};

/// Output step of the steady cycle handed to the path comparison, rad (0.5 deg).
constexpr double kCycleStep_rad = 0.5 * kPi / 180.0;

KinematicClimb kinematic_climb(const Robot& robot, double tread_mm, double riser_mm, double extension_mm) {
  const ClimbResult c = climb_at(robot, tread_mm, riser_mm, extension_mm);
  KinematicClimb k;
  k.verdict = c.verdict();
  k.reason = c.reason;
  k.jam = c.jam;
  k.where_step = c.where_step;
  k.drift_mm = c.drift_mm;
  if (c.steady) {
    const int spokes = robot.pro3 ? robot.pro3->spoke_count : 3;
    const double pitch = 2 * kPi / spokes;
    const int n = static_cast<int>(std::lround(pitch / kCycleStep_rad));
    sim::PeriodicPath ref;
    ref.period = {tread_mm, riser_mm};
    for (int i = 0; i <= n; ++i) ref.cycle.push_back(c.steady_hub(c.steady_cycle_start_rad() + pitch * i / n));
    k.steady = ref;
  }
  return k;
}


/// A compact row for the report: the full summaries stay in "runs".
nlohmann::json row(const SimPoint& p) {
  return {{"status", p.status},
          {"steps_climbed", p.summary["steps_climbed"]},
          {"time_s", p.summary["time_s"]},
          {"D_bar_deg", io::number_or_null(p.D_bar_deg)},
          {"delta_J_bar_deg", io::number_or_null(p.delta_J_bar_deg)},
          {"J_mean_deg", p.summary["smoothness"].is_object() ? p.summary["smoothness"]["J"]["mean_deg"] : nlohmann::json(nullptr)},
          {"cycles", p.summary["smoothness"].is_object() ? p.summary["smoothness"]["cycles"]["count"] : nlohmann::json(0)}};
}

// ---- the problem file, read in full before any work (run_sim_stairs_study's first step)

/// A stair of the problem's "stairs" list, simulated fully opened at the robot's wheelbase.
struct SimStair {
  std::string id, paper_case;
  double L = 0, H = 0;
  std::size_t job = 0;
  const nlohmann::json* paper_ref = nullptr;  ///< the paper's case (data/paper/claims.json), when named
};

/// Shrink (C1, C2): one rod-length objective's extension (kinematic choice) on one stair.
struct ShrinkCase {
  const SimStair* stair = nullptr;
  RodObjective objective = RodObjective::TAim;
};

/// Kinematics against dynamics: one stair, fully opened.
struct Compare {
  std::string id;
  double L = 0, H = 0;
  std::size_t job = 0;
};

/// The stable / unstable lists (the paper's qualitative outcomes), each of "stairs"; the
/// T_Aim ones among the shrink's t-aim cases.
struct StabilityList {
  std::vector<const SimStair*> stable_open, unstable_open, stable_aim;
  double max_gap_deg = 0;
  bool given = false;
};

/// Everything the problem file asks for, and every run it needs listed once in `batch`.
/// Not copyable: the shrink and stability lists point into `stairs`.
struct SimStairsPlan {
  explicit SimStairsPlan(Robot r) : robot(std::move(r)) {}
  SimStairsPlan(const SimStairsPlan&) = delete;
  SimStairsPlan& operator=(const SimStairsPlan&) = delete;

  const SimStair& stair_named(const std::string& id, const io::JsonNode& where) const {
    for (const auto& st : stairs)
      if (st.id == id) return st;
    where.fail_expected("the id of one of \"stairs\"");
  }

  const Robot robot;
  double open_mm = 0, robot_wb = 0;
  sim::SimRequest base;
  int steps = 0;
  double tol_D = 0, tol_gap = 0;
  std::string tol_reason;
  // wheelbase comparison on one stair
  double wb_L = 0, wb_H = 0, paper_best = 0, min_wheelbase = 0;
  std::vector<double> wheelbases, compare_wheelbases;
  nlohmann::json unreachable = nlohmann::json::array();
  std::vector<std::size_t> wjob;
  // the stairs and what is asked of them
  const nlohmann::json* cases = nullptr;  ///< data/paper/claims.json deviation_and_gap_deg
  std::vector<SimStair> stairs;
  std::vector<ShrinkCase> shrink;
  double ratio_min = 0;
  std::vector<Compare> compare;
  const SimStair* unstable_stair = nullptr;
  StabilityList stab;
  SimBatch batch;
};

/// steps, duration_s, speed_rad_s and tolerance.
void read_settings(SimStairsPlan& plan, const io::JsonNode& p) {
  const Robot& robot = plan.robot;
  plan.base.stair.steps = p.at("steps").integer_in(1, sim::kMaxStairSteps);
  plan.base.duration_s = p.at("duration_s").number_in(1.0, sim::kMaxDuration_s);
  if (p.has("speed_rad_s")) {
    plan.base.speed_rad_s = p.at("speed_rad_s").positive();
    if (*plan.base.speed_rad_s < sim::min_wheel_speed_rad_s(robot))
      p.at("speed_rad_s").fail_expected("a wheel speed of at least " + io::format_number(sim::min_wheel_speed_rad_s(robot), 4) +
                                        " rad/s (slower cannot be told from a stall; sim/simulate.hpp)");
  }
  plan.steps = plan.base.stair.steps;
  const auto tol = p.at("tolerance");
  tol.only_keys({"D_bar_deg", "delta_J_bar_deg", "reason"});
  plan.tol_D = tol.at("D_bar_deg").positive();
  plan.tol_gap = tol.at("delta_J_bar_deg").positive();
  plan.tol_reason = tol.at("reason").string();
}

/// "wheelbase": the compared and swept wheelbases on one stair, the overlapping ones set aside.
void read_wheelbases(SimStairsPlan& plan, const io::JsonNode& p) {
  const auto wb = p.at("wheelbase");
  wb.only_keys({"tread_mm", "riser_mm", "compare_mm", "sweep_mm", "paper_best_mm"});
  plan.wb_L = problem_stair_tread(wb.at("tread_mm"));
  plan.wb_H = problem_stair_riser(wb.at("riser_mm"));
  plan.paper_best = wb.at("paper_best_mm").positive();
  std::vector<double>& wheelbases = plan.wheelbases;
  for (const char* key : {"compare_mm", "sweep_mm"}) {
    if (!wb.has(key)) continue;
    const auto list = wb.at(key);
    if (list.size() > 100) list.fail_expected("at most 100 wheelbases");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const double w = list.at(i).number_in(1.0, kMaxLength_mm);
      if (std::find(wheelbases.begin(), wheelbases.end(), w) == wheelbases.end()) wheelbases.push_back(w);
    }
  }
  std::sort(wheelbases.begin(), wheelbases.end());
  // Wheelbases at which the fully opened wheels would overlap are not simulated: they are
  // listed as unreachable (the pivoted wheel reaches further than the chain reading's).
  const double min_wheelbase = 2 * sim::pro3_spoke_chain(plan.robot, plan.open_mm).max_radius_mm;
  plan.min_wheelbase = min_wheelbase;
  for (double w : wheelbases)
    if (w < min_wheelbase) plan.unreachable.push_back(w);
  wheelbases.erase(std::remove_if(wheelbases.begin(), wheelbases.end(), [&](double w) { return w < min_wheelbase; }),
                   wheelbases.end());
  for (std::size_t i = 0; i < wb.at("compare_mm").size(); ++i) plan.compare_wheelbases.push_back(wb.at("compare_mm").at(i).number());
  for (double w : wheelbases) plan.wjob.push_back(plan.batch.add({plan.wb_L, plan.wb_H, plan.open_mm, w}));
}

/// "stairs": ids unique, paper cases found in data/paper/claims.json.
void read_stairs(SimStairsPlan& plan, const io::JsonNode& p) {
  plan.cases = &paper_data("claims").at("deviation_and_gap_deg");
  const auto sl = p.at("stairs");
  if (sl.size() > 50) sl.fail_expected("at most 50 stairs");
  for (std::size_t i = 0; i < sl.size(); ++i) {
    const auto e = sl.at(i);
    e.only_keys({"id", "tread_mm", "riser_mm", "paper_case"});
    SimStair st{e.at("id").string(), e.has("paper_case") ? e.at("paper_case").string() : "",
                problem_stair_tread(e.at("tread_mm")), problem_stair_riser(e.at("riser_mm")), 0, nullptr};
    for (const auto& o : plan.stairs)
      if (o.id == st.id) e.at("id").fail_expected("an id no other stair of the list has");
    if (!st.paper_case.empty()) {
      for (const auto& c : plan.cases->at("cases"))
        if (c.at("id") == st.paper_case) st.paper_ref = &c;
      if (!st.paper_ref) e.at("paper_case").fail_expected("a case id of data/paper/claims.json deviation_and_gap_deg");
    }
    st.job = plan.batch.add({st.L, st.H, plan.open_mm, plan.robot_wb});
    plan.stairs.push_back(st);
  }
}

/// "shrink": stair-objective pairs and the ratio the shrink must reach.
void read_shrink(SimStairsPlan& plan, const io::JsonNode& p) {
  if (!p.has("shrink")) return;
  const auto sh = p.at("shrink");
  sh.only_keys({"stairs", "objectives", "ratio_min"});
  plan.ratio_min = sh.at("ratio_min").number_in(1.0, 100.0);
  const auto ss = sh.at("stairs"), os = sh.at("objectives");
  if (ss.size() * os.size() > 20) sh.fail_expected("at most 20 stair-objective pairs");
  for (std::size_t i = 0; i < ss.size(); ++i)
    for (std::size_t j = 0; j < os.size(); ++j)
      plan.shrink.push_back({&plan.stair_named(ss.at(i).string(), ss.at(i)), objective_of(os.at(j))});
}

/// "kinematics": the paper's stairs and a small grid, fully opened.
void read_kinematics(SimStairsPlan& plan, const io::JsonNode& p) {
  if (!p.has("kinematics")) return;
  const auto km = p.at("kinematics");
  km.only_keys({"grid"});
  for (const auto& st : plan.stairs) plan.compare.push_back({st.id, st.L, st.H, st.job});
  const auto g = km.at("grid");
  g.only_keys({"tread_mm", "riser_mm"});
  const auto ts = g.at("tread_mm"), rs = g.at("riser_mm");
  if (ts.size() * rs.size() > 36) g.fail_expected("at most 36 grid stairs");
  for (std::size_t i = 0; i < ts.size(); ++i)
    for (std::size_t j = 0; j < rs.size(); ++j) {
      const double L = problem_stair_tread(ts.at(i)), H = problem_stair_riser(rs.at(j));
      bool listed = false;
      for (const auto& c : plan.compare) listed = listed || (c.L == L && c.H == H);
      if (!listed)
        plan.compare.push_back(
            {io::format_number(L) + "x" + io::format_number(H), L, H, plan.batch.add({L, H, plan.open_mm, plan.robot_wb})});
    }
}

/// "unstable_stair" and "stability".
void read_stability(SimStairsPlan& plan, const io::JsonNode& p) {
  // The stair the paper finds unstable, one of "stairs".
  if (p.has("unstable_stair")) plan.unstable_stair = &plan.stair_named(p.at("unstable_stair").string(), p.at("unstable_stair"));
  if (!p.has("stability")) return;
  StabilityList& stab = plan.stab;
  const auto sb = p.at("stability");
  sb.only_keys({"stable_fully_opened", "unstable_fully_opened", "stable_t_aim", "delta_J_bar_max_deg"});
  stab.given = true;
  stab.max_gap_deg = sb.at("delta_J_bar_max_deg").number_in(0.0, 90.0);
  auto read = [&](const char* key, std::vector<const SimStair*>& v, bool t_aim) {
    if (!sb.has(key)) return;
    const auto ids = sb.at(key);
    if (ids.size() > 50) ids.fail_expected("at most 50 stairs");
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const SimStair& st = plan.stair_named(ids.at(i).string(), ids.at(i));
      bool listed = !t_aim;
      for (const auto& sh : plan.shrink) listed = listed || (sh.stair == &st && sh.objective == RodObjective::TAim);
      if (!listed) ids.at(i).fail_expected("a stair of shrink/stairs with the t-aim objective");
      v.push_back(&st);
    }
  };
  read("stable_fully_opened", stab.stable_open, false);
  read("unstable_fully_opened", stab.unstable_open, false);
  read("stable_t_aim", stab.stable_aim, true);
}

// ---- the work (run_sim_stairs_study's second step)

/// What the runs produce besides the batch's simulations.
struct SimStairsRuns {
  std::vector<ExtensionChoice> choices;                 ///< per shrink case
  std::vector<KinematicClimb> kin;                      ///< per compared stair
  std::vector<std::optional<std::size_t>> shrink_job;   ///< per shrink case, none without a climbing extension
};

/// Phase 1 (both cores, each task taken when a core is free): the objectives' extensions (the
/// slowest tasks, first), every simulation listed so far, the comparison climbs. Phase 2: the
/// simulations at the objectives' extensions (fully opened ones are reused).
SimStairsRuns run_sim_stairs(SimStairsPlan& plan) {
  struct Task {
    std::optional<ExtensionChoice> choice;
    std::optional<SimPoint> sim;
    std::optional<KinematicClimb> kin;
  };
  const Robot& robot = plan.robot;
  SimBatch& batch = plan.batch;
  const auto& shrink = plan.shrink;
  const auto& compare = plan.compare;
  const std::vector<std::size_t> sims1 = batch.pending();
  const std::size_t n_choice = shrink.size(), n_sim = sims1.size();
  auto tasks = parallel_map<Task>(n_choice + n_sim + compare.size(), [&](std::size_t t) {
    Task r;
    if (t < n_choice) r.choice = choose_extension(robot, shrink[t].stair->L, shrink[t].stair->H, shrink[t].objective);
    else if (t < n_choice + n_sim) r.sim = batch.simulate(sims1[t - n_choice], robot, plan.base);
    else r.kin = kinematic_climb(robot, compare[t - n_choice - n_sim].L, compare[t - n_choice - n_sim].H, plan.open_mm);
    return r;
  });
  SimStairsRuns runs;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (t < n_choice) runs.choices.push_back(std::move(*tasks[t].choice));
    else if (t < n_choice + n_sim) batch.set(sims1[t - n_choice], std::move(*tasks[t].sim));
    else runs.kin.push_back(std::move(*tasks[t].kin));
  }
  runs.shrink_job.resize(shrink.size());
  for (std::size_t i = 0; i < shrink.size(); ++i)
    if (runs.choices[i].status != "no_climbing_extension")
      runs.shrink_job[i] = batch.add({shrink[i].stair->L, shrink[i].stair->H, runs.choices[i].extension_mm, plan.robot_wb});
  const std::vector<std::size_t> sims2 = batch.pending();
  auto points2 = parallel_map<SimPoint>(sims2.size(), [&](std::size_t i) { return batch.simulate(sims2[i], robot, plan.base); });
  for (std::size_t i = 0; i < sims2.size(); ++i) batch.set(sims2[i], std::move(points2[i]));
  return runs;
}

// ---- the results and claims (run_sim_stairs_study's third step, one function per section)

/// Wheelbase comparison on one stair: the curve, each compared wheelbase against the paper's
/// best, and the most stable one.
void report_wheelbases(const SimStairsPlan& plan, StudyOutput& out) {
  const auto& wheelbases = plan.wheelbases;
  const SimBatch& batch = plan.batch;
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t i = 0; i < wheelbases.size(); ++i) {
    nlohmann::json r = row(batch.at(plan.wjob[i]));
    r["wheelbase_mm"] = wheelbases[i];
    curve.push_back(r);
  }
  out.result["wheelbase"] = {{"tread_mm", plan.wb_L}, {"riser_mm", plan.wb_H},
                             {"metric", "delta_J_bar_deg (mean per-cycle J range while every hub is on the flight)"},
                             {"curve", curve},
                             {"min_wheelbase_mm", plan.min_wheelbase},
                             {"unreachable_mm", plan.unreachable}};
  auto gap_at = [&](double w) -> double {
    for (std::size_t i = 0; i < wheelbases.size(); ++i)
      if (wheelbases[i] == w) {
        const SimPoint& pt = batch.at(plan.wjob[i]);
        return pt.status == "climbed" ? pt.delta_J_bar_deg : NAN;
      }
    return NAN;
  };
  const double paper_best = plan.paper_best;
  const double g_best = gap_at(paper_best);
  for (const double w : plan.compare_wheelbases) {
    if (w == paper_best) continue;
    const double g = gap_at(w);
    const std::string id = "sim.wheelbase." + std::to_string(static_cast<int>(std::lround(w)));
    out.claims.push_back(bound_claim(
        id, "MuJoCo climb of " + std::to_string(static_cast<int>(plan.wb_L)) + " x " + std::to_string(static_cast<int>(plan.wb_H)) +
                " mm: DeltaJ_bar at this wheelbase exceeds the one at " + std::to_string(static_cast<int>(paper_best)) +
                " mm (both climbs must succeed)",
        "a " + std::to_string(static_cast<int>(w)) + " mm wheelbase is less stable than 510 mm",
        Decision{"delta_J_bar_deg", std::isfinite(g_best) ? g : NAN, Comparator::Above, g_best, 0, "deg", ""},
        "the paper ranks the wheelbases without a margin", "section 'Wheelbase Identification'"));
  }
  double best_w = NAN, best_g = std::numeric_limits<double>::infinity();
  for (double w : wheelbases) {
    const double g = gap_at(w);
    if (std::isfinite(g) && g < best_g) best_g = g, best_w = w;
  }
  out.claims.push_back(bound_claim(
      "sim.wheelbase.most_stable", "wheelbase with the lowest simulated DeltaJ_bar over the compared and swept wheelbases",
      "510 mm is the most stable wheelbase",
      Decision{"most_stable_wheelbase_mm", best_w, Comparator::Equals, paper_best, 0, "mm", ""},
      "one of the swept wheelbases, compared exactly", "section 'Wheelbase Identification'",
      {{"delta_J_bar_deg", io::number_or_null(best_g)}}));
}

/// Stairs: fully opened D_bar and DeltaJ_bar against the paper's simulated values.
void report_stairs(const SimStairsPlan& plan, StudyOutput& out) {
  nlohmann::json srows = nlohmann::json::array();
  for (const auto& st : plan.stairs) {
    const SimPoint& pt = plan.batch.at(st.job);
    nlohmann::json r = row(pt);
    r["id"] = st.id;
    r["tread_mm"] = st.L;
    r["riser_mm"] = st.H;
    srows.push_back(r);
    if (!st.paper_ref) continue;
    const nlohmann::json* ref = st.paper_ref;
    const std::string src = plan.cases->at("source").get<std::string>() + " (" + st.paper_case + ")";
    const bool ok = pt.status == "climbed";
    Claim d = numeric_claim("sim.stair." + st.id + ".D_bar", "MuJoCo, fully opened: D_bar on " + st.id + " (the climb must succeed)",
                            ref->at("D_bar_deg").get<double>(), ok ? pt.D_bar_deg : NAN, plan.tol_D, "deg", plan.tol_reason, src);
    Claim g = numeric_claim("sim.stair." + st.id + ".delta_J_bar",
                            "MuJoCo, fully opened: DeltaJ_bar on " + st.id + " (the climb must succeed)",
                            ref->at("delta_J_bar_deg").get<double>(), ok ? pt.delta_J_bar_deg : NAN, plan.tol_gap, "deg",
                            plan.tol_reason, src);
    d.pass = d.pass && ok && std::isfinite(pt.D_bar_deg);
    g.pass = g.pass && ok && std::isfinite(pt.delta_J_bar_deg);
    if (!std::isfinite(pt.D_bar_deg)) d.computed_value = nullptr;
    if (!std::isfinite(pt.delta_J_bar_deg)) g.computed_value = nullptr;
    out.claims.push_back(d);
    out.claims.push_back(g);
  }
  out.result["stairs"] = srows;
}

/// The stair the paper finds unstable (spokes too short), against the stairs the paper climbs
/// fully opened (data/paper/claims.json swhegpro3_climbed_stairs).
void report_unstable_stair(const SimStairsPlan& plan, StudyOutput& out) {
  if (!plan.unstable_stair) return;
  const SimStair& u_st = *plan.unstable_stair;
  const SimPoint& u = plan.batch.at(u_st.job);
  double worst_other = -INFINITY;
  std::vector<std::string> others;
  for (const auto& id : paper_data("claims").at("swhegpro3_climbed_stairs").at("value").at("fully_opened"))
    for (const auto& st : plan.stairs)
      if (st.id == id.get<std::string>() && st.id != u_st.id) {
        others.push_back(st.id);
        const SimPoint& o = plan.batch.at(st.job);
        if (std::isfinite(o.delta_J_bar_deg)) worst_other = std::max(worst_other, o.delta_J_bar_deg);
      }
  std::string names;
  for (const auto& o : others) names += (names.empty() ? "" : ", ") + o;
  // Unstable: it does not climb the flight, or it shakes more than those stairs.
  const bool unstable = u.status != "climbed" || (std::isfinite(u.delta_J_bar_deg) && u.delta_J_bar_deg > worst_other);
  out.claims.push_back(boolean_claim(
      "sim.stair." + u_st.id + ".unstable",
      "MuJoCo, fully opened: " + u_st.id + " does not climb the flight, or its DeltaJ_bar exceeds that of every stair the paper "
      "climbs fully opened (" + names + ")",
      "B1 is unstable: the spokes are too short", true,
      flag_decision("unstable", unstable,
                    "status " + u.status + ", DeltaJ_bar " + (std::isfinite(u.delta_J_bar_deg) ? io::format_number(u.delta_J_bar_deg) : "none") +
                        " deg against at most " + io::format_number(worst_other) + " deg on " + names),
      "no margin: the paper gives none", "section 'Parameters of the Wheels'",
      {{"status", u.status}, {"steps_climbed", u.summary["steps_climbed"]},
       {"delta_J_bar_deg", io::number_or_null(u.delta_J_bar_deg)}, {"largest_other_delta_J_bar_deg", io::number_or_null(worst_other)}}));
}

/// Stable or not (the paper's qualitative outcomes): climbs the flight with DeltaJ_bar at most
/// the problem file's bound.
void report_stability(const SimStairsPlan& plan, const SimStairsRuns& runs, StudyOutput& out) {
  const StabilityList& stab = plan.stab;
  if (!stab.given) return;
  const double max_gap = stab.max_gap_deg;
  const std::string why = "delta_J_bar_max_deg of the problem file (a labelled reading: midway between the paper's largest "
                          "stable and smallest unstable Webots DeltaJ_bar)";
  auto stable = [&](const SimPoint& pt) {
    return pt.status == "climbed" && std::isfinite(pt.delta_J_bar_deg) && pt.delta_J_bar_deg <= max_gap;
  };
  auto decision = [&](const SimPoint& pt, bool want_stable) {
    const std::string gap = std::isfinite(pt.delta_J_bar_deg) ? io::format_number(pt.delta_J_bar_deg) + " deg" : "none";
    return flag_decision(want_stable ? "stable" : "unstable", want_stable ? stable(pt) : !stable(pt),
                         "status " + pt.status + ", DeltaJ_bar " + gap + " against at most " + io::format_number(max_gap) +
                             " deg for a stable climb");
  };
  auto details = [&](const SimPoint& pt) {
    return nlohmann::json{{"status", pt.status},
                          {"steps_climbed", pt.summary.is_object() ? pt.summary.at("steps_climbed") : nlohmann::json(nullptr)},
                          {"delta_J_bar_deg", io::number_or_null(pt.delta_J_bar_deg)}, {"bound_deg", max_gap}};
  };
  for (const bool want_stable : {true, false})
    for (const SimStair* st : want_stable ? stab.stable_open : stab.unstable_open) {
      const SimPoint& pt = plan.batch.at(st->job);
      out.claims.push_back(boolean_claim(
          std::string(want_stable ? "sim.stable." : "sim.unstable.") + st->id + ".fully_opened",
          "MuJoCo, fully opened: " + st->id +
              (want_stable ? " climbs the flight with DeltaJ_bar at most " : " does not climb the flight with DeltaJ_bar at most ") +
              io::format_number(max_gap) + " deg",
          want_stable ? "the robot climbs " + st->id + " stably fully opened (Webots and field)"
                      : "the fully opened wheel climbs the low stair " + st->id + " unstably (the shrink is for this case)",
          true, decision(pt, want_stable), why,
          want_stable ? "section 'Moving Smoothness'" : "section 'Verification of Transformation Controlling Method'", details(pt)));
    }
  for (const SimStair* st : stab.stable_aim) {
    std::optional<std::size_t> job;
    for (std::size_t k = 0; k < plan.shrink.size(); ++k)
      if (plan.shrink[k].stair == st && plan.shrink[k].objective == RodObjective::TAim) job = runs.shrink_job[k];
    SimPoint none;
    none.status = "not_simulated";
    const SimPoint& pt = job ? plan.batch.at(*job) : none;
    out.claims.push_back(boolean_claim(
        "sim.stable." + st->id + ".t_aim",
        "MuJoCo, at the T_Aim extension: " + st->id + " climbs the flight with DeltaJ_bar at most " + io::format_number(max_gap) + " deg",
        "with the optimal shrink wheel the robot climbs " + st->id + " stably", true, decision(pt, true), why,
        "section 'Verification of Transformation Controlling Method'", details(pt)));
  }
}

/// The shrink: DeltaJ_bar fully opened over DeltaJ_bar at each objective's extension.
void report_shrink(const SimStairsPlan& plan, const SimStairsRuns& runs, StudyOutput& out) {
  const SimBatch& batch = plan.batch;
  const auto& shrink = plan.shrink;
  const auto& shrink_job = runs.shrink_job;
  nlohmann::json shrows = nlohmann::json::array();
  for (std::size_t i = 0; i < shrink.size(); ++i) {
    const SimStair& st = *shrink[i].stair;
    const ExtensionChoice& ch = runs.choices[i];
    const SimPoint& open = batch.at(st.job);
    const std::string obj = to_string(shrink[i].objective);
    nlohmann::json r = {{"stair", st.id}, {"objective", obj}, {"choice_status", ch.status},
                        {"kinematic_verdict", ch.climb.status}, {"fully_opened", row(open)}};
    double ratio = NAN;
    if (shrink_job[i]) {
      const SimPoint& sp = batch.at(*shrink_job[i]);
      r["extension_mm"] = ch.extension_mm;
      r["shrunk"] = row(sp);
      if (open.status == "climbed" && sp.status == "climbed" && std::isfinite(open.delta_J_bar_deg) &&
          std::isfinite(sp.delta_J_bar_deg) && sp.delta_J_bar_deg > 0)
        ratio = open.delta_J_bar_deg / sp.delta_J_bar_deg;
    } else {
      r["extension_mm"] = nullptr;
      r["shrunk"] = nullptr;
    }
    r["ratio"] = io::number_or_null(ratio);
    shrows.push_back(r);
    std::string id_obj = obj;
    std::replace(id_obj.begin(), id_obj.end(), '-', '_');
    out.claims.push_back(bound_claim(
        "sim.shrink." + st.id + "." + id_obj,
        "MuJoCo: DeltaJ_bar fully opened over DeltaJ_bar at the `rod-length --objective " + obj + "` extension on " + st.id +
            " (both climbs must succeed)",
        "the optimal shrink wheel improves smoothness by more than 300 %",
        Decision{"delta_J_bar_ratio", ratio, Comparator::AtLeast, plan.ratio_min, 0, "", ""},
        "the paper's '>300 %' read as a ratio of at least " + io::format_number(plan.ratio_min) + " (a labelled assumption of the problem file)",
        "section 'Verification of Transformation Controlling Method'",
        {{"extension_mm", shrink_job[i] ? nlohmann::json(ch.extension_mm) : nlohmann::json(nullptr)},
         {"status_fully_opened", open.status},
         {"status_shrunk", shrink_job[i] ? nlohmann::json(batch.at(*shrink_job[i]).status) : nlohmann::json(ch.status)},
         {"delta_J_bar_fully_opened_deg", io::number_or_null(open.delta_J_bar_deg)},
         {"delta_J_bar_shrunk_deg", shrink_job[i] ? io::number_or_null(batch.at(*shrink_job[i]).delta_J_bar_deg) : nlohmann::json(nullptr)}}));
  }
  if (!shrink.empty()) out.result["shrink"] = {{"ratio_min", plan.ratio_min}, {"runs", shrows}};
}

/// The simulated hubs' paths against the kinematic steady path on one stair of tread `L_mm`
/// (null unless both climb and the kinematic climb settles).
nlohmann::json hub_path_difference(const SimPoint& d, const KinematicClimb& k, double L_mm) {
  if (!k.steady || d.status != "climbed") return nullptr;
  nlohmann::json wheels = nlohmann::json::array();
  double worst = NAN, worst_aligned = NAN;
  for (std::size_t w = 0; w < d.window_hubs.size(); ++w) {
    const sim::PathDifference pd = sim::compare_to_periodic(d.window_hubs[w], *k.steady);
    if (!pd.available) continue;
    const std::string name = d.summary["wheels"][w]["name"].get<std::string>();
    nlohmann::json wj = {{"wheel", name}, {"max_mm", pd.max_mm}, {"to_kinematic_max_mm", pd.to_reference_max_mm},
                         {"from_kinematic_max_mm", pd.from_reference_max_mm}, {"to_kinematic_mean_mm", pd.to_reference_mean_mm},
                         {"whole_cycles", pd.whole_cycles}, {"samples", pd.samples}};
    if (!(pd.max_mm <= worst)) worst = pd.max_mm;
    // The right wheels mirror the left ones: the alignment once per axle.
    if (name.size() > 5 && name.compare(name.size() - 5, 5, "_left") == 0) {
      const sim::AlignedDifference a = sim::compare_aligned(d.window_hubs[w], *k.steady, 0.5 * L_mm);
      wj["aligned"] = {{"shift_mm", a.shift_mm}, {"max_mm", a.difference.max_mm},
                       {"to_kinematic_mean_mm", a.difference.to_reference_mean_mm}};
      if (a.difference.available && !(a.difference.max_mm <= worst_aligned)) worst_aligned = a.difference.max_mm;
    }
    wheels.push_back(wj);
  }
  return {{"max_mm", io::number_or_null(worst)}, {"aligned_max_mm", io::number_or_null(worst_aligned)}, {"wheels", wheels}};
}

/// Kinematics against dynamics: verdicts on each compared stair, hub paths where both climb.
void report_kinematics(const SimStairsPlan& plan, const SimStairsRuns& runs, StudyOutput& out) {
  const auto& compare = plan.compare;
  if (compare.empty()) return;
  const SimBatch& batch = plan.batch;
  const auto& kin = runs.kin;
  // Hub paths where both climb and the kinematic climb settles (both cores).
  const auto hub_paths = parallel_map<nlohmann::json>(
      compare.size(), [&](std::size_t i) { return hub_path_difference(batch.at(compare[i].job), kin[i], compare[i].L); });
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> disagree, paper_disagree;
  double largest = NAN, largest_aligned = NAN;
  std::string largest_at;
  for (std::size_t i = 0; i < compare.size(); ++i) {
    const SimPoint& d = batch.at(compare[i].job);
    const KinematicClimb& k = kin[i];
    // The kinematic climb runs until it settles; it climbs this flight when it settles, or
    // when it stops only beyond the flight's last step.
    const bool k_climbs = k.verdict != "cannot_climb" || k.where_step > plan.steps;
    const bool d_climbs = d.status == "climbed";
    nlohmann::json r = {{"id", compare[i].id},
                        {"tread_mm", compare[i].L},
                        {"riser_mm", compare[i].H},
                        {"kinematic", {{"verdict", k.verdict}, {"climbs_flight", k_climbs}, {"reason", k.reason}, {"jam", k.jam},
                                       {"where_step", k.where_step}, {"drift_mm", k.drift_mm}}},
                        {"dynamic", {{"status", d.status}, {"reason", d.summary["reason"]}, {"steps_climbed", d.summary["steps_climbed"]},
                                     {"climbs_flight", d_climbs}}},
                        {"agree", k_climbs == d_climbs}};
    if (k_climbs != d_climbs) {
      disagree.push_back(compare[i].id);
      for (const auto& st : plan.stairs)
        if (st.id == compare[i].id) paper_disagree.push_back(st.id);
    }
    nlohmann::json hp = nullptr;
    if (k_climbs && d_climbs && k.steady) {
      hp = hub_paths[i];
      const nlohmann::json& worst = hp["max_mm"];
      if (worst.is_number() && !(worst.get<double>() <= largest)) largest = worst.get<double>(), largest_at = compare[i].id;
      const nlohmann::json& wa = hp["aligned_max_mm"];
      if (wa.is_number() && !(wa.get<double>() <= largest_aligned)) largest_aligned = wa.get<double>();
    }
    r["hub_path"] = hp;
    rows.push_back(r);
  }
  out.result["kinematics_vs_dynamics"] = {
      {"note", "Fully opened, wheelbase " + io::format_number(plan.robot_wb) + " mm, " + std::to_string(plan.steps) +
                   " steps. hub_path: Hausdorff distance between each simulated hub's path while every hub is on the "
                   "flight and the kinematic steady path (one 120 deg cycle and its copies shifted by (L, H)), mm; "
                   "aligned: the same after shifting the simulated path along the stair by the shift (within half a "
                   "tread) that minimises its mean distance, i.e. the shape difference without the footfall difference."},
      {"stairs", rows},
      {"largest_hub_path_difference_mm", io::number_or_null(largest)},
      {"largest_at", largest_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(largest_at)},
      {"largest_aligned_hub_path_difference_mm", io::number_or_null(largest_aligned)},
      {"verdict_disagreements", disagree}};
  std::string names;
  for (const auto& st : plan.stairs) names += (names.empty() ? "" : ", ") + st.id;
  std::string listed;
  for (const auto& d : paper_disagree) listed += (listed.empty() ? "" : ", ") + d;
  out.claims.push_back(boolean_claim(
      "sim.kinematics.verdicts", "the kinematic climb (friction contact model, fully opened) and the MuJoCo climb agree on "
      "whether the robot climbs each of " + names,
      "the kinematic design is verified in the physics simulator", true,
      flag_decision("verdicts_agree", paper_disagree.empty(), listed.empty() ? "they agree on every paper stair" : "they disagree on " + listed),
      "every paper stair must agree", "section 'Wheelbase Identification' and 'Moving Smoothness'",
      {{"disagreements", paper_disagree}}));
}

/// Full summaries (settings, torques, slip) of every run, for the record.
nlohmann::json run_summaries(const SimStairsPlan& plan, const SimStairsRuns& runs) {
  const SimBatch& batch = plan.batch;
  nlohmann::json all = nlohmann::json::object();
  for (std::size_t i = 0; i < plan.wheelbases.size(); ++i)
    all["wheelbase_" + std::to_string(static_cast<int>(std::lround(plan.wheelbases[i])))] = batch.at(plan.wjob[i]).summary;
  for (const auto& st : plan.stairs) all["stair_" + st.id] = batch.at(st.job).summary;
  for (std::size_t i = 0; i < plan.shrink.size(); ++i)
    if (runs.shrink_job[i])
      all["shrink_" + plan.shrink[i].stair->id + "_" + to_string(plan.shrink[i].objective)] = batch.at(*runs.shrink_job[i]).summary;
  for (std::size_t i = plan.stairs.size(); i < plan.compare.size(); ++i)
    all["grid_" + plan.compare[i].id] = batch.at(plan.compare[i].job).summary;
  return all;
}

}  // namespace

// Paper, "Wheelbase Identification" (Webots J for 460/510/560 mm), "Moving Smoothness"
// (A1/A2 simulated D_bar and DeltaJ_bar), "Parameters of the Wheels" (B1), "Verification of
// Transformation Controlling Method" (C1/C2, the shrink): redone in MuJoCo, and the dynamic
// hub paths against the kinematic climb (section "Wheelbase Identification", no slippage).
// Three steps: read the whole problem file (every run listed once), run, report each section.
StudyOutput run_sim_stairs_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"steps", "duration_s", "speed_rad_s", "wheelbase", "stairs", "tolerance", "unstable_stair", "stability",
               "shrink", "kinematics"});
  SimStairsPlan plan(study_robot(ctx, "swhegpro3"));
  sim::require_dynamics(plan.robot);
  plan.open_mm = require_pro3(plan.robot).stroke_max_mm;
  plan.robot_wb = plan.robot.specs.hip_to_hip_mm;
  read_settings(plan, p);

  StudyOutput out;
  out.result["robot"] = plan.robot.name;
  out.result["mujoco_version"] = sim::mujoco_version_string();
  out.result["steps"] = plan.steps;
  out.result["tolerance"] = {{"D_bar_deg", plan.tol_D}, {"delta_J_bar_deg", plan.tol_gap}, {"reason", plan.tol_reason}};

  read_wheelbases(plan, p);
  read_stairs(plan, p);
  read_shrink(plan, p);
  read_kinematics(plan, p);
  read_stability(plan, p);

  // Every key is read: the work starts.
  const SimStairsRuns runs = run_sim_stairs(plan);
  out.result["simulations"] = plan.batch.size();

  report_wheelbases(plan, out);
  report_stairs(plan, out);
  report_unstable_stair(plan, out);
  report_stability(plan, runs, out);
  report_shrink(plan, runs, out);
  report_kinematics(plan, runs, out);
  out.result["runs"] = run_summaries(plan, runs);
  return out;
}

}  // namespace wheelleg
