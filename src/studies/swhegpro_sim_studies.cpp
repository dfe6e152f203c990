#include "wheelleg/studies/swhegpro_sim_studies.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/sim/swhegpro_simulate.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {

/// Longest list any section of the problem may hold.
constexpr std::size_t kMaxProListEntries = 20;
/// Sample step of the J(t) series kept for the figures (every 5th 100 Hz sample: 20 Hz).
constexpr std::size_t kSeriesStride = 5;

/// One SWhegPro simulation, canonical (every setting filled in), so equal runs share one key.
struct ProJob {
  sim::ProMode mode = sim::ProMode::SWheg;
  std::string gait = "tripod";
  int modules = 6;
  std::string terrain = "flat";
  double speed_m_s = 0, load_kg = 0, duration_s = 0;
  bool operator<(const ProJob& o) const {
    return std::tie(mode, gait, modules, terrain, speed_m_s, load_kg, duration_s) <
           std::tie(o.mode, o.gait, o.modules, o.terrain, o.speed_m_s, o.load_kg, o.duration_s);
  }
};

struct ProPoint {
  std::string status, reason;
  double time_s = 0;
  int steps_climbed = 0;
  double J_mean = NAN, J_max = NAN, delta_J = NAN, D_bar = NAN;
  double mean_speed = NAN, power_w = 0, sr = NAN, max_saturated = 0;
  nlohmann::json series;  ///< {"dt_s", "J_deg": [...]} over the smoothness window
};


ProPoint run_pro_job(const Robot& robot, const ProJob& j) {
  sim::SwhegproSimRequest q;
  q.mode = j.mode;
  q.gait = j.gait;
  q.modules = j.modules;
  q.terrain = sim::parse_terrain(j.terrain, "terrain");
  q.speed_m_s = j.speed_m_s;
  q.load_kg = j.load_kg;
  q.duration_s = j.duration_s;
  const sim::SwhegproSimResult r = sim::simulate_swhegpro(robot, q);
  const nlohmann::json s = sim::swhegpro_summary_json(robot, r);
  ProPoint p;
  p.status = r.status;
  p.reason = r.reason;
  p.time_s = r.time_s;
  p.steps_climbed = r.steps_climbed;
  const auto& sm = s["smoothness"];
  if (sm.is_object()) {
    p.J_mean = sm["J"]["mean_deg"].get<double>();
    p.J_max = sm["J"]["max_deg"].get<double>();
    if (!sm["cycles"]["delta_J_bar_deg"].is_null()) p.delta_J = sm["cycles"]["delta_J_bar_deg"].get<double>();
    if (sm.contains("deviation")) p.D_bar = sm["deviation"]["D_bar_deg"].get<double>();
    const std::vector<AttitudeSample> w(r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_from),
                                        r.attitude.begin() + static_cast<std::ptrdiff_t>(r.window_to));
    const std::vector<double> J = cost_series_rad(w, YawReference::LinearTrend);
    nlohmann::json js = nlohmann::json::array();
    for (std::size_t i = 0; i < J.size(); i += kSeriesStride) js.push_back(rad_to_deg(J[i]));
    p.series = {{"dt_s", static_cast<double>(kSeriesStride) / sim::kAttitudeRate_hz}, {"J_deg", js}};
  }
  p.mean_speed = r.mean_speed_m_s;
  p.power_w = r.mean_power_w;
  if (r.specific_resistance) p.sr = *r.specific_resistance;
  for (const auto& m : r.motors) p.max_saturated = std::max(p.max_saturated, m.torque_saturated_fraction);
  return p;
}

nlohmann::json row(const ProJob& j, const ProPoint& p) {
  return {{"mode", sim::pro_mode_name(j.mode)},
          {"gait", j.mode == sim::ProMode::Wheel ? nlohmann::json(nullptr) : nlohmann::json(j.gait)},
          {"modules", j.modules},
          {"terrain", j.terrain},
          {"speed_m_s", j.speed_m_s},
          {"load_kg", j.load_kg},
          {"status", p.status},
          {"time_s", p.time_s},
          {"steps_climbed", p.steps_climbed},
          {"J_mean_deg", io::number_or_null(p.J_mean)},
          {"J_max_deg", io::number_or_null(p.J_max)},
          {"delta_J_bar_deg", io::number_or_null(p.delta_J)},
          {"D_bar_deg", io::number_or_null(p.D_bar)},
          {"mean_speed_m_s", io::number_or_null(p.mean_speed)},
          {"mean_power_w", p.power_w},
          {"specific_resistance", io::number_or_null(p.sr)},
          {"max_torque_saturated_fraction", p.max_saturated}};
}

