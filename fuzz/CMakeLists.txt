# libFuzzer targets (make fuzz). Built only with WHEELLEG_BUILD_FUZZ, in the clang sanitizer
# build: the library carries -fsanitize=fuzzer-no-link, each target links libFuzzer's main.
# Seed corpora: fuzz/corpus/<target>/ (built-in files; crash regressions are added there).
set(WHEELLEG_FUZZ_TARGETS robot problem rim_design grid_range attitude_log format_fixed terrain)
# The bodies are in harness.hpp (shared with the corpus replay test). The range parser lives
# in the CLI layer: src/cli/common.cpp is compiled in unchanged.
add_library(wheelleg_fuzz_cli OBJECT ${PROJECT_SOURCE_DIR}/src/cli/common.cpp ${PROJECT_SOURCE_DIR}/src/cli/messages.cpp)
target_link_libraries(wheelleg_fuzz_cli PUBLIC wheelleg::wheelleg CLI11::CLI11)
target_include_directories(wheelleg_fuzz_cli PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)
foreach(t IN LISTS WHEELLEG_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE wheelleg_fuzz_cli wheelleg_warnings)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(wheelleg_fuzz)
foreach(t IN LISTS WHEELLEG_FUZZ_TARGETS)
  add_dependencies(wheelleg_fuzz fuzz_${t})
endforeach()
