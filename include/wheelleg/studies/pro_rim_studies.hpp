#pragma once
/// @file pro_rim_studies.hpp
/// SWhegPro rim studies: the push-rod -> rim-angle mapping with its linear fit and the S-leg
/// numbers ("rim_mapping"), and the rim-compliance maximisation ("rim_compliance").
/// Also the library entry points of `wheelleg rim-angle` and `wheelleg rim ...`.
///
/// Errors: InputError with the file and JSON path for bad problem / design files (bounds
/// with lower > upper, missing or extra keys, a design that cannot be assembled).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/models/pro_rim.hpp"
#include "wheelleg/models/pro_sleg.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/solvers/rim_optimize.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// The robot's triangle (paper frame); throws InputError when the robot has no rim_transform.
RimTriangle rim_triangle(const Robot& robot);
/// The robot's module geometry in the hub frame.
SLegDesign robot_sleg(const Robot& robot);

/// One rod length: {"rod_mm", "joint_mm": [x, y], "theta_trans_deg", "status"}; status is
/// "ok" inside [closed_rod_mm, open_rod_mm], else "outside_stroke". A rod length that cannot
/// be assembled throws InputError naming `flag`.
nlohmann::json rim_angle_at_rod(const Robot& robot, double rod_mm, const std::string& flag);
/// Inverse: {"theta_trans_deg", "rod_mm", "joint_mm", "status"}; an opening outside the
/// mechanism's range throws InputError naming `flag`.
nlohmann::json rod_for_rim_angle(const Robot& robot, double theta_deg, const std::string& flag);

/// Everything `rim optimize|evaluate|tradeoff` needs, read from a "rim_compliance" problem.
struct RimSetup {
  Robot robot;
  RimProblem problem;
  RimDesign paper_design;            ///< paper triangle, opened to reach the problem's max_radius_mm
  RimDesign paper_full_stroke;       ///< paper triangle, opened by the robot's full stroke
  std::vector<double> tradeoff_limits_mm;
  std::vector<std::uint64_t> tradeoff_seeds;
  std::string problem_file;
};
/// Reads a problem file (or the built-in "swhegpro_rim" when `path` is empty or names it).
RimSetup load_rim_setup(const std::string& path);
/// Parses the "parameters" of a rim_compliance problem.
RimSetup parse_rim_setup(const io::JsonNode& parameters, const Robot& robot);
/// A design object {"centre_rod_mm", "rod_base_x_mm", "rod_base_y_mm", "open_angle_deg"};
/// strict keys. Assemblability is checked by rim_evaluate_json().
RimDesign parse_rim_design(const io::JsonNode& node);
nlohmann::json rim_design_json(const RimDesign& d);
nlohmann::json rim_evaluation_json(const RimEvaluation& e);

/// `rim optimize`: {"design", "objective_mm", "feasible", "constraints",
/// "paper_design_evaluation", "solver": {"algorithm", "evaluations", "status", "starts"}}.
nlohmann::json rim_optimize_json(const RimSetup& s);
/// `rim evaluate`: objective, feasibility, constraints; an unassemblable design throws
/// InputError "<file>: /<field>: ...".
nlohmann::json rim_evaluate_json(const RimSetup& s, const RimDesign& d, const std::string& file);
/// `rim tradeoff`: {"points": [{"max_radius_limit_mm", "objective_mm", "feasible", "design", "status"}]}.
/// `progress` is told after each limit.
nlohmann::json rim_tradeoff_json(const RimSetup& s, const ProgressFn& progress = {});

/// "rim_mapping": parameters {"rod_step_mm", "linear_tolerance_deg", "hub_height_samples"}.
StudyOutput run_rim_mapping_study(const io::JsonNode& parameters, const StudyContext& ctx);
/// "rim_compliance": parameters as in problems/swhegpro_rim.json.
StudyOutput run_rim_compliance_study(const io::JsonNode& parameters, const StudyContext& ctx);

/// The mapping's fit over the stroke sampled every `step_mm`.
struct MappingSummary {
  double theta_fix_rad = 0, open_angle_rad = 0;
  double slope_rad_per_mm = 0, intercept_rad = 0, max_dev_rad = 0, max_dev_at_mm = 0, rms_rad = 0;
  int points = 0;
  std::string fit_termination;
  bool fit_converged = false;
};
MappingSummary summarize_mapping(const RimTriangle& t, double step_mm);

}  // namespace wheelleg
