// Replay pages (issue 23): building the page of a 20-step climb with a wheelbase (every output
// step, about 10000 frames; the climb itself is computed once, outside the loop), and of a
// recorded 6-step MuJoCo run (the run outside the loop). Target: a page costs well under the
// computation it shows. Run: build/bench/wheelleg_bench --benchmark_filter=Replay
#include <benchmark/benchmark.h>

#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/solvers/pro3_setup.hpp"
#include "wheelleg/studies/replays.hpp"

namespace {
using namespace wheelleg;
const Robot& robot() {
  static const Robot r = io::load_robot("swhegpro3");
  return r;
}

void BM_ReplayPageClimb20Steps(benchmark::State& state) {
  StairProfile st;
  st.tread_mm = 300;
  st.riser_mm = 160;
  st.steps = 20;
  const ClimbResult c = simulate_climb(pro3_wheel_for(robot(), std::nullopt), st,
                                       pro3_climb_options(robot(), 300, 160, ContactModel::Friction, std::nullopt, false));
  ClimbReplayOptions o;
  o.wheelbase_mm = 510;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const ReplayPage p = replay_page_of(climb_replay(c, o));
    bytes = p.html.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["frames"] = static_cast<double>(c.samples.size());
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReplayPageClimb20Steps)->Unit(benchmark::kMillisecond);

void BM_ReplayPageSimulate6Steps(benchmark::State& state) {
  sim::SimRequest q;
  q.stair = {300, 160, 6};
  q.record = true;
  const sim::SimResult r = sim::simulate(robot(), q);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const ReplayPage p = replay_page_of(sim_replay(robot(), r));
    bytes = p.html.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["frames"] = static_cast<double>(r.attitude.size());
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReplayPageSimulate6Steps)->Unit(benchmark::kMillisecond);
}  // namespace