/// The runs of the study, each listed once (equal jobs share an index).
class ProBatch {
 public:
  std::size_t add(const ProJob& j) {
    auto it = index_.find(j);
    if (it != index_.end()) return it->second;
    jobs_.push_back(j);
    points_.emplace_back();
    return index_[j] = jobs_.size() - 1;
  }
  const ProJob& job(std::size_t i) const { return jobs_.at(i); }
  const ProPoint& at(std::size_t i) const { return points_.at(i).value(); }
  void set(std::size_t i, ProPoint p) { points_[i] = std::move(p); }
  std::size_t size() const { return jobs_.size(); }
  nlohmann::json row_of(std::size_t i) const { return row(job(i), at(i)); }

 private:
  std::vector<ProJob> jobs_;
  std::map<ProJob, std::size_t> index_;
  std::vector<std::optional<ProPoint>> points_;
};

// ---- parsing helpers: every value through the typed reader, every list bounded
io::JsonNode bounded_list(const io::JsonNode& n) {
  n.require_array();
  if (n.size() == 0 || n.size() > kMaxProListEntries) n.fail_expected("a list of 1 to " + std::to_string(kMaxProListEntries) + " entries");
  return n;
}
sim::ProMode mode_of(const io::JsonNode& n) {
  const std::string s = n.string_of({"wheel", "rhex", "swheg"});
  return sim::parse_pro_mode(s, n.pointer());
}
sim::ProMode legged_mode_of(const io::JsonNode& n) {
  const std::string s = n.string_of({"rhex", "swheg"});
  return sim::parse_pro_mode(s, n.pointer());
}
std::string terrain_of(const io::JsonNode& n) {
  const std::string s = n.string();
  try {
    return sim::terrain_text(sim::parse_terrain(s, "terrain"));
  } catch (const InputError& e) {
    n.fail(e.what());
  }
}
std::string gait_of(const io::JsonNode& n) { return n.string_of({"tripod", "ripple", "symmetric"}); }
/// "uneven:1" -> "uneven", "stair:300:120:3" -> "stair".
std::string terrain_word(const std::string& t) { return t.substr(0, t.find(':')); }
bool ended_normally(const ProPoint& p) { return p.status == "duration_reached"; }

struct StepScan {
  sim::ProMode mode = sim::ProMode::SWheg;
  std::vector<std::pair<double, ProPoint>> runs;  ///< in the order simulated
  std::optional<double> highest_crossed_mm, lowest_failed_mm;
};

/// Bisection on the grid lo + k res (k = 0 .. K), taking "crossed at h" as "crossed below h".
StepScan scan_step(const Robot& robot, sim::ProMode mode, const std::string& gait, double lo, double hi, double res,
                   double speed, double duration) {
  StepScan s;
  s.mode = mode;
  const long K = std::lround((hi - lo) / res);
  long crossed = -1, failed = K + 1;  // virtual ends
  while (failed - crossed > 1) {
    const long mid = (crossed + failed) / 2;
    const double h = lo + res * static_cast<double>(mid);
    ProJob j{mode, gait, 6, "step:" + io::format_number(h), speed, 0.0, duration};
    ProPoint p = run_pro_job(robot, j);
    const bool ok = p.status == "climbed";
    s.runs.emplace_back(h, std::move(p));
    (ok ? crossed : failed) = mid;
  }
  if (crossed >= 0) s.highest_crossed_mm = lo + res * static_cast<double>(crossed);
  if (failed <= K) s.lowest_failed_mm = lo + res * static_cast<double>(failed);
  return s;
}

struct Pro3SimPoint {
  int modules = 4;
  nlohmann::json summary;
  std::string status;
  double delta_J = NAN, J_mean = NAN;
};

Pro3SimPoint run_pro3(const Robot& pro3, int modules, const sim::StairScene& stair) {
  sim::SimRequest q;
  q.stair = stair;
  q.modules = modules;
  const sim::SimResult r = sim::simulate(pro3, q);
  Pro3SimPoint p;
  p.modules = modules;
  p.summary = sim::simulation_summary_json(pro3, r);
  p.status = r.status;
  const auto& s = p.summary["smoothness"];
  if (s.is_object()) {
    p.J_mean = s["J"]["mean_deg"].get<double>();
    if (!s["cycles"]["delta_J_bar_deg"].is_null()) p.delta_J = s["cycles"]["delta_J_bar_deg"].get<double>();
  }
  return p;
}

