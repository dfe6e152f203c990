// Climb model performance: one friction climb (until steady) on the typical stair and on C1
// at its T_Aim extension, the rigid climb for comparison, and `wheelleg plan` on C1.
// Run: build/bench/wheelleg_bench --benchmark_filter=Climb\|Plan
#include <benchmark/benchmark.h>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/climb_plan.hpp"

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

// Everything `wheelleg plan --tread 300 --riser 120` computes except the wheelbase sweep.
void BM_PlanObjectivesC1(benchmark::State& state) {
  for (auto _ : state)
    for (RodObjective o : {RodObjective::TAim, RodObjective::Clearance, RodObjective::Pitch})
      benchmark::DoNotOptimize(choose_extension(robot(), 300, 120, o).extension_mm);
}
BENCHMARK(BM_PlanObjectivesC1)->Unit(benchmark::kMillisecond)->Iterations(2);
}  // namespace
