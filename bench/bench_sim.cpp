// MuJoCo climb (issue 11): a 6-step climb of 300 x 160 mm with the robot file's settings,
// single-threaded. The counter "realtime_factor" is simulated seconds per wall-clock second;
// the issue asks for at least 10 (measured 18 on the 2-core build machine, docs/paper-notes.md
// section 14).
#include <chrono>
#include <ctime>

#include <benchmark/benchmark.h>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/sim/simulate.hpp"
#include "wheelleg/sim/swhegpro_simulate.hpp"

namespace {
using namespace wheelleg;

void BM_SimulateClimb300x160SixSteps(benchmark::State& state) {
  const Robot robot = io::load_robot("swhegpro3");
  sim::SimRequest req;
  req.stair = {300, 160, 6};
  double simulated_s = 0, wall_s = 0, cpu_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const sim::SimResult r = sim::simulate(robot, req);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_s += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated_s += r.time_s;
    benchmark::DoNotOptimize(r.steps_climbed);
  }
  state.counters["simulated_s"] = simulated_s / static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = wall_s > 0 ? simulated_s / wall_s : 0;
  // The same against this process's CPU time: insensitive to other load on the machine.
  state.counters["cpu_realtime_factor"] = cpu_s > 0 ? simulated_s / cpu_s : 0;
}
BENCHMARK(BM_SimulateClimb300x160SixSteps)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

// SWhegPro (issue 20): five simulated seconds of each mode on flat ground and of SWheg mode on
// the rough terrains, single-threaded. The issue asks for at least 10 x real time on one core;
// figures in docs/paper-notes.md section 18.
namespace {
using namespace wheelleg;

void BM_SwhegproFiveSeconds(benchmark::State& state, sim::ProMode mode, const char* terrain) {
  const Robot robot = io::load_robot("swhegpro");
  sim::SwhegproSimRequest req;
  req.mode = mode;
  req.terrain = sim::parse_terrain(terrain, "--terrain");
  req.duration_s = 5.0;
  double simulated_s = 0, wall_s = 0, cpu_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const sim::SwhegproSimResult r = sim::simulate_swhegpro(robot, req);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_s += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated_s += r.time_s;
    benchmark::DoNotOptimize(r.mean_power_w);
  }
  state.counters["simulated_s"] = simulated_s / static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = wall_s > 0 ? simulated_s / wall_s : 0;
  state.counters["cpu_realtime_factor"] = cpu_s > 0 ? simulated_s / cpu_s : 0;
}
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, wheel_flat, sim::ProMode::Wheel, "flat")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, rhex_flat, sim::ProMode::RHex, "flat")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, swheg_flat, sim::ProMode::SWheg, "flat")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, swheg_grass, sim::ProMode::SWheg, "grass")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, swheg_uneven, sim::ProMode::SWheg, "uneven:1")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, swheg_pebbles, sim::ProMode::SWheg, "pebbles:1")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SwhegproFiveSeconds, swheg_stair_300x120x3, sim::ProMode::SWheg, "stair:300:120:3")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
