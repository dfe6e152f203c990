find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(wheelleg_tests
  test_main.cpp
  test_json_reader.cpp
  test_robot_io.cpp
  test_stair.cpp
  test_closed_forms.cpp
  test_studies.cpp
  test_report.cpp
  test_table_writer.cpp
  test_smoothness.cpp
  test_leg_clock.cpp
  test_max_step.cpp
  test_pro3_wheel.cpp
  test_stair_climb.cpp
  test_climb_contact.cpp
  test_climb_events.cpp
  test_wheelbase.cpp
  test_rod_length.cpp
  test_rod_table.cpp
  test_interval.cpp
  test_periodic_orbit.cpp
  test_climb_orbit.cpp
  test_pro_rim.cpp
  test_rim_optimize.cpp
  test_sim.cpp
  test_swhegpro_sim.cpp
  test_outline.cpp
  test_design.cpp
  test_robot_schema.cpp
  test_hardening.cpp
  test_replay.cpp
  test_bounds.cpp
  # The fuzz harness (replayed on the committed corpora) calls the CLI's range parser.
  ${PROJECT_SOURCE_DIR}/src/cli/common.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/messages.cpp
)
target_link_libraries(wheelleg_tests PRIVATE wheelleg::wheelleg mujoco::mujoco GTest::gtest wheelleg_warnings
  ${WHEELLEG_DXFLIB_LIBRARY})
target_include_directories(wheelleg_tests SYSTEM PRIVATE ${WHEELLEG_DXFLIB_INCLUDE_DIR})
# The one `wheelleg reproduce` run of a ctest invocation (several minutes: issue 18 measured
# about 16 CPU-minutes; the timeout allows for a loaded machine): the report tests
# read its output instead of each computing it again.
set(WHEELLEG_REPRODUCE_DIR ${CMAKE_BINARY_DIR}/reproduce-fixture)
target_include_directories(wheelleg_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(wheelleg_tests PRIVATE CLI11::CLI11)
target_compile_definitions(wheelleg_tests PRIVATE
  WHEELLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WHEELLEG_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus"
  WHEELLEG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  WHEELLEG_REPRODUCE_DIR="${WHEELLEG_REPRODUCE_DIR}")
add_test(NAME reproduce_fixture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_fixture.sh $<TARGET_FILE:wheelleg_cli> ${WHEELLEG_REPRODUCE_DIR})
set_tests_properties(reproduce_fixture PROPERTIES
  FIXTURES_SETUP reproduce WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 3600 LABELS reproduce)
# Unit tests; the report tests (Report.*, Builtin/ProblemRun.*) need the fixture.
if(WHEELLEG_PCH)
  target_precompile_headers(wheelleg_tests PRIVATE ${PROJECT_SOURCE_DIR}/cmake/pch/tests.hpp)
endif()
gtest_discover_tests(wheelleg_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Report.*:Builtin/ProblemRun.*")
gtest_discover_tests(wheelleg_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Report.*:Builtin/ProblemRun.*"
  PROPERTIES FIXTURES_REQUIRED reproduce LABELS reproduce)

# CLI end-to-end tests: run the real binary, check exit codes, stdout and stderr.
# One script per command family in e2e/; each prints "N passed, N failed".
set(WHEELLEG_E2E_SCRIPTS
  foundation
  smoothness
  gait
  wheelbase
  rod_length
  rim
  climb
  sim
  swhegpro_sim
  outline
  design
  formats
  messages
  outputs
  tutorial
  determinism
  reproduce
)
foreach(script IN LISTS WHEELLEG_E2E_SCRIPTS)
  add_test(NAME e2e_${script}
    COMMAND ${CMAKE_COMMAND} -E env WHEELLEG=$<TARGET_FILE:wheelleg_cli>
            WHEELLEG_REPRODUCE_DIR=${WHEELLEG_REPRODUCE_DIR}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${script}.sh)
endforeach()
# reproduce.sh checks the fixture's reproduce output rather than running it again. The fixture
# and everything that reads it carry the label "reproduce": `ctest -LE reproduce` is the suite
# without the reproduction (a quick sanitizer check: make sanitize SANITIZE_CTEST_ARGS="-LE reproduce").
set_tests_properties(e2e_reproduce PROPERTIES FIXTURES_REQUIRED reproduce LABELS reproduce)

# Bad-input suite (issue 9): over a thousand generated cases, each with a fixed time bound;
# the bound is scaled in the sanitizer build, which runs several times slower.
if(WHEELLEG_SANITIZE)
  set(WHEELLEG_BADINPUT_SCALE 4)
else()
  set(WHEELLEG_BADINPUT_SCALE 1)
endif()
add_test(NAME badinput
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/badinput/run.py --wheelleg $<TARGET_FILE:wheelleg_cli>
          --source ${PROJECT_SOURCE_DIR} --jobs 2 --timeout-scale ${WHEELLEG_BADINPUT_SCALE})
set_tests_properties(badinput PROPERTIES TIMEOUT 3600)

# The committed report in a real browser (headless Chromium): figures drawn, replays built, no
# console message, no network request, a screenshot that is not blank (issues 12, 23).
add_test(NAME browser_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report.sh ${PROJECT_SOURCE_DIR}/reports)
set_tests_properties(browser_report PROPERTIES TIMEOUT 600)
# The replay pages of climb, simulate and export outline (issue 23): no console message, no
# network request, the picture moves with the frame, the readout is the data, size bounded.
add_test(NAME browser_replay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay.sh $<TARGET_FILE:wheelleg_cli>)
set_tests_properties(browser_replay PROPERTIES TIMEOUT 900)

# Install into a temporary prefix, then configure and build a tiny consumer against it.
# A sanitizer build installs an instrumented library: the consumer is built with the same
# compiler and sanitizer flags.
set(WHEELLEG_CONSUMER_ARGS -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(WHEELLEG_SANITIZE)
  list(JOIN WHEELLEG_SANITIZE_FLAGS " " WHEELLEG_SANITIZE_FLAGS_STR)
  list(APPEND WHEELLEG_CONSUMER_ARGS "-DCMAKE_CXX_FLAGS=${WHEELLEG_SANITIZE_FLAGS_STR}"
       "-DCMAKE_EXE_LINKER_FLAGS=${WHEELLEG_SANITIZE_FLAGS_STR}")
endif()
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_BINARY_DIR}/consumer-test
          ${WHEELLEG_CONSUMER_ARGS})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)

# Issue 13: a one-node Slurm (slurm-wlm + munge) on localhost runs a 4-task job array of a small
# population through scripts/slurm/, and the merged files must equal a serial run. Skipped
# (exit 77, with the reason) only when Slurm cannot run on the machine.
add_test(NAME slurm_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run.sh $<TARGET_FILE:wheelleg_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
