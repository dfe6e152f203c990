find_package(benchmark REQUIRED)
# Benchmarks are built with the project but not run by CI; run them by hand:
#   build/bench/wheelleg_bench
add_executable(wheelleg_bench
  bench_main.cpp
  bench_closed_forms.cpp
  bench_wheelbase.cpp
  bench_climb.cpp
  bench_rod_table.cpp
  bench_rim.cpp
  bench_sim.cpp
  bench_design.cpp
  bench_replay.cpp
)
target_link_libraries(wheelleg_bench PRIVATE wheelleg::wheelleg benchmark::benchmark wheelleg_warnings)
