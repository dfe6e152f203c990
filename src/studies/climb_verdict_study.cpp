// Study "pro3_climb" (see climb_verdict_study.hpp).
#include "wheelleg/studies/climb_verdict_study.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "paper_sources.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/parallel.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"
#include "wheelleg/units.hpp"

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

/// One robot (one spoke reading) with what its climbs need: the climbable stroke and T_Aim's x*.
struct Setup {
  Robot robot;
  ClimbableStroke stroke;
  SpanInverse inv;
  Setup(const Robot& r, const Pro3Interval& iv) : robot(r), stroke(climbable_stroke(r)), inv(*r.pro3, iv) {}
  double t_aim_x(double L, double H) const {
    RodStatus st;
    return std::clamp(inv.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm);
  }
  bool climbs(double L, double H, double x) const {
    return climb_at(robot, L, H, x, ContactModel::Friction, std::nullopt, ClimbDetail::VerdictOk).verdict() == "ok";
  }
};

/// A paper stair climbed fully opened and at T_Aim.
struct StairRun {
  ClimbResult open, aim;
  double x_aim = 0;
};

/// The shrink ratio Delta-J fully opened over Delta-J at T_Aim (NaN unless both settle).
struct Shrink {
  PitchMetrics open, aim;
  double ratio = NAN;
};
Shrink shrink_of(const StairRun& r, double W) {
  Shrink s{pitch_metrics(r.open, W), pitch_metrics(r.aim, W)};
  if (s.open.available && s.aim.available && s.aim.delta_J_deg > 0) s.ratio = s.open.delta_J_deg / s.aim.delta_J_deg;
  return s;
}


/// Climbable fractions of one range, fully opened and at T_Aim: every stair climbed (verdict
/// only) on both cores; where x* is the full stroke the fully opened verdict serves both.
struct RangeMaps {
  std::vector<char> open, aim;
  double open_fraction = 0, aim_fraction = 0;
};
RangeMaps range_maps(const Setup& s, const Range& g) {
  const auto st = g.stairs();
  std::vector<double> x_aim(st.size());
  for (std::size_t i = 0; i < st.size(); ++i) x_aim[i] = s.t_aim_x(st[i].first, st[i].second);
  const double x_open = s.stroke.hi_mm;
  // Tasks: every stair fully opened, then each stair whose x* is not the full stroke at x*.
  std::vector<std::size_t> aim_tasks;
  for (std::size_t i = 0; i < st.size(); ++i)
    if (x_aim[i] != x_open) aim_tasks.push_back(i);
  const auto v = parallel_map<char>(st.size() + aim_tasks.size(), [&](std::size_t t) {
    const bool open = t < st.size();
    const std::size_t i = open ? t : aim_tasks[t - st.size()];
    return static_cast<char>(s.climbs(st[i].first, st[i].second, open ? x_open : x_aim[i]));
  });
  RangeMaps m;
  m.open.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(st.size()));
  m.aim = m.open;
  for (std::size_t j = 0; j < aim_tasks.size(); ++j) m.aim[aim_tasks[j]] = v[st.size() + j];
  auto frac = [](const std::vector<char>& ok) {
    std::size_t n = 0;
    for (char c : ok) n += c ? 1 : 0;
    return ok.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(ok.size());
  };
  m.open_fraction = frac(m.open);
  m.aim_fraction = frac(m.aim);
  return m;
}
std::size_t count(const std::vector<char>& v) { return static_cast<std::size_t>(std::count(v.begin(), v.end(), 1)); }

/// The paper's stairs (id -> tread, riser), in the problem file's order.
struct PaperStairs {
  std::vector<std::string> ids;
  std::map<std::string, std::pair<double, double>> at;
};