/// Every section's parsed settings and the indices of its runs in the batch.
struct ProPlan {
  double duration = 0, speed = 0;
  struct ModulesCase { sim::ProMode mode; std::string terrain; std::size_t four, six; };
  std::vector<ModulesCase> modules;
  std::string modules_reason;
  std::vector<std::pair<sim::ProMode, std::size_t>> flat;  ///< legged modes with claims
  std::size_t flat_wheel = 0;                              ///< for the figure
  double flat_paper = 0, flat_bound = 0;
  std::string flat_reason;
  std::string uneven_terrain, uneven_reason;
  std::size_t uneven_wheel = 0;
  std::vector<std::pair<sim::ProMode, std::size_t>> uneven;
  struct StairCase { std::string id; double tread, riser; std::size_t rhex, swheg; };
  std::vector<StairCase> stairs;
  std::string stairs_reason;
  std::vector<sim::ProMode> step_modes;
  std::string step_gait, step_reason;
  double step_lo = 0, step_hi = 0, step_res = 0, step_paper = 0, step_duration = 0;
  struct LoadCase { sim::ProMode mode; double load; std::size_t loaded; };
  std::vector<LoadCase> loads;
  double min_speed_fraction = 0, max_saturated = 0;
  std::string loads_reason;
  std::optional<Robot> pro3;
  sim::StairScene pro3_stair;
  std::vector<int> pro3_modules;
  std::string pro3_reason;
  struct EnergyCase { sim::ProMode mode; std::string terrain; double speed; std::string paper; std::size_t job; };
  std::vector<EnergyCase> energy;
  std::string energy_reason;
};

void parse_modules_flat_uneven(const io::JsonNode& p, ProPlan& plan, ProBatch& batch) {
  const auto m = p.at("modules");
  m.only_keys({"modes", "terrains", "gait", "reason"});
  plan.modules_reason = m.at("reason").string();
  const std::string mg = gait_of(m.at("gait"));
  const auto modes = bounded_list(m.at("modes")), terrains = bounded_list(m.at("terrains"));
  for (std::size_t i = 0; i < modes.size(); ++i)
    for (std::size_t k = 0; k < terrains.size(); ++k) {
      const sim::ProMode mode = legged_mode_of(modes.at(i));
      const std::string t = terrain_of(terrains.at(k));
      plan.modules.push_back({mode, t, batch.add({mode, mg, 4, t, plan.speed, 0, plan.duration}),
                              batch.add({mode, mg, 6, t, plan.speed, 0, plan.duration})});
    }
  const auto f = p.at("flat");
  f.only_keys({"modes", "gait", "paper_J_deg", "bound_deg", "reason"});
  const std::string fg = gait_of(f.at("gait"));
  plan.flat_paper = f.at("paper_J_deg").positive();
  plan.flat_bound = f.at("bound_deg").positive();
  plan.flat_reason = f.at("reason").string();
  const auto fm = bounded_list(f.at("modes"));
  for (std::size_t i = 0; i < fm.size(); ++i) {
    const sim::ProMode mode = legged_mode_of(fm.at(i));
    plan.flat.emplace_back(mode, batch.add({mode, fg, 6, "flat", plan.speed, 0, plan.duration}));
  }
  plan.flat_wheel = batch.add({sim::ProMode::Wheel, "tripod", 6, "flat", plan.speed, 0, plan.duration});
  const auto u = p.at("uneven");
  u.only_keys({"terrain", "legged_modes", "gait", "reason"});
  plan.uneven_terrain = terrain_of(u.at("terrain"));
  plan.uneven_reason = u.at("reason").string();
  const std::string ug = gait_of(u.at("gait"));
  plan.uneven_wheel = batch.add({sim::ProMode::Wheel, "tripod", 6, plan.uneven_terrain, plan.speed, 0, plan.duration});
  const auto um = bounded_list(u.at("legged_modes"));
  for (std::size_t i = 0; i < um.size(); ++i) {
    const sim::ProMode mode = legged_mode_of(um.at(i));
    plan.uneven.emplace_back(mode, batch.add({mode, ug, 6, plan.uneven_terrain, plan.speed, 0, plan.duration}));
  }
}

