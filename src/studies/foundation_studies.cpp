#include "wheelleg/studies/foundation_studies.hpp"

#include <cmath>

#include "paper_sources.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/closed_forms.hpp"
#include "wheelleg/models/gait.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg {

namespace {
const nlohmann::json* find_by_id(const nlohmann::json& list, const std::string& id) {
  for (const auto& e : list) {
    if (e.value("id", "") == id) return &e;
  }
  return nullptr;
}
}  // namespace

StudyOutput run_stair_taxonomy_study(const io::JsonNode& p, const StudyContext&) {
  p.only_keys({"stairs"});
  const std::vector<ProblemStair> stairs = parse_problem_stairs(p.at("stairs"));
  StudyOutput out;
  out.result["stairs"] = nlohmann::json::array();
  const auto& paper = paper_data("stair_cases").at("stairs");
  for (const ProblemStair& s : stairs) {
    const std::string& id = s.id;
    Stair st{s.tread_mm, s.riser_mm};
    const double slope_deg = rad_to_deg(stair_slope_rad(st));
    const std::string type = to_string(classify_stair(st));
    out.result["stairs"].push_back(
        {{"id", id}, {"tread_mm", st.tread_mm}, {"riser_mm", st.riser_mm},
         {"slope_deg", slope_deg}, {"type", type}});
    if (const auto* ref = find_by_id(paper, id)) {
      out.claims.push_back(numeric_claim("stair.slope." + id,
                                         "slope atan(H/L) of stair " + id,
                                         ref->at("slope_deg").get<double>(), slope_deg, 0.025,
                                         "deg", "the table prints slopes to 0.01 deg; A1 is 0.02 deg off atan(165/260) (paper-notes section 1)",
                                         paper_source::kStairTable));
      // The boundary rules were chosen to keep the table's labels (paper-notes section 2),
      // so this restates an input.
      const std::string paper_type = ref->at("type").get<std::string>();
      out.claims.push_back(consistency(boolean_claim(
          "stair.type." + id, "A/B/C type of stair " + id, "type " + paper_type, true,
          flag_decision("type_equals_paper", type == paper_type,
                        "classified " + type + " from tread " + io::format_number(st.tread_mm) + " mm, riser " +
                            io::format_number(st.riser_mm) + " mm under the boundary rules of paper-notes section 2"),
          "the boundary rules put shared edges where the paper's table puts them", paper_source::kStairTable,
          {{"computed_type", type}, {"paper_type", paper_type}})));
    }
  }
  return out;
}

StudyOutput run_specific_resistance_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"runs"});
  // The whole list first (the CLI's bounds: a power in [1e-6, 1e5] W, a speed in [1e-6, 100] m/s).
  struct Run {
    std::string id;
    double power_w, v;
  };
  std::vector<Run> list;
  const auto runs = p.at("runs");
  if (runs.size() > kMaxProblemListEntries) runs.fail_expected("at most " + std::to_string(kMaxProblemListEntries) + " runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto r = runs.at(i);
    r.only_keys({"id", "power_w", "velocity_m_s"});
    list.push_back({r.at("id").string(), r.at("power_w").number_in(1e-6, 1e5), r.at("velocity_m_s").number_in(1e-6, 100)});
  }
  const Robot robot = study_robot(ctx, "swhegpro");
  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["mass_kg"] = robot.specs.total_mass_kg;
  out.result["runs"] = nlohmann::json::array();
  const auto& paper = paper_data("velocity_energy").at("runs");
  for (const Run& run : list) {
    const std::string& id = run.id;
    const double power_w = run.power_w, v = run.v;
    const double sr = specific_resistance(power_w, robot.specs.total_mass_kg, v);
    out.result["runs"].push_back(
        {{"id", id}, {"power_w", power_w}, {"velocity_m_s", v}, {"specific_resistance", sr}});
    if (const auto* ref = find_by_id(paper, id)) {
      out.claims.push_back(numeric_claim("sr." + id, "specific resistance P / (m g v), " + id,
                                         ref->at("sr").get<double>(), sr, 0.002, "",
                                         "the table's inputs are rounded to 3 decimals; that moves SR by < 0.002",
                                         paper_source::kPowerTable));
    }
  }
  return out;
}

