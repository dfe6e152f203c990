#pragma once
/// @file optimize.hpp
/// Design optimisation (`wheelleg optimize`, issue 13): NLopt global search, local polish,
/// epsilon-constraint Pareto fronts, and the task split behind --shard / `wheelleg merge`.
///
/// Method. The variables are scaled to the unit box u in [0, 1]^n (x = lower + u (upper - lower)).
/// Each start (one per solver seed) runs
///   1. the global method, `solver.global`, for at most `global_evaluations` evaluations:
///      - GN_ISRES (default): stochastic ranking evolution strategy; NLopt's RNG is seeded with
///        the start's seed (nlopt::srand), so a start is reproducible; the constraints are
///        passed to ISRES as inequality constraints;
///      - GN_DIRECT_L: deterministic (the seed is not used); DIRECT takes no constraints, so it
///        minimises the penalised f + kPenaltyWeight * sum of max(0, g_j);
///   2. the local polish, `solver.local`, from the best point so far, for at most
///      `local_evaluations` evaluations with xtol_rel on u: LN_COBYLA with the constraints as
///      such, or LN_BOBYQA on the penalised objective ("none" skips it).
/// f is the objective metric (negated when maximised); g_j = value - limit for "<=", limit -
/// value for ">=". A candidate that fails the robot file's validation, or whose objective or a
/// constraint metric is undefined (no climbable stair), scores f = g_j = kInvalidScore.
/// The result of a start is the best evaluated point of both phases: the feasible point
/// (every g_j <= kFeasibleTol) with the lowest f, else the point with the least total violation.
/// Status is NLopt's own: a start is "converged" only when the local polish stops on
/// SUCCESS / STOPVAL / FTOL / XTOL (MAXEVAL_REACHED and MAXTIME_REACHED are not convergence;
/// a global-only run is never converged).
///
/// Pareto (epsilon constraint): with "pareto" {"metric", "sense", "from", "to"} and N points,
/// point i adds the constraint second_metric <= eps_i ("minimize") or >= eps_i ("maximize"),
/// eps_i = from + i (to - from) / (N - 1), and runs every seed.
///
/// Tasks. The work is a list of independent tasks: task t = (point p, seed s) with p = -1 for
/// the plain optimum and 0..N-1 for the Pareto points, ordered p-major. Shard K of N runs the
/// tasks t with t mod N = K - 1. finalize() turns the full list of task results into the
/// output files; the unsharded run and `merge` both call it, so their bytes agree.
/// Population evaluation (--evaluate) is split the same way over the stairs.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wheelleg/design/problem.hpp"

namespace wheelleg::design {

inline constexpr double kInvalidScore = 1e9;
inline constexpr double kPenaltyWeight = 1e3;
inline constexpr int kMaxParetoPoints = 1000;
inline constexpr int kMaxShards = 100000;

/// A design problem as read from a problem file, with what is needed to read it again.
struct LoadedProblem {
  nlohmann::json document;   ///< the problem file
  std::string file;          ///< its label
  std::string base_dir;      ///< absolute folder of the problem file ("" for a built-in problem)
  nlohmann::json robot_doc;  ///< the robot file it names
  std::string robot_label;
  DesignProblem problem;
};

/// Reads a problem file (or a built-in problem by name, like `run`), which must be of study
/// type "design". InputError naming the file and pointer on bad input.
LoadedProblem load_design_problem(const std::string& path_or_name);
/// From a parsed document (`file` labels errors).
LoadedProblem load_design_problem_doc(const nlohmann::json& doc, const std::string& file, const std::string& base_dir);
/// The robot file behind a loaded robot ("builtin:NAME" or a path), as JSON.
nlohmann::json robot_document(const Robot& robot);

struct Task {
  int point = -1;            ///< -1: the optimum; 0..N-1: Pareto point
  std::uint64_t seed = 0;
  std::optional<double> epsilon;
};
std::vector<Task> make_tasks(const DesignProblem& pb, int pareto_points);

/// Most candidate evaluations one task makes: the global and local budgets, plus the paper's
/// design when neither phase found a point.
std::size_t task_evaluation_budget(const DesignProblem& pb);

/// One start's result (its JSON form is what shards write). `progress`, when set, is told the
/// task's evaluations so far (0..task_evaluation_budget) after each one.
nlohmann::json run_task(const DesignProblem& pb, const Task& t, int threads,
                        const std::function<void(std::size_t evaluations)>& progress = {});

/// A shard "K/N"; bad text throws InputError naming `flag`.
struct Shard {
  int index = 1, count = 1;
};
Shard parse_shard(const std::string& flag, const std::string& text);

struct RunOptions {
  int pareto_points = 0;     ///< 0: the problem's own "pareto.points" if it has a front, else none
  int threads = 1;
  std::optional<Shard> shard;
  bool evaluate_only = false;  ///< evaluate the paper's design on the population instead
  /// Candidate evaluations against the shard's budget (tasks x task_evaluation_budget, plus
  /// one unit for finalising), or stairs with evaluate_only. Never changes the result.
  ProgressFn progress;
};

/// Output files (name -> bytes) of a complete run, and the result document.
struct RunOutput {
  nlohmann::json result;
  std::map<std::string, std::string> files;
};

/// The partial document of one shard.
nlohmann::json run_shard(const LoadedProblem& lp, const RunOptions& o);
/// Every task, then finalize: exactly what merging all shards gives.
RunOutput run_all(const LoadedProblem& lp, const RunOptions& o);
/// Combines partial documents (every shard of one run, each once) and finalizes. InputError
/// naming the partial when they disagree (problem, shard count, mode) or one is missing.
RunOutput merge_partials(const std::vector<std::pair<std::string, nlohmann::json>>& partials, int threads);

/// Name of a shard's partial file: "partial-K-of-N.json".
std::string partial_name(const Shard& s);

}  // namespace wheelleg::design
