cmake_minimum_required(VERSION 3.20)
project(wheelleg VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(WHEELLEG_WERROR "Treat the project's own warnings as errors" OFF)
option(WHEELLEG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WHEELLEG_BUILD_BENCH "Build the Google Benchmark programs" ON)
# Precompiled headers: the header-only libraries (nlohmann-json in the library, GoogleTest in
# the tests) are parsed once per target instead of once per translation unit. Off for tools
# that cannot use GCC's .gch files (e.g. some analyzers).
option(WHEELLEG_PCH "Precompile the heavy third-party headers" ON)
# make sanitize / make fuzz: one clang build serves both. The library, CLI and tests carry
# AddressSanitizer + UBSan (no recovery) and libstdc++ assertions; with WHEELLEG_BUILD_FUZZ
# they also carry libFuzzer's coverage instrumentation (fuzzer-no-link) and fuzz/ is built.
option(WHEELLEG_SANITIZE "Build with -fsanitize=address,undefined and -D_GLIBCXX_ASSERTIONS" OFF)
option(WHEELLEG_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; needs WHEELLEG_SANITIZE)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
# MuJoCo (Debian 12: libmujoco-dev 2.2.2 installs mujocoConfig.cmake, target mujoco::mujoco).
find_package(mujoco 2.2 REQUIRED CONFIG)
if(TARGET NLopt::nlopt)
  set(WHEELLEG_NLOPT_TARGET NLopt::nlopt)
else()
  set(WHEELLEG_NLOPT_TARGET NLopt::nlopt_cxx)
endif()

# ---------------------------------------------------------------- warnings
add_library(wheelleg_warnings INTERFACE)
target_compile_options(wheelleg_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  $<$<BOOL:${WHEELLEG_WERROR}>:-Werror>)

# ---------------------------------------------------------------- sanitizers
add_library(wheelleg_sanitize INTERFACE)
if(WHEELLEG_SANITIZE)
  set(WHEELLEG_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  if(WHEELLEG_BUILD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "WHEELLEG_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
    endif()
    list(APPEND WHEELLEG_SANITIZE_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  target_compile_options(wheelleg_sanitize INTERFACE ${WHEELLEG_SANITIZE_FLAGS}
    -fno-omit-frame-pointer $<$<CXX_COMPILER_ID:Clang>:-gline-tables-only>)
  target_compile_definitions(wheelleg_sanitize INTERFACE _GLIBCXX_ASSERTIONS)
  target_link_options(wheelleg_sanitize INTERFACE ${WHEELLEG_SANITIZE_FLAGS})
elseif(WHEELLEG_BUILD_FUZZ)
  message(FATAL_ERROR "WHEELLEG_BUILD_FUZZ needs WHEELLEG_SANITIZE=ON")
endif()

# ---------------------------------------------------------------- built-in data
# Robot files, paper tables and problem files are embedded into the library at build
# time, so the binary never resolves them relative to the working directory.
set(WHEELLEG_DATA_FILES
  data/robots/swhegpro.json
  data/robots/swhegpro3.json
  data/paper/stair_cases.json
  data/paper/velocity_energy.json
  data/paper/gait_phases.json
  data/paper/claims.json
  data/paper/documented_disagreements.json
  problems/stair_taxonomy.json
  problems/swhegpro_energy.json
  problems/swhegpro_max_load.json
  problems/swhegpro_drive.json
  problems/swhegpro_gaits.json
  problems/swhegpro3_wheelbase.json
  problems/swhegpro3_max_step.json
  problems/swhegpro3_rod_length.json
  problems/swhegpro3_climb.json
  problems/swhegpro_rim_mapping.json
  problems/swhegpro_sim.json
  problems/swhegpro_rim.json
  problems/swhegpro3_sim.json
  data/stairs/paper_stairs.json
  data/stairs/building_codes.json
  data/stairs/paper_abc_grid.json
  problems/swhegpro3_design_wheelbase.json
  problems/swhegpro3_design_spokes.json
  problems/swhegpro_design_rim.json
  # The replay pages' script and style (issue 23), inlined into every page.
  src/io/replay/replay.css
  src/io/replay/replay_core.js
  src/io/replay/replay_2d.js
  src/io/replay/replay_3d.js
)
set(WHEELLEG_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cpp)
set(WHEELLEG_DATA_ABS "")
foreach(f IN LISTS WHEELLEG_DATA_FILES)
  list(APPEND WHEELLEG_DATA_ABS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
add_custom_command(
  OUTPUT ${WHEELLEG_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${WHEELLEG_DATA_FILES}" -DOUT=${WHEELLEG_EMBED_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake
  DEPENDS ${WHEELLEG_DATA_ABS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake
  COMMENT "Embedding robot, paper and problem data"
  VERBATIM)

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/wheelleg/version.hpp @ONLY)

# ---------------------------------------------------------------- library
add_library(wheelleg
  src/models/stair.cpp
  src/models/closed_forms.cpp
  src/models/gait.cpp
  src/models/smoothness.cpp
  src/models/leg_clock.cpp
  src/models/pro3_wheel.cpp
  src/models/stair_geometry.cpp
  src/models/climb/contact.cpp
  src/models/climb/motion.cpp
  src/models/climb/events.cpp
  src/models/climb/steady.cpp
  src/models/periodic_orbit.cpp
  src/models/stair_climb.cpp
  src/roots.cpp
  src/solvers/wheelbase.cpp
  src/solvers/max_step.cpp
  src/solvers/climb_plan.cpp
  src/solvers/climb_table.cpp
  src/solvers/pro3_setup.cpp
  src/studies/pro3_climb_studies.cpp
  src/models/planar_geometry.cpp
  src/models/pro_rim.cpp
  src/models/pro_sleg.cpp
  src/solvers/rim_fit.cpp
  src/solvers/rim_optimize.cpp
  src/studies/pro_rim_studies.cpp
  src/io/json_reader.cpp
  src/io/robot_io.cpp
  src/io/builtin_data.cpp
  src/io/atomic_file.cpp
  src/io/json_out.cpp
  src/io/table_writer.cpp
  src/io/sha256.cpp
  src/io/attitude_log.cpp
  src/studies/claims.cpp
  src/studies/registry.cpp
  src/studies/foundation_studies.cpp
  src/studies/reproduce.cpp
  src/solvers/rod_length.cpp
  src/solvers/rod_table.cpp
  src/studies/rod_length_study.cpp
  src/studies/climb_verdict_study.cpp
  src/sim/mjcf_common.cpp
  src/sim/mujoco_load.cpp
  src/sim/sim_run.cpp
  src/sim/mjcf_export.cpp
  src/sim/terrain.cpp
  src/sim/swhegpro_mjcf.cpp
  src/sim/swhegpro_simulate.cpp
  src/sim/simulate.cpp
  src/sim/hub_path.cpp
  src/studies/sim_studies.cpp
  src/studies/swhegpro_sim_studies.cpp
  src/studies/swhegpro_figures.cpp
  src/io/smoothness_report.cpp
  src/models/outline.cpp
  src/io/outline_writer.cpp
  src/studies/outlines.cpp
  src/io/gnuplot.cpp
  src/studies/figures.cpp
  src/io/replay_writer.cpp
  src/studies/replays.cpp
  src/sim/recording.cpp
  src/design/population.cpp
  src/design/problem.cpp
  src/design/optimize.cpp
  src/design/report.cpp
  ${WHEELLEG_EMBED_CPP}
)
add_library(wheelleg::wheelleg ALIAS wheelleg)
if(WHEELLEG_PCH)
  target_precompile_headers(wheelleg PRIVATE cmake/pch/library.hpp)
endif()
# Unity batches: nlohmann-json, Eigen and Ceres are header-only templates, and every unit
# compiled their instantiations again (a quarter of the library's compile time was the same
# json parser and serializer, 60 times). Measured on 2 cores: 257 s of compile CPU as single
# units, 142 s in batches of 12 (issue 10). Anonymous-namespace names must therefore be unique
# across the library's sources; a clash is a compile error in this build.
option(WHEELLEG_UNITY "Compile the library in unity batches" ON)
if(WHEELLEG_UNITY)
  set_target_properties(wheelleg PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
endif()
set_target_properties(wheelleg PROPERTIES EXPORT_NAME wheelleg POSITION_INDEPENDENT_CODE ON)
target_compile_features(wheelleg PUBLIC cxx_std_17)
target_include_directories(wheelleg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wheelleg
  PUBLIC Threads::Threads Eigen3::Eigen Ceres::ceres nlohmann_json::nlohmann_json ${WHEELLEG_NLOPT_TARGET}
  PRIVATE mujoco::mujoco $<BUILD_INTERFACE:wheelleg_warnings>)
# Sanitizer flags reach everything linked against the library in this build tree.
target_link_libraries(wheelleg PUBLIC $<BUILD_INTERFACE:wheelleg_sanitize>)
# dxflib (Debian libdxflib-dev): DXF outlines. No CMake package; found by path, used by target.
find_path(WHEELLEG_DXFLIB_INCLUDE_DIR dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
find_library(WHEELLEG_DXFLIB_LIBRARY dxflib REQUIRED)
target_include_directories(wheelleg SYSTEM PRIVATE ${WHEELLEG_DXFLIB_INCLUDE_DIR})
target_link_libraries(wheelleg PRIVATE ${WHEELLEG_DXFLIB_LIBRARY})

# ---------------------------------------------------------------- executable
add_executable(wheelleg_cli
  src/cli/main.cpp
  src/cli/common.cpp
  src/cli/messages.cpp
  src/cli/cmd_problems.cpp
  src/cli/cmd_stair.cpp
  src/cli/cmd_specific_resistance.cpp
  src/cli/cmd_max_load.cpp
  src/cli/cmd_drive.cpp
  src/cli/cmd_run.cpp
  src/cli/cmd_reproduce.cpp
  src/cli/cmd_smoothness.cpp
  src/cli/cmd_gait.cpp
  src/cli/cmd_wheelbase.cpp
  src/cli/cmd_climb.cpp
  src/cli/cmd_rod_length.cpp
  src/cli/cmd_rod_table.cpp
  src/cli/cmd_plan.cpp
  src/cli/cmd_rim_angle.cpp
  src/cli/cmd_rim.cpp
  src/cli/cmd_export.cpp
  src/cli/cmd_export_outline.cpp
  src/cli/cmd_simulate.cpp
  src/cli/cmd_optimize.cpp
  src/cli/cmd_merge.cpp
)
set_target_properties(wheelleg_cli PROPERTIES
  OUTPUT_NAME wheelleg
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(wheelleg_cli PRIVATE wheelleg::wheelleg CLI11::CLI11 wheelleg_warnings)
# The sources stay one file per subcommand, but are compiled in two unity batches: CLI11 and
# nlohmann-json are header-only, and every unit compiled (not just parsed) their inline code
# again, about 14 s of CPU per unit for 20 units. Two batches keep both cores busy.
option(WHEELLEG_UNITY_CLI "Compile the command-line sources in two unity batches" ON)
if(WHEELLEG_UNITY_CLI)
  set_target_properties(wheelleg_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 14)
endif()

# ---------------------------------------------------------------- install / export
install(TARGETS wheelleg EXPORT wheelleg-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS wheelleg_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/wheelleg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/wheelleg/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wheelleg)
install(DIRECTORY data problems DESTINATION ${CMAKE_INSTALL_DATADIR}/wheelleg)
install(EXPORT wheelleg-targets NAMESPACE wheelleg::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelleg)
configure_package_config_file(cmake/wheelleg-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wheelleg-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelleg)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wheelleg-config-version.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wheelleg-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/wheelleg-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wheelleg)

# ---------------------------------------------------------------- tests and benchmarks
if(WHEELLEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHEELLEG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WHEELLEG_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