/// The paper stairs' outcomes and the range fractions under one spoke reading (the readings
/// comparison and the arc-placement sensitivity): compact rows, no claims.
nlohmann::json reading_row(const Setup& s, const PaperStairs& ps, const std::vector<std::string>& shrink_ids,
                           const std::map<std::string, Range>& ranges, double W) {
  const Pro3Linkage& k = *s.robot.pro3;
  const Pro3Wheel open = make_pro3_wheel(k, s.stroke.hi_mm), closed = make_pro3_closed_wheel(k);
  nlohmann::json j = {{"reading", k.reading.name},
                      {"kind", to_string(k.reading.kind)},
                      {"closed_max_radius_mm", closed.max_radius_mm},
                      {"fully_opened_max_radius_mm", open.max_radius_mm},
                      {"fully_opened_tip_radius_mm", open.tip_radius_mm}};
  if (k.reading.kind == SpokeReadingKind::PivotedArc) j["arc_root_from_pivot_deg"] = rad_to_deg(k.reading.arc_root_from_pivot_rad);
  else j["spoke_offset_mm"] = k.reading.spoke_offset_mm;
  const auto runs = parallel_map<StairRun>(ps.ids.size(), [&](std::size_t i) {
    const auto [L, H] = ps.at.at(ps.ids[i]);
    StairRun r;
    r.x_aim = s.t_aim_x(L, H);
    r.open = climb_at(s.robot, L, H, s.stroke.hi_mm);
    r.aim = climb_at(s.robot, L, H, r.x_aim);
    return r;
  });
  nlohmann::json st = nlohmann::json::object();
  for (std::size_t i = 0; i < ps.ids.size(); ++i) {
    const Shrink sh = shrink_of(runs[i], W);
    st[ps.ids[i]] = {{"fully_opened", runs[i].open.verdict()},
                     {"t_aim", runs[i].aim.verdict()},
                     {"x_aim_mm", runs[i].x_aim},
                     {"delta_J_fully_opened_deg", sh.open.available ? nlohmann::json(sh.open.delta_J_deg) : nlohmann::json(nullptr)},
                     {"delta_J_t_aim_deg", sh.aim.available ? nlohmann::json(sh.aim.delta_J_deg) : nlohmann::json(nullptr)}};
  }
  j["stairs"] = st;
  nlohmann::json ratios = nlohmann::json::object();
  for (const auto& id : shrink_ids)
    for (std::size_t i = 0; i < ps.ids.size(); ++i)
      if (ps.ids[i] == id) ratios[id] = io::number_or_null(shrink_of(runs[i], W).ratio);
  j["shrink_ratio"] = ratios;
  nlohmann::json fr = nlohmann::json::object();
  for (const auto& [name, g] : ranges) {
    const RangeMaps m = range_maps(s, g);
    fr[name] = {{"step_mm", g.step}, {"stairs", m.open.size()}, {"fully_opened", m.open_fraction}, {"t_aim", m.aim_fraction}};
  }
  j["climbable_fraction"] = fr;
  return j;
}

/// The wheel's radii against the specification table (claims wheel.spec.*).
void wheel_radius_claims(const Robot& robot, double tol_mm, StudyOutput& out) {
  const Pro3Linkage& k = *robot.pro3;
  const Pro3Wheel closed = make_pro3_closed_wheel(k), open = make_pro3_wheel(k, k.stroke_max_mm);
  out.result["wheel"] = {{"spoke_reading", k.reading.name},
                         {"closed", pro3_wheel_json(closed)},
                         {"fully_opened", pro3_wheel_json(open)},
                         {"fully_opened_extension_mm", k.stroke_max_mm}};
  const std::string why = "the table prints 0.12 m and 0.22 m (two significant digits): within half a unit of the last "
                          "digit, " + io::format_number(tol_mm) + " mm (wheel_radius_tolerance_mm of the problem file)";
  out.claims.push_back(numeric_claim("wheel.spec.rim_radius",
                                     "largest radius of the closed wheel (wheel mode) under the spoke reading " + k.reading.name,
                                     robot.specs.rim_radius_mm, closed.max_radius_mm, tol_mm, "mm", why, paper_source::kSpecTable));
  out.claims.push_back(numeric_claim("wheel.spec.max_radius",
                                     "largest radius of the fully opened wheel (x = " + io::format_number(k.stroke_max_mm) +
                                         " mm, the assumed stroke's end) under the spoke reading " + k.reading.name,
                                     robot.specs.max_radius_mm, open.max_radius_mm, tol_mm, "mm", why, paper_source::kSpecTable));
}

