#pragma once
/// @file problem.hpp
/// Design problems (study type "design", issue 13): design variables as JSON pointers into a
/// robot file, a stair population, an objective, constraints, and the per-stair push-rod
/// decision; and the evaluation of one candidate design.
///
/// Problem "parameters" (problems/*design*.json):
///   "variables":  [{"pointer": "/specifications/hip_to_hip_mm", "lower": 400, "upper": 700,
///                   "unit": "mm"}, ...]   1..kMaxVariables entries. The pointer must name a
///                 number of the robot file (or a labelled assumption {"value", "assumption"},
///                 whose "value" is patched); "unit" must be the suffix of the pointer's last
///                 key ("mm", "deg", "kg", "n", ...) or "1" for a key without a unit suffix.
///   "population": a population specification (design/population.hpp); optional when no
///                 metric needs stairs.
///   "objective":  {"metric": NAME, "sense": "minimize" | "maximize"}
///   "constraints": [{"metric": NAME, "sense": "<=" | ">=", "limit": v}, ...]
///   "rod_objective": "t-aim" (default) | "clearance" | "pitch"  (solvers/climb_plan.hpp)
///   "contact": "friction" (default) | "rigid"
///   "rim_limits": the limits of a rim_compliance problem (needed by the rim metrics)
///   "solver": see design/optimize.hpp;   "pareto": see design/optimize.hpp.
///
/// Metrics (NAME: meaning; P = needs the population, W = robot's hip_to_hip_mm is the wheelbase):
///   climbable_fraction       P  weighted share of stairs with climb verdict "ok" (0..1)
///   mean_rmse_mm             P  weighted mean body-centre RMSE (W) over the climbable stairs
///   worst_rmse_mm            P  largest body-centre RMSE over the climbable stairs
///   mean_delta_J_deg         P  weighted mean of the paper's Delta-J over the climbable stairs
///   least_clearance_mm       P  least spoke-riser clearance over the climbable stairs
///   max_single_step_mm          highest single step of the fully opened wheel (friction model)
///   wheel_max_radius_mm         SWhegPro3 fully opened wheel's largest radius
///   wheel_interference_mm       W - 2 wheel_max_radius_mm (> 0: front and rear wheels clear)
///   rim_arc_mm                  SWhegPro compliant rim arc AC (solvers/rim_optimize.hpp)
///   leg_max_radius_mm           SWhegPro S-leg's largest radius over the transformation
///   rim_interference_mm         SWhegPro least clearance between parts along the transformation
///   rim_limits_violation        SWhegPro: sum over the "rim" limits (rim_optimize.hpp) of
///                               max(0, violation) / max(1, |limit|); 0 when every limit holds
/// A population metric over no climbable stair is undefined (reported null); a candidate with an
/// undefined objective or constraint metric is infeasible. Lengths mm, angles rad inside.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/design/population.hpp"
#include "wheelleg/models/stair_climb.hpp"
#include "wheelleg/progress.hpp"
#include "wheelleg/robot.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/rim_optimize.hpp"