StudyOutput run_max_load_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({});
  const Robot robot = study_robot(ctx, "swhegpro");
  const double load = theoretical_max_load_kg(robot.specs.drive_motor_count,
                                              robot.drive.push_rod_force_n,
                                              robot.specs.total_mass_kg);
  StudyOutput out;
  out.result = {{"robot", robot.name},
                {"module_count", robot.specs.drive_motor_count},
                {"push_rod_force_n", robot.drive.push_rod_force_n},
                {"mass_kg", robot.specs.total_mass_kg},
                {"max_load_kg", load}};
  const auto& ref = paper_data("claims").at("swhegpro_theoretical_max_load_kg");
  if (robot.name == "swhegpro") {
    out.claims.push_back(numeric_claim("load.max.swhegpro",
                                       "theoretical maximum load N F / g - M of SWhegPro",
                                       ref.at("value").get<double>(), load, 1.0, "kg",
                                       "the paper writes \"approximately 26 kg\"; 1 kg is the resolution of that statement",
                                       ref.at("source").get<std::string>()));
  }
  return out;
}

StudyOutput run_drive_study(const io::JsonNode& p, const StudyContext& ctx) {
  p.only_keys({"commands"});
  // The whole list first. A yaw rate is 0 or at least 1e-6 rad/s in magnitude (as `drive`).
  std::vector<std::pair<double, double>> list;
  const auto cmds = p.at("commands");
  if (cmds.size() > kMaxProblemListEntries) cmds.fail_expected("at most " + std::to_string(kMaxProblemListEntries) + " commands");
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    auto c = cmds.at(i);
    c.only_keys({"v_m_s", "omega_rad_s"});
    const double v = c.at("v_m_s").number_in(-100, 100);
    const double w = c.at("omega_rad_s").number_in(-100, 100);
    if (w != 0 && std::fabs(w) < 1e-6) c.at("omega_rad_s").fail_expected("0 or a yaw rate of at least 1e-6 rad/s in magnitude");
    list.emplace_back(v, w);
  }
  const Robot robot = study_robot(ctx, "swhegpro");
  StudyOutput out;
  out.result["robot"] = robot.name;
  out.result["track_m"] = robot.specs.leg_to_leg_mm / 1000.0;
  out.result["wheel_radius_m"] = robot.specs.rim_radius_mm / 1000.0;
  out.result["commands"] = nlohmann::json::array();
  for (const auto& [v, w] : list) {
    auto d = differential_drive(v, w, robot.specs.leg_to_leg_mm / 1000.0,
                                robot.specs.rim_radius_mm / 1000.0, robot.drive.reduction_ratio,
                                robot.drive.belt_ratio);
    out.result["commands"].push_back(
        {{"v_m_s", v},
         {"omega_rad_s", w},
         {"left_wheel_rad_s", d.left_wheel_rad_s},
         {"right_wheel_rad_s", d.right_wheel_rad_s},
         {"left_motor_rad_s", d.left_motor_rad_s},
         {"right_motor_rad_s", d.right_motor_rad_s},
         {"turning_radius_m", d.turning_radius_m ? nlohmann::json(*d.turning_radius_m)
                                                 : nlohmann::json(nullptr)}});
  }
  return out;
}

StudyOutput run_gait_phase_study(const io::JsonNode& p, const StudyContext&) {
  p.only_keys({"gaits"});
  std::vector<std::pair<std::string, WaveGait>> list;
  const auto gaits = p.at("gaits");
  if (gaits.size() > kMaxProblemListEntries) gaits.fail_expected("at most " + std::to_string(kMaxProblemListEntries) + " gaits");
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    auto g = gaits.at(i);
    g.only_keys({"name", "leg_step_cycles", "side_offset_cycles"});
    list.emplace_back(g.at("name").string(),
                      WaveGait{g.at("leg_step_cycles").number_in(0, 1), g.at("side_offset_cycles").number_in(0, 1)});
  }
  StudyOutput out;
  const auto& paper = paper_data("gait_phases").at("gaits");
  for (const auto& [name, wg] : list) {
    auto phases = wave_gait_phases(wg);
    nlohmann::json row = nlohmann::json::object();
    for (std::size_t k = 0; k < phases.size(); ++k) {
      row[kLegNames[k]] = phases[k];
      if (paper.contains(name)) {
        // The gait parameters of the problem file are read off the same table: a
        // consistency check of the wave-gait formula, not a reproduction.
        out.claims.push_back(consistency(numeric_claim(
            "gait." + name + "." + kLegNames[k],
            std::string("phase offset of leg ") + kLegNames[k] + " in the " + name + " gait",
            paper.at(name).at(kLegNames[k]).get<double>(), phases[k], 1e-9, "T_c",
            "exact fractions of the cycle; 1e-9 T_c allows floating-point rounding only",
            "Table 'Phase Diagram'")));
      }
    }
    out.result[name] = row;
  }
  return out;
}

}  // namespace wheelleg