/// Claims on the paper stairs: climb.fully_opened.*, climb.t_aim.*, climb.unstable.*, climb.shrink.*.
void paper_stair_claims(const io::JsonNode& p, const std::map<std::string, const StairRun*>& run_of, double W,
                        StudyOutput& out) {
  auto need = [&](const std::string& id, const io::JsonNode& where) -> const StairRun& {
    if (!run_of.count(id)) where.fail_expected("an id listed in /stairs");
    return *run_of.at(id);
  };
  auto list = [&](const char* key) {
    std::vector<std::pair<std::string, io::JsonNode>> v;
    if (!p.has(key)) return v;
    const auto n = p.at(key);
    for (std::size_t i = 0; i < n.size(); ++i) v.emplace_back(n.at(i).string(), n.at(i));
    return v;
  };
  const auto& ref = paper_data("claims").at("swhegpro3_climbed_stairs");
  const std::string src = ref.at("source").get<std::string>();
  const std::string verdict_reason = "the friction climb model's verdict (paper-notes section 15): the hub reaches the "
                                     "landing and settles into a periodic gait";
  for (const auto& [id, node] : list("fully_opened")) {
    const StairRun& r = need(id, node);
    out.claims.push_back(boolean_claim("climb.fully_opened." + id, "the fully opened wheel climbs " + id + " and settles into a periodic gait",
                                       "the robot climbs " + id + " (field and simulation)", true, climb_decision(r.open),
                                       verdict_reason, src));
  }
  for (const auto& [id, node] : list("t_aim")) {
    const StairRun& r = need(id, node);
    out.claims.push_back(boolean_claim("climb.t_aim." + id,
                                       "at the paper's T_Aim extension (" + io::format_number(r.x_aim, 5) + " mm) the wheel climbs " + id,
                                       "the robot climbs " + id + " with the wheel shrunk to T_Aim (simulation)", true,
                                       climb_decision(r.aim), verdict_reason, paper_source::kVerification));
  }
  for (const auto& [id, node] : list("unstable")) {
    const StairRun& r = need(id, node);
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
  for (const auto& [id, node] : list("unstable_low")) {
    const StairRun& r = need(id, node);
    out.claims.push_back(boolean_claim("climb.unstable." + id, "the fully opened wheel does not settle into a periodic climb on " + id,
                                       "a fully opened wheel climbing a low stair such as " + id + " is unstable, the case the shrink is for",
                                       false, climb_decision(r.open), verdict_reason,
                                       "section 'Wheel Module Control', Fig. 'Kinematic Mapping of Pro3'(a)",
                                       drift_details(r.open)));
  }
  const double ratio_min = p.at("shrink_ratio_min").number_in(0.0, 100.0);
  for (const auto& [id, node] : list("shrink")) {
    const StairRun& r = need(id, node);
    const Shrink sh = shrink_of(r, W);
    const bool both = std::isfinite(sh.ratio);
    nlohmann::json details = {{"fully_opened", r.open.verdict()}, {"t_aim", r.aim.verdict()}};
    if (both) {
      details["delta_J_fully_opened_deg"] = sh.open.delta_J_deg;
      details["delta_J_t_aim_deg"] = sh.aim.delta_J_deg;
    }
    out.claims.push_back(bound_claim(
        "climb.shrink." + id,
        "Delta-J of the body pitch (kinematic, wheelbase " + std::to_string(static_cast<int>(W)) +
            " mm) fully opened over that at T_Aim, at least " + io::format_number(ratio_min),
        "the optimal shrink wheel improves smoothness by more than 300 %",
        Decision{"delta_J_ratio_fully_opened_to_t_aim", sh.ratio, Comparator::AtLeast, ratio_min, 0, "",
                 both ? "Delta-J " + io::format_number(sh.open.delta_J_deg, 4) + " deg fully opened, " +
                            io::format_number(sh.aim.delta_J_deg, 4) + " deg at T_Aim"
                      : "needs both climbs (fully opened: " + r.open.verdict() + ", T_Aim: " + r.aim.verdict() + ")"},
        "shrink_ratio_min of the problem file: '>300 %' read as a ratio of 3 (the paper's own C1 numbers give 2.87)",
        paper_source::kVerification, details));
  }
}

/// One entry of the problem file's fraction_claims, read before any climb.
struct FractionClaimSpec {
  std::string range, extension;
  bool at_least = true;
  double bound = 0;
  std::size_t index = 0;
};
std::vector<FractionClaimSpec> parse_fraction_claims(const io::JsonNode& p) {
  std::vector<FractionClaimSpec> v;
  const auto fc = p.at("fraction_claims");
  if (fc.size() > 12) fc.fail_expected("at most 12 fraction claims");
  for (std::size_t i = 0; i < fc.size(); ++i) {
    const auto c = fc.at(i);
    c.only_keys({"range", "extension", "at_least", "at_most"});
    FractionClaimSpec sp;
    sp.index = i;
    sp.range = c.at("range").string_of({"A", "B", "C"});
    if (!p.at("ranges").has(sp.range)) c.at("range").fail_expected("a range of /ranges");
    sp.extension = c.at("extension").string_of({"fully_opened", "t_aim"});
    if (c.has("at_least") == c.has("at_most")) c.fail_expected("exactly one of at_least and at_most");
    sp.at_least = c.has("at_least");
    sp.bound = c.at(sp.at_least ? "at_least" : "at_most").number_in(0.0, 1.0);
    v.push_back(sp);
  }
  return v;
}

/// The stair ids of the list `key` (absent: none), each one of /stairs; read before any climb.
std::vector<std::string> stair_ids_of(const io::JsonNode& p, const char* key, const std::vector<ProblemStair>& stairs) {
  std::vector<std::string> v;
  if (!p.has(key)) return v;
  const auto n = p.at(key);
  if (n.size() > kMaxProblemListEntries) n.fail_expected("at most " + std::to_string(kMaxProblemListEntries) + " entries");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string id = n.at(i).string();
    bool known = false;
    for (const auto& st : stairs) known = known || st.id == id;
    if (!known) n.at(i).fail_expected("an id listed in /stairs");
    v.push_back(id);
  }
  return v;
}

