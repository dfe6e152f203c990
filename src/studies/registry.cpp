#include <algorithm>
#include <filesystem>

#include "wheelleg/design/report.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/studies/foundation_studies.hpp"
#include "wheelleg/studies/climb_verdict_study.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"
#include "wheelleg/studies/rod_length_study.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"
#include "wheelleg/studies/sim_studies.hpp"
#include "wheelleg/studies/swhegpro_sim_studies.hpp"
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
      {"swhegpro_sim", "SWhegPro MuJoCo runs: four or six modules, modes on flat and uneven ground, stairs, step height, loads, SR", &run_swhegpro_sim_study},
      {"design", "design optimisation over a stair population (NLopt global + local, Pareto front)", &design::run_design_study},
  };
  return studies;
}

std::string paper_problem_like(const nlohmann::json& doc) {
  if (!doc.is_object()) return "";
  for (const auto& path : builtin_files_under("problems/")) {
    const auto b = io::parse_json_text(builtin_file_or_throw(path), path);
    if (b.value("compare_with_paper", false) && b.value("study", "") == doc.value("study", "") &&
        b.value("robot", "") == doc.value("robot", "") && b.value("parameters", nlohmann::json()) == doc.value("parameters", nlohmann::json()))
      return path.substr(std::string("problems/").size(), path.size() - std::string("problems/.json").size());
  }
  return "";
}

std::vector<BuiltinProblem> builtin_problems() {
  std::vector<BuiltinProblem> list;
  for (const auto& path : builtin_files_under("problems/")) {
    const auto b = io::parse_json_text(builtin_file_or_throw(path), path);
    BuiltinProblem p;
    p.name = path.substr(std::string("problems/").size(), path.size() - std::string("problems/.json").size());
    p.study = b.value("study", "");
    p.robot = b.value("robot", "");
    p.compare_with_paper = b.value("compare_with_paper", false);
    p.description = b.value("description", "");
    list.push_back(p);
  }
  return list;
}

namespace {
double stair_size_at(const io::JsonNode& n, const char* what, double lo, double hi) {
  const double v = n.number();
  if (!(v >= lo && v <= hi))
    n.fail_expected(std::string(what) + " in [" + io::format_number(lo) + ", " + io::format_number(hi) + "] mm (" +
                    kStairLimitsReason + ")");
  return v;
}
}  // namespace

double problem_stair_tread(const io::JsonNode& n) { return stair_size_at(n, "a stair tread", kMinStairTread_mm, kMaxStairTread_mm); }
double problem_stair_riser(const io::JsonNode& n) { return stair_size_at(n, "a stair riser", kMinStairRiser_mm, kMaxStairRiser_mm); }

std::vector<ProblemStair> parse_problem_stairs(const io::JsonNode& list) {
  if (list.size() > kMaxProblemListEntries) list.fail_expected("at most " + std::to_string(kMaxProblemListEntries) + " stairs");
  std::vector<ProblemStair> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto s = list.at(i);
    s.only_keys({"id", "tread_mm", "riser_mm"});
    ProblemStair st{s.at("id").string(), problem_stair_tread(s.at("tread_mm")), problem_stair_riser(s.at("riser_mm"))};
    for (const auto& o : out)
      if (o.id == st.id) s.at("id").fail_expected("an id no other stair of the list has");
    out.push_back(st);
  }
  return out;
}

Robot study_robot(const StudyContext& ctx, const std::string& default_name) {
  if (ctx.robot) return *ctx.robot;
  return io::load_robot(default_name);
}

StudyOutput run_problem(const nlohmann::json& doc, const std::string& file,
                        const std::string& base_dir, const std::string& out_dir) {
  io::JsonNode root(doc, file);
  root.only_keys({"schema", "study", "description", "robot", "compare_with_paper", "parameters"});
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
  // Every key of the file is read before the study starts (each runner parses its whole
  // "parameters" before its first computation, docs/hardening.md).
  const bool asked = root.has("compare_with_paper") && root.at("compare_with_paper").boolean();
  StudyContext ctx;
  ctx.problem_file = file;
  ctx.out_dir = out_dir;
  if (root.has("robot")) {
    ctx.robot = io::load_robot_named_at(root.at("robot"), base_dir);
  }
  StudyOutput out = info->run(root.at("parameters"), ctx);
  // Paper verdicts only where the paper's numbers belong: the problem asks for them, and its
  // study, robot and parameters are those of a built-in paper problem.
  if (!asked) {
    out.claims.clear();
    out.paper_comparison = "not requested (the problem file has no \"compare_with_paper\": true)";
  } else if (const std::string paper = paper_problem_like(doc); paper.empty()) {
    out.claims.clear();
    out.paper_comparison = "not applicable: the study, robot or parameters differ from every built-in paper "
                           "problem, and the paper's numbers belong to those inputs";
  } else {
    out.compared_with_paper = true;
    out.paper_comparison = "compared with the paper (inputs of the built-in problem " + paper + ")";
  }
  return out;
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
  std::vector<std::string> names;
  for (const auto& p : builtin_problems()) names.push_back(p.name);
  // "problems/swhegpro_energy.json" typed outside the repository: the built-in of that name.
  const std::string stem = std::filesystem::path(path_or_name).stem().string();
  std::string hint;
  if (std::find(names.begin(), names.end(), stem) != names.end() && stem != path_or_name)
    hint = "; the built-in problem \"" + stem + "\" runs from any directory as `wheelleg run " + stem + "`";
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("PROBLEM: \"" + path_or_name + "\" is neither a readable file nor a built-in problem name" +
                   (hint.empty() ? " (built-in problems: " + known + "; `wheelleg problems` lists them)" : hint));
}

}  // namespace wheelleg
