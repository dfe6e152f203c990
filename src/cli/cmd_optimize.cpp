// wheelleg optimize PROBLEM.json [--out DIR] [--json] [--pareto N] [--shard K/N] [--threads N] [--evaluate]
//
// Solves a design problem (study type "design", design/optimize.hpp): NLopt global search then a
// local polish per seed, the optimum beside the paper's design; --pareto N traces an
// epsilon-constraint front; --evaluate evaluates the paper's design on the population instead.
// With --shard K/N only shard K of the tasks (starts x Pareto points, or stairs with --evaluate)
// runs and DIR/partial-K-of-N.json is written; `wheelleg merge` combines the partials into the
// files an unsharded run writes: design.json (or evaluation.json), per_stair.csv, and with a
// front pareto.csv, pareto_marks.csv, pareto.svg.
#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/design/optimize.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"

namespace wheelleg::cli {

namespace {
struct OptimizeOptions {
  std::string problem;
  std::string out_dir;
  bool json = false;
  int pareto = 0;
  std::string shard;
  int threads = 0;
  bool evaluate = false;
};

void print_summary(const nlohmann::json& r) {
  if (r.at("mode") == "evaluate") {
    std::cout << "paper design on " << r.at("problem").at("population").at("stairs") << " stairs:\n";
  } else {
    const auto& s = r.at("solver");
    std::cout << "status " << s.at("status").get<std::string>() << (s.at("converged").get<bool>() ? " (converged)" : " (not converged)")
              << ", " << s.at("evaluations") << " evaluations, optimum " << (r.at("feasible").get<bool>() ? "feasible" : "infeasible")
              << "\n";
    for (const auto& v : r.at("variables"))
      std::cout << "  " << v.at("pointer").get<std::string>() << " = " << io::format_number(v.at("optimum").get<double>())
                << " " << v.at("unit").get<std::string>() << " (paper " << io::format_number(v.at("paper_value").get<double>())
                << ")\n";
  }
  const auto& m = r.contains("optimum") ? r.at("optimum").at("metrics") : r.at("metrics");
  for (const auto& [k, v] : m.items()) {
    std::cout << "  " << k << " = " << (v.is_null() ? "undefined" : io::format_number(v.get<double>()));
    if (r.contains("paper_design")) {
      const auto& p = r.at("paper_design").at("metrics").at(k);
      std::cout << " (paper " << (p.is_null() ? "undefined" : io::format_number(p.get<double>())) << ")";
    }
    std::cout << "\n";
  }
}

void run_optimize(const OptimizeOptions& o) {
  design::RunOptions ro;
  ro.pareto_points = o.pareto;
  ro.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ro.evaluate_only = o.evaluate;
  ro.progress = stderr_progress(o.evaluate ? "evaluate" : "optimize");
  if (!o.shard.empty()) {
    ro.shard = design::parse_shard("--shard", o.shard);
    if (o.out_dir.empty()) throw InputError("--shard: needs --out DIR for the partial result");
  }
  if (o.evaluate && o.pareto > 0) throw InputError("--pareto: not with --evaluate");
  const design::LoadedProblem lp = design::load_design_problem(o.problem);
  if (ro.shard) {
    const nlohmann::json partial = design::run_shard(lp, ro);
    io::ensure_directory(o.out_dir);
    const std::string path = o.out_dir + "/" + design::partial_name(*ro.shard);
    io::write_file_atomic(path, io::dump_json(partial));
    if (o.json) print_json({{"partial", path}, {"results", partial.at("results").size()}});
    else std::cout << "wrote " << path << " (" << partial.at("results").size() << " results)\n";
    return;
  }
  const design::RunOutput out = design::run_all(lp, ro);
  if (!o.out_dir.empty()) {
    io::ensure_directory(o.out_dir);
    for (const auto& [name, content] : out.files) io::write_file_atomic(o.out_dir + "/" + name, content);
  }
  if (o.json) print_json(out.result);
  else print_summary(out.result);
}
}  // namespace

void print_design_summary(const nlohmann::json& result) { print_summary(result); }

void setup_optimize(CLI::App& app) {
  auto opt = std::make_shared<OptimizeOptions>();
  auto* sub = app.add_subcommand("optimize", "Design optimisation over a stair population (problem of study type \"design\")");
  sub->add_option("problem", opt->problem, "Problem file (JSON), or the name of a built-in problem")->required();
  add_output_folder_option(*sub, "--out", opt->out_dir, "Folder for design.json, per_stair.csv, pareto.* (or the shard's partial)");
  add_json_flag(*sub, opt->json);
  sub->add_option("--pareto", opt->pareto, "Trace the epsilon-constraint front with N points (2..1000)")
      ->check(CLI::Range(2, design::kMaxParetoPoints));
  sub->add_option("--shard", opt->shard, "Run only shard K of N (K/N) and write DIR/partial-K-of-N.json");
  sub->add_option("--threads", opt->threads, "Threads for the population evaluation (default: all cores)")
      ->check(CLI::Range(1, 256));
  sub->add_flag("--evaluate", opt->evaluate, "Evaluate the paper's design (the robot file) on the population; no optimisation");
  sub->callback([opt]() { run_optimize(*opt); });
}

}  // namespace wheelleg::cli