/// The A, B, C fractions (default reading): maps, the claims climb.fraction.*, and the
/// objectives' fraction (some seed extension climbs) on a coarser grid.
void fraction_claims(const io::JsonNode& p, const std::vector<FractionClaimSpec>& specs, const Setup& s, StudyOutput& out) {
  auto ranges = p.at("ranges");
  ranges.only_keys({"A", "B", "C"});
  const double seed_step = p.at("objectives_step_mm").number_in(0.5, 100);
  nlohmann::json fr = nlohmann::json::object();
  std::map<std::string, RangeMaps> maps;
  for (const char* name : {"A", "B", "C"}) {
    if (!ranges.has(name)) continue;
    const Range g = parse_range(ranges.at(name));
    const RangeMaps m = range_maps(s, g);
    nlohmann::json fj = {{"tread_mm", {g.t0, g.t1}}, {"riser_mm", {g.r0, g.r1}}, {"step_mm", g.step}};
    fj["fully_opened"] = m.open_fraction;
    fj["fully_opened_map"] = {{"stairs", m.open.size()}, {"climbing", count(m.open)}};
    fj["t_aim"] = m.aim_fraction;
    fj["t_aim_map"] = {{"stairs", m.aim.size()}, {"climbing", count(m.aim)}};
    if (std::string(name) != "A") {
      // clearance / pitch: a stair counts when one of the objective's seed extensions climbs
      // (choose_extension returns "no_climbing_extension" otherwise), on the coarser grid.
      Range gs = g;
      gs.step = seed_step;
      const auto st = gs.stairs();
      const auto any = parallel_map<char>(st.size(), [&](std::size_t i) {
        const auto [L, H] = st[i];
        if (s.climbs(L, H, s.stroke.hi_mm) || s.climbs(L, H, s.t_aim_x(L, H))) return char{1};
        for (int j = 0; j < kPlanStarts; ++j)
          if (s.climbs(L, H, s.stroke.lo_mm + (s.stroke.hi_mm - s.stroke.lo_mm) * (j + 0.5) / kPlanStarts)) return char{1};
        return char{0};
      });
      const double f = st.empty() ? 0.0 : static_cast<double>(count(any)) / static_cast<double>(st.size());
      fj["clearance"] = f;
      fj["pitch"] = f;
      fj["clearance_pitch_map"] = {{"stairs", st.size()}, {"climbing", count(any)}, {"step_mm", seed_step}};
      fj["note"] = "clearance and pitch: stairs on which some extension among the objective's seeds (or full, or T_Aim) "
                   "climbs, on the " + io::format_number(seed_step) + " mm grid";
    }
    fr[name] = fj;
    maps[name] = m;
  }
  out.result["climbable_fraction"] = fr;
  auto fraction_claim = [&](const std::string& range, const std::string& ext, Comparator cmp, double bound,
                            const std::string& statement, const std::string& reason, const char* source) {
    if (!maps.count(range)) p.at("ranges").fail_expected("a range " + range + " for the claim on it");
    const RangeMaps& m = maps.at(range);
    const bool open = ext == "fully_opened";
    const double f = open ? m.open_fraction : m.aim_fraction;
    out.claims.push_back(bound_claim(
        "climb.fraction." + range + "." + ext,
        std::string(open ? "the fully opened wheel" : "the wheel at each stair's T_Aim extension") + " climbs and settles on " +
            (cmp == Comparator::AtLeast ? "at least " : "at most ") + io::format_number(100 * bound) + " % of the " + range +
            " range (" + io::format_number(ranges.at(range).at("step_mm").number_in(0.1, 100)) + " mm grid)",
        statement, Decision{"climbing_fraction_of_" + range + "_range", f, cmp, bound, 0, "", ""}, reason, source,
        {{"stairs", m.open.size()}, {"climbing", count(open ? m.open : m.aim)}}));
  };
  const double frac_min = p.at("climbable_fraction_min").number_in(0.0, 1.0);
  fraction_claim("A", "fully_opened", Comparator::AtLeast, frac_min,
                 "A-type stairs, the most common, are climbed with outstanding performance",
                 "climbable_fraction_min of the problem file: 'outstanding' read as nearly every A stair", paper_source::kSmoothness);
  for (const FractionClaimSpec& c : specs) {
    const std::string& range = c.range;
    const std::string& ext = c.extension;
    const bool least = c.at_least;
    const double bound = c.bound;
    const std::string reason = std::string(least ? "at_least" : "at_most") + " of the problem file's fraction_claims/" +
                               std::to_string(c.index) + " (a labelled reading of the paper's statement)";
    static const std::map<std::string, std::string> statement = {
        {"A.t_aim", "on stairs of 135 mm or higher adjusting the wheel brings no prominent gain: A stairs climb at T_Aim too"},
        {"B.fully_opened", "B stairs are rare, and on B1 the robot is unstable: the spokes are too short"},
        {"B.t_aim", "B stairs are rare, and on B1 the robot is unstable: the spokes are too short"},
        {"C.fully_opened", "a fully opened wheel climbing a low stair is unstable (the case the shrink is for)"},
        {"C.t_aim", "SWhegPro3 adapts to all dimensions of parallel stairs by shrinking its wheel: C stairs climb at T_Aim"},
        {"A.fully_opened", "A-type stairs, the most common, are climbed with outstanding performance"}};
    const std::string key = range + "." + ext;
    const char* source = range == "C" ? "section 'Wheel Module Control' and 'Verification of Transformation Controlling Method'"
                                      : paper_source::kSmoothness;
    fraction_claim(range, ext, least ? Comparator::AtLeast : Comparator::AtMost, bound,
                   statement.count(key) ? statement.at(key) : key, reason, source);
  }
}

}  // namespace