void parse_stairs_step_loads(const io::JsonNode& p, ProPlan& plan, ProBatch& batch) {
  const auto s = p.at("stairs");
  s.only_keys({"stairs", "steps", "gait", "reason"});
  plan.stairs_reason = s.at("reason").string();
  const int steps = s.at("steps").integer_in(1, sim::kMaxStairSteps);
  const std::string sg = gait_of(s.at("gait"));
  const auto list = bounded_list(s.at("stairs"));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto e = list.at(i);
    e.only_keys({"id", "tread_mm", "riser_mm"});
    const double L = e.at("tread_mm").number_in(kMinStairTread_mm, sim::kMaxSceneTread_mm),
                 H = e.at("riser_mm").number_in(kMinStairRiser_mm, kMaxStairRiser_mm);
    const std::string t = "stair:" + io::format_number(L) + ":" + io::format_number(H) + ":" + std::to_string(steps);
    const double climb = sim::kProDefaultClimbDuration_s;
    plan.stairs.push_back({e.at("id").string(), L, H, batch.add({sim::ProMode::RHex, sg, 6, t, plan.speed, 0, climb}),
                           batch.add({sim::ProMode::SWheg, sg, 6, t, plan.speed, 0, climb})});
  }
  const auto st = p.at("step");
  st.only_keys({"modes", "gait", "lo_mm", "hi_mm", "resolution_mm", "paper_mm", "duration_s", "reason"});
  const auto sm = bounded_list(st.at("modes"));
  for (std::size_t i = 0; i < sm.size(); ++i) plan.step_modes.push_back(legged_mode_of(sm.at(i)));
  plan.step_gait = gait_of(st.at("gait"));
  plan.step_lo = st.at("lo_mm").number_in(kMinStairRiser_mm, kMaxStairRiser_mm);
  plan.step_hi = st.at("hi_mm").number_in(plan.step_lo, kMaxStairRiser_mm);
  plan.step_res = st.at("resolution_mm").number_in(1.0, 1000.0);
  const double k = (plan.step_hi - plan.step_lo) / plan.step_res;
  if (std::fabs(k - std::round(k)) > 1e-9 || k > 200) st.at("resolution_mm").fail_expected("a step dividing hi_mm - lo_mm into at most 200 steps");
  plan.step_paper = st.at("paper_mm").positive();
  plan.step_duration = st.at("duration_s").number_in(1.0, sim::kProMaxDuration_s);
  plan.step_reason = st.at("reason").string();
  const auto ld = p.at("loads");
  ld.only_keys({"runs", "min_speed_fraction", "max_saturated_fraction", "reason"});
  plan.min_speed_fraction = ld.at("min_speed_fraction").number_in(0.0, 1.0);
  plan.max_saturated = ld.at("max_saturated_fraction").number_in(0.0, 1.0);
  plan.loads_reason = ld.at("reason").string();
  const auto lr = bounded_list(ld.at("runs"));
  for (std::size_t i = 0; i < lr.size(); ++i) {
    const auto e = lr.at(i);
    e.only_keys({"mode", "load_kg"});
    const sim::ProMode mode = mode_of(e.at("mode"));
    const double load = e.at("load_kg").number_in(0.0, sim::kMaxLoad_kg);
    plan.loads.push_back({mode, load, batch.add({mode, "tripod", 6, "flat", plan.speed, load, plan.duration})});
  }
}

void parse_pro3_energy(const io::JsonNode& p, const StudyContext& ctx, const Robot& robot, ProPlan& plan, ProBatch& batch) {
  const auto m = p.at("pro3_modules");
  m.only_keys({"robot", "tread_mm", "riser_mm", "steps", "modules", "reason"});
  plan.pro3 = io::load_robot_named_at(m.at("robot"), std::filesystem::path(ctx.problem_file).parent_path().string());
  if (!plan.pro3->pro3) m.at("robot").fail_expected("a SWhegPro3 robot (with a wheel_linkage)");
  plan.pro3_stair = {m.at("tread_mm").number_in(kMinStairTread_mm, sim::kMaxSceneTread_mm),
                     m.at("riser_mm").number_in(kMinStairRiser_mm, kMaxStairRiser_mm),
                     m.at("steps").integer_in(1, sim::kMaxStairSteps)};
  const auto mods = bounded_list(m.at("modules"));
  for (std::size_t i = 0; i < mods.size(); ++i) {
    const int n = mods.at(i).integer_in(4, 6);
    if (n != 4 && n != 6) mods.at(i).fail_expected("4 or 6");
    plan.pro3_modules.push_back(n);
  }
  if (plan.pro3_modules != std::vector<int>{4, 6}) mods.fail_expected("[4, 6]");
  plan.pro3_reason = m.at("reason").string();
  const auto e = p.at("energy");
  e.only_keys({"runs", "gait", "reason"});
  const std::string eg = gait_of(e.at("gait"));
  plan.energy_reason = e.at("reason").string();
  const auto runs = bounded_list(e.at("runs"));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto r = runs.at(i);
    r.only_keys({"mode", "terrain", "speed_m_s", "paper"});
    const sim::ProMode mode = mode_of(r.at("mode"));
    const std::string t = terrain_of(r.at("terrain"));
    const double v = r.at("speed_m_s").number_in(sim::min_pro_speed_m_s(robot), sim::kProMaxSpeed_m_s);
    const std::string paper = r.at("paper").string();
    bool known = false;
    for (const auto& pr : paper_data("velocity_energy").at("runs")) known = known || pr.at("id") == paper;
    if (!known) r.at("paper").fail_expected("a run id of data/paper/velocity_energy.json");
    plan.energy.push_back({mode, t, v, paper, batch.add({mode, eg, 6, t, v, 0, plan.duration})});
  }
}

