# wheelleg: the two set-up commands of the README.
#   make reproduce   install deps if needed, build the wheelleg executable only (Release), write reports/
#   make test        install deps if needed, build everything (tests, benchmarks), run the whole ctest suite
# Hardening checks (issue 9), one clang build in $(SANITIZE_DIR) serving both:
#   make sanitize    build with ASan + UBSan (no recovery) + libstdc++ assertions, run ctest
#   make fuzz        build the libFuzzer targets, run each for FUZZ_SECONDS (or FUZZ_RUNS inputs)
BUILD_DIR ?= build
SANITIZE_DIR ?= build-sanitize
FUZZ_SECONDS ?= 60
FUZZ_RUNS ?=
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
CMAKE_FLAGS += -DWHEELLEG_WERROR=ON
endif
# Quiet: no "Entering directory" lines from the recursive makes; compiler errors still show.
MAKEFLAGS += --no-print-directory

.PHONY: all deps configure build build-tool reproduce test bench clean sanitize-build sanitize fuzz

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

# Only the executable `reproduce` runs (the library and the CLI), not the tests or benchmarks.
build-tool: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target wheelleg_cli

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

reproduce: build-tool
	@$(BUILD_DIR)/bin/wheelleg reproduce --out reports

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD_DIR)/bench/wheelleg_bench

# No benchmarks here: only what the suite and the fuzzers need.
sanitize-build: deps
	@CC=clang CXX=clang++ cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DWHEELLEG_SANITIZE=ON \
	  -DWHEELLEG_BUILD_FUZZ=ON -DWHEELLEG_BUILD_BENCH=OFF $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)

sanitize: sanitize-build
	cd $(SANITIZE_DIR) && ctest --output-on-failure -j $(JOBS) $(SANITIZE_CTEST_ARGS)

fuzz: sanitize-build
	@bash scripts/run-fuzz.sh $(SANITIZE_DIR) "$(FUZZ_SECONDS)" "$(FUZZ_RUNS)" "$(JOBS)"

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR)