// Sections "Moving Smoothness" and "Verification of Transformation Controlling Method": which
// stairs the robot climbs, fully opened or at T_Aim, and how smoothly (Delta-J of the body);
// table "ROBOT SPECIFICATIONS": the wheel's radii.
StudyOutput run_pro3_climb_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"stairs", "fully_opened", "t_aim", "unstable", "unstable_low", "shrink", "shrink_ratio_min",
               "climbable_fraction_min", "fraction_claims", "ranges", "objectives_step_mm", "wheel_radius_tolerance_mm",
               "reading_step_mm", "arc_root_sensitivity_deg"});
  // Every key first: the climbs below take minutes, a bad value must fail before them.
  (void)p.at("climbable_fraction_min").number_in(0.0, 1.0);
  const double rstep = p.at("reading_step_mm").number_in(0.5, 50);
  (void)p.at("objectives_step_mm").number_in(0.5, 100);
  (void)p.at("shrink_ratio_min").number_in(0.0, 100.0);
  const double radius_tol = p.at("wheel_radius_tolerance_mm").number_in(0.0, 100.0);
  const auto ranges = p.at("ranges");
  ranges.only_keys({"A", "B", "C"});
  std::map<std::string, Range> coarse;  // the ranges on the readings' coarser grid
  for (const auto& name : ranges.keys()) {
    Range g = parse_range(ranges.at(name));
    g.step = rstep;
    if ((g.t1 - g.t0) / g.step * (g.r1 - g.r0) / g.step > 2e4)
      p.at("reading_step_mm").fail_expected("a step giving at most 2e4 stairs over the " + name + " range");
    coarse[name] = g;
  }
  const std::vector<FractionClaimSpec> fraction_specs = parse_fraction_claims(p);
  const std::vector<ProblemStair> stair_list = parse_problem_stairs(p.at("stairs"));
  for (const char* key : {"fully_opened", "t_aim", "unstable", "unstable_low"}) (void)stair_ids_of(p, key, stair_list);
  const std::vector<std::string> shrink_ids = stair_ids_of(p, "shrink", stair_list);
  std::vector<double> arc_roots;
  if (p.has("arc_root_sensitivity_deg")) {
    const auto a = p.at("arc_root_sensitivity_deg");
    if (a.size() > 12) a.fail_expected("at most 12 arc placements");
    for (std::size_t i = 0; i < a.size(); ++i) arc_roots.push_back(a.at(i).number_in(0.0, 90.0));
  }
  const Robot robot = study_robot(ctx, "swhegpro3");
  const Pro3Interval iv = robot_pro3_interval(robot, ctx.problem_file + ": /robot");
  const Setup setup(robot, iv);
  const double W = robot.specs.hip_to_hip_mm;

  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["spoke_reading"] = robot.pro3->reading.name;
  out.result["contact_model"] = "friction";
  out.result["friction_coefficient"] = robot.contact.friction_coefficient;
  out.result["wheelbase_for_pitch_mm"] = W;
  out.result["climbable_stroke_mm"] = {setup.stroke.lo_mm, setup.stroke.hi_mm};
  wheel_radius_claims(robot, radius_tol, out);
  // The paper's stairs, fully opened and at T_Aim.
  PaperStairs ps;
  for (const ProblemStair& st : stair_list) {
    ps.at[st.id] = {st.tread_mm, st.riser_mm};
    ps.ids.push_back(st.id);
  }
  const auto runs = parallel_map<StairRun>(ps.ids.size(), [&](std::size_t i) {
    const auto [L, H] = ps.at.at(ps.ids[i]);
    StairRun r;
    r.x_aim = setup.t_aim_x(L, H);
    r.open = climb_at(robot, L, H, setup.stroke.hi_mm);
    r.aim = climb_at(robot, L, H, r.x_aim);
    return r;
  });
  std::map<std::string, const StairRun*> run_of;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < ps.ids.size(); ++i) {
    run_of[ps.ids[i]] = &runs[i];
    const auto [L, H] = ps.at.at(ps.ids[i]);
    const PitchMetrics po = pitch_metrics(runs[i].open, W), pa = pitch_metrics(runs[i].aim, W);
    rows.push_back({{"id", ps.ids[i]},
                    {"tread_mm", L},
                    {"riser_mm", H},
                    {"type", to_string(classify_stair({L, H}))},
                    {"fully_opened", {{"extension_mm", setup.stroke.hi_mm},
                                      {"climb", climb_verdict_json(verdict_of(runs[i].open))},
                                      {"pitch", pitch_metrics_json(po)}}},
                    {"t_aim", {{"extension_mm", runs[i].x_aim},
                               {"climb", climb_verdict_json(verdict_of(runs[i].aim))},
                               {"pitch", pitch_metrics_json(pa)}}}});
  }
  out.result["stairs"] = rows;
  paper_stair_claims(p, run_of, W, out);
  fraction_claims(p, fraction_specs, setup, out);

  // Every spoke reading of the robot file side by side (coarser grid), and the paper stairs
  // across the pivoted reading's arc placement (an assumption; not claims).
  nlohmann::json rj = nlohmann::json::array();
  for (const auto& sr : robot.pro3->spoke_readings) {
    Robot rr = robot;
    select_spoke_reading(*rr.pro3, sr.name);
    rj.push_back(reading_row(Setup(rr, iv), ps, shrink_ids, coarse, W));
  }
  out.result["spoke_readings"] = rj;
  if (!arc_roots.empty() && robot.pro3->reading.kind == SpokeReadingKind::PivotedArc) {
    nlohmann::json aj = nlohmann::json::array();
    for (double deg : arc_roots) {
      Robot rr = robot;
      rr.pro3->reading.arc_root_from_pivot_rad = deg_to_rad(deg);
      nlohmann::json row = reading_row(Setup(rr, iv), ps, shrink_ids, {}, W);
      row.erase("climbable_fraction");
      aj.push_back(row);
    }
    out.result["arc_root_sensitivity"] = {
        {"note", "The paper stairs' outcomes (friction model, fully opened and at T_Aim) for the pivoted reading with the arc's "
                 "root at each angle from the pivot in the closed wheel. The robot file's value is fixed from theta3; these rows "
                 "show how much the outcomes rest on it. Not claims."},
        {"rows", aj}};
  }
  return out;
}

}  // namespace wheelleg
