// The default wheelbase study: climb simulation + 1 mm sweep + NLopt refinement.
#include <benchmark/benchmark.h>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/wheelbase.hpp"
#include "wheelleg/studies/pro3_climb_studies.hpp"

namespace {
using namespace wheelleg;

// The fully opened wheel and the default 300 x 160 mm stair of the study.
Pro3Wheel opened_wheel(const Robot& robot) { return make_pro3_wheel(*robot.pro3, robot.pro3->stroke_max_mm); }
StairProfile default_stair() {
  StairProfile st;
  st.steps = kClimbStepCap;
  return st;
}
ClimbOptions default_options(const Robot& robot) { return pro3_climb_options(robot, 300, 160); }

// Everything `wheelleg wheelbase --tread 300 --riser 160` computes.
void BM_WheelbaseDefaultStudy(benchmark::State& state) {
  const Robot robot = io::load_robot("swhegpro3");
  for (auto _ : state) {
    const Pro3Wheel wheel = opened_wheel(robot);
    const ClimbResult climb = simulate_climb(wheel, default_stair(), default_options(robot));
    const PeriodicTrajectory t(climb);
    const WheelbaseStudy s = solve_wheelbase(t, wheel);
    benchmark::DoNotOptimize(s.optimum.wheelbase_mm);
  }
}
BENCHMARK(BM_WheelbaseDefaultStudy)->Unit(benchmark::kMillisecond);

// The sweep + refinement alone, on a precomputed trajectory.
void BM_WheelbaseSweepAndRefine(benchmark::State& state) {
  const Robot robot = io::load_robot("swhegpro3");
  const Pro3Wheel wheel = opened_wheel(robot);
  const ClimbResult climb = simulate_climb(wheel, default_stair(), default_options(robot));  // t refers to it
  const PeriodicTrajectory t(climb);
  for (auto _ : state) {
    const WheelbaseStudy s = solve_wheelbase(t, wheel);
    benchmark::DoNotOptimize(s.optimum.wheelbase_mm);
  }
}
BENCHMARK(BM_WheelbaseSweepAndRefine)->Unit(benchmark::kMillisecond);

void BM_ClimbSimulation(benchmark::State& state) {
  const Robot robot = io::load_robot("swhegpro3");
  const Pro3Wheel wheel = opened_wheel(robot);
  const StairProfile st = default_stair();
  for (auto _ : state) {
    const ClimbResult climb = simulate_climb(wheel, st);
    benchmark::DoNotOptimize(climb.samples.size());
  }
}
BENCHMARK(BM_ClimbSimulation)->Unit(benchmark::kMillisecond);

}  // namespace
