#include <filesystem>

#include "wheelleg/design/report.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/studies/foundation_studies.hpp"
#include "wheelleg/studies/climb_verdict_study.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/studies/sim_studies.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

const std::vector<StudyInfo>& study_registry() {
  static const std::vector<StudyInfo> studies = {
      {"stair_taxonomy", "stair slopes and A/B/C types", &run_stair_taxonomy_study},
      {"specific_resistance", "specific resistance SR = P / (M g v)", &run_specific_resistance_study},
      {"max_load", "theoretical maximum load L_m = N F / g - M", &run_max_load_study},
      {"differential_drive", "wheeled-mode joint speeds and turning radius", &run_drive_study},
      {"gait_phases", "leg phase offsets of the legged gaits", &run_gait_phase_study},
      {"pro3_wheelbase", "SWhegPro3 wheelbase RMSE sweep, phase difference, spoke-riser check", &run_pro3_wheelbase_study},
      {"pro3_max_step", "SWhegPro3 geometric highest single step", &run_pro3_max_step_study},
      {"rod_length", "SWhegPro3 optimal push-rod extension T(x) = T_Aim per stair", &run_rod_length_study},
      {"pro3_climb", "SWhegPro3 climb verdicts on the paper's stairs and the A/B/C ranges (friction model)", &run_pro3_climb_study},
      {"rim_mapping", "SWhegPro push-rod -> rim-angle mapping, linear fit, S-leg radii", &run_rim_mapping_study},
      {"rim_compliance", "SWhegPro rim-compliance maximisation (NLopt, multistart)", &run_rim_compliance_study},
      {"sim_stairs", "SWhegPro3 MuJoCo stair climbs: wheelbase, A1/A2 D_bar and DeltaJ_bar, B1", &run_sim_stairs_study},
      {"design", "design optimisation over a stair population (NLopt global + local, Pareto front)", &design::run_design_study},
  };
  return studies;
}

Robot study_robot(const StudyContext& ctx, const std::string& default_name) {
  if (ctx.robot) return *ctx.robot;
  return io::load_robot(default_name);
}

StudyOutput run_problem(const nlohmann::json& doc, const std::string& file,
                        const std::string& base_dir, const std::string& out_dir) {
  io::JsonNode root(doc, file);
  root.only_keys({"schema", "study", "description", "robot", "parameters"});
  root.at("schema").string_of({"wheelleg.problem/1"});
  if (root.has("description")) root.at("description").string();
  const std::string type = root.at("study").string();
  const StudyInfo* info = nullptr;
  for (const auto& s : study_registry()) {
    if (type == s.type) info = &s;
  }
  if (!info) {
    std::string known;
    for (const auto& s : study_registry()) known += (known.empty() ? "" : ", ") + std::string(s.type);
    root.at("study").fail_expected("a known study type (" + known + ")");
  }
  StudyContext ctx;
  ctx.problem_file = file;
  ctx.out_dir = out_dir;
  if (root.has("robot")) {
    std::string r = root.at("robot").string();
    bool builtin = false;
    for (const auto& n : io::builtin_robot_names()) builtin = builtin || n == r;
    if (!builtin && !base_dir.empty() && std::filesystem::path(r).is_relative())
      r = (std::filesystem::path(base_dir) / r).string();
    try {
      ctx.robot = io::load_robot(r);
    } catch (const InputError& e) {
      root.at("robot").fail(e.what());
    }
  }
  return info->run(root.at("parameters"), ctx);
}

StudyOutput run_problem_file(const std::string& path_or_name, const std::string& out_dir) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path_or_name, ec)) {
    auto text = io::read_text_file(path_or_name);
    auto doc = io::parse_json_text(text, path_or_name);
    return run_problem(doc, path_or_name,
                       std::filesystem::path(path_or_name).parent_path().string(), out_dir);
  }
  std::string builtin = "problems/" + path_or_name + ".json";
  if (auto text = builtin_file(builtin)) {
    return run_problem(io::parse_json_text(*text, builtin), builtin, "", out_dir);
  }
  throw InputError("PROBLEM: \"" + path_or_name +
                   "\" is neither a readable file nor a built-in problem name");
}

}  // namespace wheelleg