const char* kSrcNumber = "section 'Wheels Number Selection'";
const char* kSrcGround = "section 'Motion Smoothness on Ground'";
const char* kSrcStair = "section 'Stair Test'";
const char* kSrcLoad = "section 'Comprehensive Experiment'";
const char* kSrcEnergy = "Table 'Velocity and Energy Efficiency Comparison'";

std::string mode_word(sim::ProMode m) { return sim::pro_mode_name(m); }

void claims_smoothness(const ProPlan& plan, const ProBatch& b, StudyOutput& out) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : plan.modules) {
    const ProPoint &four = b.at(c.four), &six = b.at(c.six);
    rows.push_back({{"mode", mode_word(c.mode)}, {"terrain", c.terrain}, {"four", b.row_of(c.four)}, {"six", b.row_of(c.six)}});
    // A four-module run that does not end normally is volatile by any measure.
    const double bound = ended_normally(four) ? four.J_mean : INFINITY;
    out.claims.push_back(bound_claim(
        "swhegpro.sim.modules." + mode_word(c.mode) + "." + terrain_word(c.terrain),
        "MuJoCo, " + mode_word(c.mode) + " mode on " + c.terrain + ": mean J of six modules below that of four (a front and a rear pair)",
        "in leg mode four modules are volatile, six stable",
        Decision{"J_mean_six_modules_deg", ended_normally(six) ? six.J_mean : NAN, Comparator::Below, bound, 0, "deg", ""},
        plan.modules_reason, kSrcNumber,
        {{"four", {{"status", four.status}, {"J_mean_deg", io::number_or_null(four.J_mean)}, {"delta_J_bar_deg", io::number_or_null(four.delta_J)}}},
         {"six", {{"status", six.status}, {"J_mean_deg", io::number_or_null(six.J_mean)}, {"delta_J_bar_deg", io::number_or_null(six.delta_J)}}}}));
  }
  out.result["modules"] = rows;
  nlohmann::json frows = nlohmann::json::array();
  for (const auto& [mode, job] : plan.flat) {
    const ProPoint& pt = b.at(job);
    frows.push_back(b.row_of(job));
    out.claims.push_back(bound_claim(
        "swhegpro.sim.flat." + mode_word(mode), "MuJoCo, " + mode_word(mode) + " mode, tripod, flat ground: mean J",
        "RHex and SWheg modes keep J around " + io::format_number(plan.flat_paper) + " deg on flat ground",
        Decision{"J_mean_deg", ended_normally(pt) ? pt.J_mean : NAN, Comparator::AtMost, plan.flat_bound, 0, "deg", ""},
        plan.flat_reason, kSrcGround, {{"status", pt.status}, {"delta_J_bar_deg", io::number_or_null(pt.delta_J)}}));
  }
  frows.push_back(b.row_of(plan.flat_wheel));
  out.result["flat"] = frows;
  const ProPoint& wheel = b.at(plan.uneven_wheel);
  nlohmann::json urows = nlohmann::json::array({b.row_of(plan.uneven_wheel)});
  for (const auto& [mode, job] : plan.uneven) {
    const ProPoint& pt = b.at(job);
    urows.push_back(b.row_of(job));
    out.claims.push_back(bound_claim(
        "swhegpro.sim.uneven." + mode_word(mode) + "_vs_wheel",
        "MuJoCo on " + plan.uneven_terrain + ": mean J of " + mode_word(mode) + " mode below wheel mode's",
        "on uneven ground the RHex and SWheg modes are much steadier than wheel mode",
        Decision{"J_mean_" + mode_word(mode) + "_deg", ended_normally(pt) ? pt.J_mean : NAN, Comparator::Below,
                 ended_normally(wheel) ? wheel.J_mean : INFINITY, 0, "deg", ""},
        plan.uneven_reason, kSrcGround, {{"status", pt.status}, {"wheel_status", wheel.status}, {"wheel_J_mean_deg", io::number_or_null(wheel.J_mean)}}));
  }
  out.result["uneven"] = urows;
}

