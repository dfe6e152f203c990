find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(wheelleg_tests
  test_main.cpp
  test_json_reader.cpp
  test_robot_io.cpp
  test_stair.cpp
  test_closed_forms.cpp
  test_studies.cpp
  test_table_writer.cpp
  test_smoothness.cpp
  test_leg_clock.cpp
  test_max_step.cpp
  test_pro3_wheel.cpp
  test_stair_climb.cpp
  test_climb_contact.cpp
  test_wheelbase.cpp
  test_rod_length.cpp
  test_rod_table.cpp
  test_pro_rim.cpp
  test_rim_optimize.cpp
  test_sim.cpp
  test_outline.cpp
  test_robot_schema.cpp
)
target_link_libraries(wheelleg_tests PRIVATE wheelleg::wheelleg mujoco::mujoco GTest::gtest wheelleg_warnings
  ${WHEELLEG_DXFLIB_LIBRARY})
target_include_directories(wheelleg_tests SYSTEM PRIVATE ${WHEELLEG_DXFLIB_INCLUDE_DIR})
target_compile_definitions(wheelleg_tests PRIVATE
  WHEELLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WHEELLEG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
if(WHEELLEG_PCH)
  target_precompile_headers(wheelleg_tests PRIVATE ${PROJECT_SOURCE_DIR}/cmake/pch/tests.hpp)
endif()
gtest_discover_tests(wheelleg_tests DISCOVERY_TIMEOUT 60)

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
  outline
  formats
  messages
  tutorial
)
foreach(script IN LISTS WHEELLEG_E2E_SCRIPTS)
  add_test(NAME e2e_${script}
    COMMAND ${CMAKE_COMMAND} -E env WHEELLEG=$<TARGET_FILE:wheelleg_cli>
            bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${script}.sh)
endforeach()

# The committed report in a real browser (headless Chromium): figures drawn, no console
# errors, a screenshot that is not blank (issue 12).
add_test(NAME browser_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report.sh ${PROJECT_SOURCE_DIR}/reports)
set_tests_properties(browser_report PROPERTIES TIMEOUT 600)

# Install into a temporary prefix, then configure and build a tiny consumer against it.
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_BINARY_DIR}/consumer-test)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
