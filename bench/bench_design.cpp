// Design evaluation performance (issue 13): one design on a 1000-stair building-code population
// (per-stair T_Aim extension, friction climb until steady, pitch metrics at the wheelbase) with 1
// and 2 threads; how the cost grows with the population size and with the number of variables.
// Run: build/bench/wheelleg_bench --benchmark_filter=Design
#include <benchmark/benchmark.h>

#include <string>

#include "wheelleg/design/optimize.hpp"

namespace {
using namespace wheelleg;

// A design problem over the first `stairs` stairs of building_codes.json#all_codes_1000 with
// the first `variables` of a list of SWhegPro3 robot-file values as design variables.
design::LoadedProblem bench_problem(int stairs, int variables) {
  const char* pointers[][3] = {{"/specifications/hip_to_hip_mm", "400", "700"},
                               {"/wheel_linkage/stroke_max_mm", "40", "60"},
                               {"/wheel_linkage/r2_mm", "110", "140"},
                               {"/wheel_linkage/L_arc_mm", "200", "280"},
                               {"/wheel_linkage/r1_mm", "100", "120"},
                               {"/wheel_linkage/L1_mm", "110", "120"},
                               {"/wheel_linkage/L2_mm", "60", "70"},
                               {"/wheel_linkage/L3_mm", "110", "118"}};
  nlohmann::json vars = nlohmann::json::array();
  for (int i = 0; i < variables; ++i)
    vars.push_back({{"pointer", pointers[i][0]}, {"lower", std::stod(pointers[i][1])},
                    {"upper", std::stod(pointers[i][2])}, {"unit", "mm"}});
  nlohmann::json doc = {{"schema", "wheelleg.problem/1"},
                        {"study", "design"},
                        {"robot", "swhegpro3"},
                        {"parameters",
                         {{"variables", vars},
                          {"population", {{"file", "data/stairs/building_codes.json"}, {"population", "all_codes_1000"}}},
                          {"objective", {{"metric", "mean_rmse_mm"}, {"sense", "minimize"}}}}}};
  auto lp = design::load_design_problem_doc(doc, "bench", "");
  lp.problem.population->stairs.resize(static_cast<std::size_t>(stairs));
  return lp;
}

// One design (the paper's) on 1000 stairs; Arg = threads.
void BM_DesignEvaluate1000Stairs(benchmark::State& state) {
  const auto lp = bench_problem(1000, 2);
  const auto metrics = lp.problem.reported_metrics();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        design::evaluate_metrics(lp.problem, lp.problem.paper_robot, metrics, static_cast<int>(state.range(0))).valid);
  state.counters["stairs"] = 1000;
}
BENCHMARK(BM_DesignEvaluate1000Stairs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Scaling with the population size, one thread.
void BM_DesignEvaluatePopulation(benchmark::State& state) {
  const auto lp = bench_problem(static_cast<int>(state.range(0)), 2);
  const auto metrics = lp.problem.reported_metrics();
  for (auto _ : state)
    benchmark::DoNotOptimize(design::evaluate_metrics(lp.problem, lp.problem.paper_robot, metrics, 1).valid);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DesignEvaluatePopulation)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond)
    ->Iterations(1)->Complexity(benchmark::oN);

// One candidate (patch the robot file, validate, evaluate on 30 stairs) with n variables, one
// thread: the per-evaluation cost. An optimiser's evaluations grow with n on top of this (ISRES's
// default population is 20 (n + 1)).
void BM_DesignCandidateVariables(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto lp = bench_problem(30, n);
  const auto metrics = lp.problem.reported_metrics();
  std::vector<double> x;
  for (const auto& v : lp.problem.variables) x.push_back(v.paper_value);
  for (auto _ : state) benchmark::DoNotOptimize(design::evaluate_candidate(lp.problem, x, metrics, 1).valid);
}
BENCHMARK(BM_DesignCandidateVariables)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(2);

// Patch + validate alone (no stairs), n variables.
void BM_DesignApplyCandidate(benchmark::State& state) {
  const auto lp = bench_problem(1, static_cast<int>(state.range(0)));
  std::vector<double> x;
  for (const auto& v : lp.problem.variables) x.push_back(v.paper_value);
  for (auto _ : state) benchmark::DoNotOptimize(design::apply_candidate(lp.problem, x).specs.hip_to_hip_mm);
}
BENCHMARK(BM_DesignApplyCandidate)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
}  // namespace