void claims_stairs_step(const ProPlan& plan, const ProBatch& b, const std::vector<StepScan>& scans, StudyOutput& out) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : plan.stairs) {
    const ProPoint &rh = b.at(c.rhex), &sw = b.at(c.swheg);
    rows.push_back({{"id", c.id}, {"tread_mm", c.tread}, {"riser_mm", c.riser}, {"rhex", b.row_of(c.rhex)}, {"swheg", b.row_of(c.swheg)}});
    const bool both = rh.status == "climbed" && sw.status == "climbed";
    out.claims.push_back(bound_claim(
        "swhegpro.sim.stair." + c.id,
        "MuJoCo, symmetric gait, " + io::format_number(c.tread) + " x " + io::format_number(c.riser) +
            " mm: DeltaJ_bar of SWheg mode below RHex mode's (both climbs must succeed)",
        "climbing in the SWheg mode is much more stable than in the RHex mode",
        Decision{"delta_J_bar_swheg_deg", both ? sw.delta_J : NAN, Comparator::Below, rh.delta_J, 0, "deg", ""}, plan.stairs_reason,
        kSrcStair,
        {{"rhex", {{"status", rh.status}, {"D_bar_deg", io::number_or_null(rh.D_bar)}}},
         {"swheg", {{"status", sw.status}, {"D_bar_deg", io::number_or_null(sw.D_bar)}}}}));
  }
  out.result["stairs"] = rows;
  nlohmann::json srows = nlohmann::json::array();
  double highest = NAN;
  std::string highest_mode;
  for (const auto& s : scans) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& [h, p] : s.runs) runs.push_back({{"height_mm", h}, {"status", p.status}, {"reason", p.reason}, {"time_s", p.time_s}});
    srows.push_back({{"mode", mode_word(s.mode)}, {"runs", runs},
                     {"highest_crossed_mm", s.highest_crossed_mm ? nlohmann::json(*s.highest_crossed_mm) : nlohmann::json(nullptr)},
                     {"lowest_failed_mm", s.lowest_failed_mm ? nlohmann::json(*s.lowest_failed_mm) : nlohmann::json(nullptr)}});
    if (s.highest_crossed_mm && !(*s.highest_crossed_mm <= highest)) highest = *s.highest_crossed_mm, highest_mode = mode_word(s.mode);
  }
  out.result["step"] = {{"resolution_mm", plan.step_res}, {"modes", srows}, {"highest_crossed_mm", io::number_or_null(highest)}};
  Claim c = numeric_claim("swhegpro.sim.step.highest",
                          "MuJoCo, symmetric gait: the highest single step crossed in either legged mode, scanned at " +
                              io::format_number(plan.step_res) + " mm",
                          plan.step_paper, highest, plan.step_res, "mm", plan.step_reason, kSrcStair);
  c.details = {{"mode", highest_mode.empty() ? nlohmann::json(nullptr) : nlohmann::json(highest_mode)}};
  out.claims.push_back(c);
}

void claims_loads_pro3(const ProPlan& plan, const ProBatch& b, const std::vector<Pro3SimPoint>& pro3, StudyOutput& out) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : plan.loads) {
    const ProPoint& p = b.at(c.loaded);
    const bool ok = ended_normally(p) && p.mean_speed >= plan.min_speed_fraction * plan.speed && p.max_saturated <= plan.max_saturated;
    rows.push_back(b.row_of(c.loaded));
    const std::string mode = mode_word(c.mode);
    out.claims.push_back(boolean_claim(
        "swhegpro.sim.load." + mode, "MuJoCo, " + mode + " mode on flat ground with " + io::format_number(c.load) + " kg on the body: a normal gait",
        std::string("a normal gait with ") + (c.mode == sim::ProMode::Wheel ? "15 kg in wheel mode" : "12 kg in leg mode"), true,
        flag_decision("normal_gait", ok,
                      "status " + p.status + ", mean speed " + io::format_number(p.mean_speed, 4) + " m/s of " + io::format_number(plan.speed) +
                          ", torque limit at most " + io::format_number(100 * p.max_saturated, 3) + " % of the window"),
        plan.loads_reason, kSrcLoad,
        {{"status", p.status}, {"mean_speed_m_s", io::number_or_null(p.mean_speed)}, {"max_torque_saturated_fraction", p.max_saturated},
         {"J_mean_deg", io::number_or_null(p.J_mean)}}));
  }
  out.result["loads"] = rows;
  nlohmann::json prows = nlohmann::json::array();
  for (const auto& p : pro3)
    prows.push_back({{"modules", p.modules}, {"status", p.status}, {"J_mean_deg", io::number_or_null(p.J_mean)}, {"delta_J_bar_deg", io::number_or_null(p.delta_J)},
                     {"wheelbase_mm", p.summary["settings"]["wheelbase_mm"]}, {"smoothness", p.summary["smoothness"]}});
  out.result["pro3_modules"] = {{"tread_mm", plan.pro3_stair.tread_mm}, {"riser_mm", plan.pro3_stair.riser_mm}, {"steps", plan.pro3_stair.steps},
                                {"runs", prows}};
  const Pro3SimPoint &four = pro3.at(0), &six = pro3.at(1);
  const bool both = four.status == "climbed" && six.status == "climbed";
  out.claims.push_back(bound_claim(
      "swhegpro.sim.pro3_six_wheels",
      "MuJoCo, SWhegPro3 on " + io::format_number(plan.pro3_stair.tread_mm) + " x " + io::format_number(plan.pro3_stair.riser_mm) +
          " mm: DeltaJ_bar of six wheels above that of four (both climbs must succeed)",
      "a six-wheeled SWhegPro3 shakes at a high frequency",
      Decision{"delta_J_bar_six_wheels_deg", both ? six.delta_J : NAN, Comparator::Above, four.delta_J, 0, "deg", ""}, plan.pro3_reason,
      kSrcNumber, {{"four_status", four.status}, {"six_status", six.status}}));
}