namespace wheelleg::design {

inline constexpr int kMaxVariables = 32;

enum class Metric {
  ClimbableFraction, MeanRmse, WorstRmse, MeanDeltaJ, LeastClearance, MaxSingleStep,
  WheelMaxRadius, WheelInterference, RimArc, LegMaxRadius, RimInterference, RimViolation
};
inline constexpr int kMetricCount = 12;
std::string to_string(Metric m);
/// Unit of the metric's value ("1", "mm", "deg").
std::string metric_unit(Metric m);
/// True for the metrics computed from the stair population.
bool metric_needs_population(Metric m);
/// Parses a metric name; anything else fails on `node` listing the names.
Metric parse_metric(const io::JsonNode& node);

struct DesignVariable {
  std::string pointer;      ///< JSON pointer into the robot file
  double lower = 0, upper = 0;
  std::string unit;
  double paper_value = 0;   ///< value in the problem's robot file
};

struct Objective {
  Metric metric = Metric::MeanRmse;
  bool maximize = false;
};

struct Constraint {
  Metric metric = Metric::ClimbableFraction;
  bool at_most = true;      ///< "<=" (true) or ">="
  double limit = 0;
};

/// Solver settings (design/optimize.hpp documents them).
struct SolverSettings {
  std::string global_algorithm = "GN_ISRES";  ///< "GN_ISRES" or "GN_DIRECT_L"
  int global_evaluations = 200;
  std::string local_algorithm = "LN_COBYLA";  ///< "LN_COBYLA", "LN_BOBYQA" or "none"
  int local_evaluations = 60;
  double xtol_rel = 1e-4;                     ///< local polish, on the unit-scaled variables
  std::vector<std::uint64_t> seeds{1};        ///< one start per seed
  int population_size = 0;                    ///< ISRES population (0: NLopt's default)
};

struct ParetoSettings {
  bool present = false;
  Objective second;          ///< the metric turned into the epsilon constraint
  double from = 0, to = 0;   ///< epsilon range of the second metric
  int points = 0;            ///< default number of points (--pareto N overrides)
};

struct DesignProblem {
  std::string file;              ///< problem file label
  nlohmann::json robot_doc;      ///< the base robot file (the paper's design)
  std::string robot_label;       ///< its source
  Robot paper_robot;             ///< parsed robot_doc
  std::vector<DesignVariable> variables;
  std::optional<Population> population;
  Objective objective;
  std::vector<Constraint> constraints;
  RodObjective rod_objective = RodObjective::TAim;
  ContactModel contact = ContactModel::Friction;
  std::optional<RimProblem> rim;  ///< rim limits (rim metrics)
  SolverSettings solver;
  ParetoSettings pareto;
  /// Metrics to compute: the objective's, the constraints', the Pareto metric's, and the
  /// population summary (climbable fraction, mean RMSE, least clearance) when a population is given.
  std::vector<Metric> reported_metrics() const;
};

/// Parses a design problem's "parameters". `robot_doc` is the problem's robot file as JSON
/// (its text parsed), `robot_label` its source; `base_dir` resolves population files.
DesignProblem parse_design_problem(const io::JsonNode& parameters, const nlohmann::json& robot_doc,
                                   const std::string& robot_label, const std::string& base_dir);

/// The robot file with each variable's value set (a labelled assumption's "value" patched).
nlohmann::json patch_robot(const DesignProblem& pb, const std::vector<double>& x);
/// Patches and validates: the robot file's full validation runs on the patched document.
/// Throws InputError "candidate: <pointer>: ..." naming the variable when validation fails.
Robot apply_candidate(const DesignProblem& pb, const std::vector<double>& x);

/// The per-stair outcome.
struct StairOutcome {
  std::string rod_status;     ///< the rod objective's status ("ok", "beyond_max_extension", ...)
  double extension_mm = 0;
  std::string verdict;        ///< "ok", "no_steady_state", "cannot_climb", "unbuildable"
  double least_clearance_mm = 0;
  bool pitch_available = false;
  double centre_rmse_mm = 0, pitch_rmse_deg = 0, delta_J_deg = 0;
};

/// Evaluates the per-stair decision and climb on stairs [begin, end) of the population with
/// `threads` std::threads (wheelleg/parallel.hpp; each result lands in its own slot, so the
/// results are identical at any thread count). `progress` counts finished stairs.
std::vector<StairOutcome> evaluate_stairs(const DesignProblem& pb, const Robot& robot, std::size_t begin,
                                          std::size_t end, int threads, const ProgressFn& progress = {});
/// One stair.
StairOutcome evaluate_stair(const DesignProblem& pb, const Robot& robot, const PopulationStair& s);

/// The metrics of a design.
struct DesignMetrics {
  bool valid = true;               ///< false: the candidate failed validation (error says why)
  std::string error;
  std::vector<std::optional<double>> values;  ///< indexed by Metric; nullopt = undefined / not computed
  std::vector<StairOutcome> stairs;           ///< per stair (population metrics only)
  std::optional<double> value(Metric m) const { return values[static_cast<std::size_t>(m)]; }
};

/// Aggregates population outcomes into the population metrics.
void aggregate_population(const Population& pop, const std::vector<StairOutcome>& stairs, DesignMetrics& m);
/// Computes the metrics `needed` of a robot (population ones from `stairs` if given, else by
/// evaluating with `threads`).
DesignMetrics evaluate_metrics(const DesignProblem& pb, const Robot& robot, const std::vector<Metric>& needed,
                               int threads);
/// Candidate x: apply_candidate, then evaluate_metrics; a validation failure gives valid = false.
DesignMetrics evaluate_candidate(const DesignProblem& pb, const std::vector<double>& x,
                                 const std::vector<Metric>& needed, int threads);

/// {"metric": value or null, ...} in the order of `metrics`.
nlohmann::json metrics_json(const DesignMetrics& m, const std::vector<Metric>& metrics);

}  // namespace wheelleg::design
