# tideplan: `make scenario=NAME [FORECAST=FILES] [MPI_RANKS=N]` runs a scenario's stage chain, `make test` the test suite.
# Both install missing Debian packages first (scripts/bootstrap) and build.

BUILD    ?= build
JOBS     ?= $(shell nproc)
BIN      := $(BUILD)/bin
scenario ?=
# scenario and FORECAST (from the command line or the environment) are text, never expanded
# by make: a `$(shell ...)` in them stays text. They reach scripts/run-scenario through the
# environment of its recipe only, never through a command line, and no sub-make (CMake's
# build) sees them: a make that inherits a variable expands it.
forecast_given := $(if $(filter undefined,$(origin FORECAST)),,1)
override scenario := $(value scenario)
override FORECAST := $(value FORECAST)
unexport scenario FORECAST
MAKEOVERRIDES :=

FUZZ_BUILD   ?= build-fuzz
SANITIZE_BUILD ?= build-sanitize
# Left out under the sanitizers: tests that cap a stage's address space (ASan reserves
# terabytes of it), the allocation policy's own test (ASan's allocator replaces it), and the
# long solver-accuracy runs and client checks (QGIS, xarray,
# Chromium), whose code the other tests run too, so that the run stays near 15 minutes.
SANITIZE_SKIP  ?= hostile_memory|test_allocation_policy|test_value_reference_sado|test_value_solver_exact|test_planners_tidal_exact|qgis|xarray|report
FUZZ_SECONDS ?= 600

.PHONY: all build bootstrap test bench fuzz sanitize clean scenario-run scenario-name
.DELETE_ON_ERROR:

ifeq ($(scenario),)
all: build
else
all: scenario-run
endif

# With scenario=, its name is checked before anything is installed or built.
bootstrap: $(if $(scenario),scenario-name)
	@scripts/bootstrap

$(BUILD)/CMakeCache.txt: | bootstrap
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: bootstrap $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

# The test suite's own packages (QGIS, xarray, Chromium, clang) are installed by `make test`
# only. Beside the suite, a clang build with ASan and UBSan of the libraries, the fuzz targets
# and the tests labelled "sanitize" runs a fixed fuzz smoke and those tests (docs/fuzzing.md).
test: build
	@scripts/bootstrap --test
	@JOBS=$(JOBS) scripts/run-tests $(BUILD) $(FUZZ_BUILD)

# Every tests/bench/bench_*.cpp; each prints a table and one JSON line per measurement.
bench: build
	@for b in $(BIN)/bench_*; do echo "== $$(basename $$b)"; $$b || exit 1; done

# libFuzzer targets (fuzz/), each run FUZZ_SECONDS (docs/fuzzing.md): a clang build of its
# own with ASan and UBSan.
fuzz:
	@scripts/bootstrap --fuzz
	@JOBS=$(JOBS) scripts/sanitizer-smoke $(FUZZ_BUILD) build
	@scripts/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (gcc), in a build of its
# own: any report fails the test that made it; third-party leaks only are suppressed
# (fuzz/lsan.supp, docs/fuzzing.md).
sanitize: bootstrap
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) -- --no-print-directory
	@cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E '$(SANITIZE_SKIP)'

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD) $(SANITIZE_BUILD) out

# The stage chain of a scenario; each stage reruns only when its inputs changed, and the
# products are published as a set only when all stages succeeded (docs/operations.md).
# FORECAST=/data/latest/*.nc replaces the scenario's forecast.path (the stages expand the glob).
# GNU make itself exits 2 whenever a recipe fails, so the last line names the runner's own
# exit status (75: another run holds the lock); cron calls scripts/run-scenario, which exits
# with it (docs/operations.md).
scenario-name: private export TIDEPLAN_SCENARIO := $(scenario)
scenario-name:
	@case "$$TIDEPLAN_SCENARIO" in \
	  ''|.*|*[!A-Za-z0-9._-]*) \
	    printf 'make: scenario=%s: expected the name of a scenarios/NAME.yaml (letters, digits, -, _ and .; not starting with .); for a file elsewhere run scripts/run-scenario FILE\n' "$$TIDEPLAN_SCENARIO" >&2; \
	    exit 2 ;; \
	esac

scenario-run: private export TIDEPLAN_SCENARIO := $(scenario)
scenario-run: private export TIDEPLAN_FORECAST := $(FORECAST)
scenario-run: private export TIDEPLAN_FORECAST_GIVEN := $(forecast_given)
scenario-run: private export TIDEPLAN_MPI_RANKS := $(MPI_RANKS)
scenario-run: build
	@[ -z "$$TIDEPLAN_FORECAST_GIVEN" ] || export FORECAST="$$TIDEPLAN_FORECAST"; \
	status=0; MPI_RANKS="$${TIDEPLAN_MPI_RANKS:-1}" scripts/run-scenario "$$TIDEPLAN_SCENARIO" || status=$$?; \
	if [ $$status -ne 0 ]; then \
	  case $$status in 2) why='bad usage, scenario or input';; 75) why='another run holds the lock; try again later';; *) why='failure';; esac; \
	  echo "make: scripts/run-scenario $$TIDEPLAN_SCENARIO exited with status $$status ($$why)" >&2; \
	fi; \
	exit $$status