void claims_energy(const ProPlan& plan, const ProBatch& b, StudyOutput& out) {
  std::map<std::pair<std::string, std::string>, const ProPlan::EnergyCase*> by;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& e : plan.energy) {
    const ProPoint& p = b.at(e.job);
    const nlohmann::json* paper = nullptr;
    for (const auto& pr : paper_data("velocity_energy").at("runs"))
      if (pr.at("id") == e.paper) paper = &pr;
    by[{mode_word(e.mode), terrain_word(e.terrain)}] = &e;
    nlohmann::json r = b.row_of(e.job);
    r["paper"] = e.paper;
    r["paper_sr"] = paper->at("sr");
    r["paper_power_w"] = paper->at("power_w");
    rows.push_back(r);
    const std::string id = "swhegpro.sim.sr." + mode_word(e.mode) + "." + terrain_word(e.terrain);
    out.claims.push_back(bound_claim(
        id, "MuJoCo, " + mode_word(e.mode) + " mode on " + e.terrain + " at " + io::format_number(e.speed) + " m/s: SR from the motors' mechanical power",
        "SR " + io::format_number(paper->at("sr").get<double>()) + " (" + e.paper + ", from the measured battery power)",
        Decision{"specific_resistance", ended_normally(p) ? p.sr : NAN, Comparator::AtMost, paper->at("sr").get<double>(), 0, "", ""},
        plan.energy_reason, kSrcEnergy,
        {{"mean_power_w", p.power_w}, {"paper_power_w", paper->at("power_w")}, {"mean_speed_m_s", io::number_or_null(p.mean_speed)}}));
  }
  out.result["energy"] = rows;
  auto sr_of = [&](const std::string& mode, const std::string& terrain) {
    auto it = by.find({mode, terrain});
    if (it == by.end()) return static_cast<double>(NAN);
    const ProPoint& p = b.at(it->second->job);
    return ended_normally(p) ? p.sr : static_cast<double>(NAN);
  };
  for (const std::string terrain : {"flat", "grass", "pebbles"})
    for (const std::string legged : {"rhex", "swheg"}) {
      if (!by.count({"wheel", terrain}) || !by.count({legged, terrain})) continue;
      out.claims.push_back(bound_claim(
          "swhegpro.sim.sr.wheel_below_" + legged + "." + terrain, "MuJoCo on " + terrain + ": SR of wheel mode below " + legged + " mode's",
          "SWhegPro features a lower SR value in wheeled mode compared to legged locomotion",
          Decision{"sr_wheel", sr_of("wheel", terrain), Comparator::Below, sr_of(legged, terrain), 0, "", ""}, plan.energy_reason, kSrcEnergy));
    }
  for (const std::string mode : {"wheel", "rhex", "swheg"}) {
    if (!by.count({mode, "flat"}) || !by.count({mode, "grass"}) || !by.count({mode, "pebbles"})) continue;
    const double rough = std::min(sr_of(mode, "grass"), sr_of(mode, "pebbles"));
    out.claims.push_back(bound_claim(
        "swhegpro.sim.sr." + mode + ".flat_lowest", "MuJoCo, " + mode + " mode: SR on flat ground below grass and pebbles",
        "it is more energy efficient while traversing flat ground compared to grass and pebbles",
        Decision{"sr_flat", sr_of(mode, "flat"), Comparator::Below, std::isfinite(sr_of(mode, "grass")) && std::isfinite(sr_of(mode, "pebbles")) ? rough : NAN,
                 0, "", ""},
        plan.energy_reason, kSrcEnergy, {{"sr_grass", io::number_or_null(sr_of(mode, "grass"))}, {"sr_pebbles", io::number_or_null(sr_of(mode, "pebbles"))}}));
  }
}

