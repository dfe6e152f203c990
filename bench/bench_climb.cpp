// Climb model performance: one friction climb (until steady) on the typical stair and on C1
// at its T_Aim extension, the rigid climb for comparison, and `wheelleg plan` on C1.
// Run: build/bench/wheelleg_bench --benchmark_filter=Climb\|Plan
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/climb_table.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/solvers/rod_length.hpp"

namespace {
using namespace wheelleg;
const Robot& robot() {
  static const Robot r = io::load_robot("swhegpro3");
  return r;
}

void BM_ClimbFriction300x160(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(climb_at(robot(), 300, 160, 50).steady);
}
BENCHMARK(BM_ClimbFriction300x160)->Unit(benchmark::kMillisecond);

void BM_ClimbRigid300x160(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(climb_at(robot(), 300, 160, 50, ContactModel::Rigid).steady);
}
BENCHMARK(BM_ClimbRigid300x160)->Unit(benchmark::kMillisecond);

void BM_ClimbFrictionC1AtTAim(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(climb_at(robot(), 300, 120, 41.73).steady);
}
BENCHMARK(BM_ClimbFrictionC1AtTAim)->Unit(benchmark::kMillisecond);

void BM_ClimbVerdictOnly300x160(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(climb_at(robot(), 300, 160, 50, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict).steady);
}
BENCHMARK(BM_ClimbVerdictOnly300x160)->Unit(benchmark::kMillisecond);

// Issue 21's target: a verdict-only climb (approach, then the periodic orbit of the step-to-step
// map) with a median of at most 1 ms over the A, B and C grids, each stair at its x* (the
// rod table's extension). Counters: median_ms, p90_ms, max_ms of one climb's CPU-bound wall time,
// and the medians of the map's evaluations and of the phases simulated. WHEELLEG_BENCH_TRACE=1
// prints each stair's verdict, time, evaluations, phases, double slides and steps to stderr.
void BM_ClimbVerdictOnlyABCGridsMedian(benchmark::State& state) {
  const SpanInverse inv(*robot().pro3);
  const ClimbableStroke stroke = climbable_stroke(robot());
  struct Stair {
    double L, H, x;
  };
  std::vector<Stair> stairs;
  auto grid = [&](double l0, double l1, double h0, double h1) {
    for (double L = l0; L <= l1 + 1e-9; L += (l1 - l0) / 9)
      for (double H = h0; H <= h1 + 1e-9; H += (h1 - h0) / 9) {
        RodStatus st;
        stairs.push_back({L, H, std::clamp(inv.extension_for_stair(L, H, st), stroke.lo_mm, stroke.hi_mm)});
      }
  };
  grid(240, 300, 135, 165);  // A
  grid(300, 450, 135, 165);  // B
  grid(240, 300, 80, 135);   // C
  std::vector<double> ms, evals, phases;
  for (auto _ : state) {
    ms.clear(), evals.clear(), phases.clear();
    for (const Stair& s : stairs) {
      const auto t0 = std::chrono::steady_clock::now();
      const ClimbResult r = climb_at(robot(), s.L, s.H, s.x, ContactModel::Friction, std::nullopt, ClimbDetail::Verdict);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      evals.push_back(r.orbit.evaluations);
      phases.push_back(static_cast<double>(r.phases.size()));
      if (std::getenv("WHEELLEG_BENCH_TRACE"))
        std::fprintf(stderr, "%g %g %g %s %.3f ms evals %d phases %zu slides %d steps %d\n", s.L, s.H, s.x, r.verdict().c_str(),
                     ms.back(), r.orbit.evaluations, r.phases.size(), r.slide_phases, r.steps_simulated);
    }
  }
  std::sort(ms.begin(), ms.end());
  std::sort(evals.begin(), evals.end());
  std::sort(phases.begin(), phases.end());
  state.counters["median_evaluations"] = evals[evals.size() / 2];
  state.counters["median_phases"] = phases[phases.size() / 2];
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["max_ms"] = ms.back();
  state.counters["stairs"] = static_cast<double>(ms.size());
}
BENCHMARK(BM_ClimbVerdictOnlyABCGridsMedian)->Unit(benchmark::kMillisecond)->Iterations(1);

// Issue 21's target: `rod-table --tread 240:300:2 --riser 80:166:2` (31 x 44 exact verdicts,
// every cell its own orbit) in at most 2 s wall on 2 cores.
void BM_ClimbTable31x44TwoThreads(benchmark::State& state) {
  const SpanInverse inv(*robot().pro3);
  RodTableSpec spec;
  spec.tread = {240, 2, 31};
  spec.riser = {80, 2, 44};
  for (auto _ : state) benchmark::DoNotOptimize(build_climb_table(robot(), inv, spec, ContactModel::Friction, std::nullopt, 2).counts);
}
BENCHMARK(BM_ClimbTable31x44TwoThreads)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Everything `wheelleg plan --tread 300 --riser 120` computes except the wheelbase sweep.
void BM_PlanObjectivesC1(benchmark::State& state) {
  for (auto _ : state)
    for (RodObjective o : {RodObjective::TAim, RodObjective::Clearance, RodObjective::Pitch})
      benchmark::DoNotOptimize(choose_extension(robot(), 300, 120, o).extension_mm);
}
BENCHMARK(BM_PlanObjectivesC1)->Unit(benchmark::kMillisecond)->Iterations(2);
}  // namespace
