# tideplan: `make scenario=NAME [FORECAST=FILES]` runs a scenario's stage chain, `make test` the test suite.
# Both install missing Debian packages first (scripts/bootstrap) and build.

BUILD    ?= build
JOBS     ?= $(shell nproc)
BIN      := $(BUILD)/bin
scenario ?=

.PHONY: all build bootstrap test bench clean scenario-run
.DELETE_ON_ERROR:

ifeq ($(scenario),)
all: build
else
all: scenario-run
endif

bootstrap:
	@scripts/bootstrap

$(BUILD)/CMakeCache.txt: | bootstrap
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: bootstrap $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Every tests/bench/bench_*.cpp; each prints a table and one JSON line per measurement.
bench: build
	@for b in $(BIN)/bench_*; do echo "== $$(basename $$b)"; $$b || exit 1; done

clean:
	rm -rf $(BUILD) out

# The stage chain of a scenario; each stage reruns only when its inputs changed, and the
# products are published as a set only when all stages succeeded (docs/operations.md).
# FORECAST=/data/latest/*.nc replaces the scenario's forecast.path (the stages expand the glob).
ifdef FORECAST
export FORECAST
endif
scenario-run: build
	@scripts/run-scenario $(scenario)
