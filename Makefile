# wheelleg: the two set-up commands of the README.
#   make reproduce   install deps if needed, build the wheelleg executable only (Release), write reports/
#   make test        install deps if needed, build everything (tests, benchmarks), run the whole ctest suite
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
CMAKE_FLAGS += -DWHEELLEG_WERROR=ON
endif
# Quiet: no "Entering directory" lines from the recursive makes; compiler errors still show.
MAKEFLAGS += --no-print-directory

.PHONY: all deps configure build build-tool reproduce test bench clean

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

clean:
	rm -rf $(BUILD_DIR)