/// J(t) over the smoothness window for the figures: every run of modules, flat, uneven and stairs.
nlohmann::json series_of(const ProPlan& plan, const ProBatch& b) {
  std::vector<std::size_t> jobs;
  for (const auto& c : plan.modules) jobs.insert(jobs.end(), {c.four, c.six});
  for (const auto& f : plan.flat) jobs.push_back(f.second);
  jobs.push_back(plan.flat_wheel);
  jobs.push_back(plan.uneven_wheel);
  for (const auto& u : plan.uneven) jobs.push_back(u.second);
  for (const auto& s : plan.stairs) jobs.insert(jobs.end(), {s.rhex, s.swheg});
  std::vector<std::size_t> seen;
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t j : jobs) {
    if (std::find(seen.begin(), seen.end(), j) != seen.end() || b.at(j).series.is_null()) continue;
    seen.push_back(j);
    const ProJob& job = b.job(j);
    out.push_back({{"mode", sim::pro_mode_name(job.mode)}, {"gait", job.mode == sim::ProMode::Wheel ? nlohmann::json(nullptr) : nlohmann::json(job.gait)},
                   {"modules", job.modules}, {"terrain", job.terrain}, {"dt_s", b.at(j).series["dt_s"]}, {"J_deg", b.at(j).series["J_deg"]}});
  }
  return out;
}

}  // namespace

// Paper, "Wheels Number Selection", "SWhegPro Performance" (motion smoothness, stair test,
// comprehensive experiment) and the energy table, redone in MuJoCo (notes section 18).
StudyOutput run_swhegpro_sim_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"duration_s", "speed_m_s", "modules", "flat", "uneven", "stairs", "step", "loads", "pro3_modules", "energy"});
  const Robot robot = study_robot(ctx, "swhegpro");
  if (!robot.pro || !robot.dynamics || !robot.dynamics->rim_modules) p.fail("the study needs a SWhegPro robot with dynamics/rim_modules");
  ProPlan plan;
  plan.duration = p.at("duration_s").number_in(1.0, sim::kProMaxDuration_s);
  plan.speed = p.at("speed_m_s").number_in(sim::min_pro_speed_m_s(robot), sim::kProMaxSpeed_m_s);
  ProBatch batch;
  parse_modules_flat_uneven(p, plan, batch);
  parse_stairs_step_loads(p, plan, batch);
  parse_pro3_energy(p, ctx, robot, plan, batch);

  // Both cores, each task taken when one is free, the longest first: the step scans (each a
  // few sequential runs), the two SWhegPro3 climbs, then every listed run.
  struct Task {
    std::optional<StepScan> scan;
    std::optional<Pro3SimPoint> pro3;
    std::optional<ProPoint> point;
  };
  const std::size_t n_scan = plan.step_modes.size(), n_pro3 = plan.pro3_modules.size();
  auto tasks = parallel_map<Task>(n_scan + n_pro3 + batch.size(), [&](std::size_t t) {
    Task r;
    if (t < n_scan)
      r.scan = scan_step(robot, plan.step_modes[t], plan.step_gait, plan.step_lo, plan.step_hi, plan.step_res, plan.speed, plan.step_duration);
    else if (t < n_scan + n_pro3)
      r.pro3 = run_pro3(*plan.pro3, plan.pro3_modules[t - n_scan], plan.pro3_stair);
    else
      r.point = run_pro_job(robot, batch.job(t - n_scan - n_pro3));
    return r;
  });
  std::vector<StepScan> scans;
  std::vector<Pro3SimPoint> pro3;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (t < n_scan) scans.push_back(std::move(*tasks[t].scan));
    else if (t < n_scan + n_pro3) pro3.push_back(std::move(*tasks[t].pro3));
    else batch.set(t - n_scan - n_pro3, std::move(*tasks[t].point));
  }
  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["mujoco_version"] = sim::mujoco_version_string();
  std::size_t step_runs = 0;
  for (const auto& s : scans) step_runs += s.runs.size();
  out.result["simulations"] = batch.size() + step_runs + pro3.size();
  claims_smoothness(plan, batch, out);
  claims_stairs_step(plan, batch, scans, out);
  claims_loads_pro3(plan, batch, pro3, out);
  claims_energy(plan, batch, out);
  out.result["J_series"] = series_of(plan, batch);
  return out;
}

}  // namespace wheelleg
