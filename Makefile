# rcbf: the two commands of the README's quick start are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
RUNS ?= 100
SEED ?= 1
OUT ?= results

.PHONY: all deps configure build test demo bench clean sanitize tsan fuzz

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The whole test suite (CTest runs every GoogleTest case).
test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

# The paper's experiment: nominal vs robust CBF-CLF-QP on RUNS random (load, stones) draws, and the 15 kg figures.
demo: build
	@$(BUILD)/rcbf campaign --runs $(RUNS) --seed $(SEED) --jobs $(JOBS) --out $(OUT)/campaign --resume
	@# A walk that fails its constraints exits 1: that is a result (see its summary.json), not an error of the
	@# demo; any other non-zero exit (bad input 2, a crash) stops it.
	@$(BUILD)/rcbf walk --controller robust --load 15 --seed 3 --out $(OUT)/walk_robust_15kg; rc=$$?; \
	  if [ $$rc -eq 1 ]; then echo "demo: the robust walk failed its constraints (see $(OUT)/walk_robust_15kg/summary.json)"; \
	  elif [ $$rc -ne 0 ]; then exit $$rc; fi
	@$(BUILD)/rcbf walk --controller nominal --load 15 --seed 3 --out $(OUT)/walk_nominal_15kg; rc=$$?; \
	  if [ $$rc -eq 1 ]; then echo "demo: the nominal walk failed its constraints, as the nominal controller does on this terrain"; \
	  elif [ $$rc -ne 0 ]; then exit $$rc; fi
	@echo "demo: results in $(OUT)/ (campaign/summary.json, walk_*_15kg/summary.json and fig*.png)"

bench: build
	@$(BUILD)/rcbf bench qp
	@$(BUILD)/rcbf bench dynamics
	@$(BUILD)/rcbf bench control

# Reliability gates (docs/reliability.md). Each has its own build folder; the sanitizer builds skip the benchmarks and
# the Python module (an instrumented extension needs the sanitizer runtime preloaded into an uninstrumented python3).
SAN_FLAGS = -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DRCBF_BUILD_BENCH=OFF -DRCBF_BUILD_PYTHON=OFF
SAN_DIR = $(CURDIR)/scripts/sanitizers
# Every report ends its program with a non-zero exit (with -fno-sanitize-recover=all), so any report fails its test.
export ASAN_OPTIONS ?= halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS ?= halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS ?= suppressions=$(SAN_DIR)/lsan.supp:print_suppressions=0
export TSAN_OPTIONS ?= halt_on_error=1:second_deadlock_stack=1:suppressions=$(SAN_DIR)/tsan.supp
SECONDS ?= 60
FUZZ_RUNS ?= 1000000

# AddressSanitizer + UndefinedBehaviorSanitizer (GCC, -O1): the whole test suite.
sanitize: deps
	@cmake -S . -B build-asan $(SAN_FLAGS) -DRCBF_SANITIZE=address,undefined > build-asan.configure.log 2>&1 || (cat build-asan.configure.log; exit 1)
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ctest --output-on-failure -j $(JOBS) --timeout 1800 -E 'CliMpi'
	@# The MPI ranks with the slow (DWARF) unwinder: OpenMPI is built without frame pointers, so the fast unwinder's
	@# leak stacks end in "<unknown module>" and lsan.supp's library names cannot match (docs/reliability.md).
	@cd build-asan && ASAN_OPTIONS=$(ASAN_OPTIONS):fast_unwind_on_malloc=0 ctest --output-on-failure -j $(JOBS) --timeout 1800 -R 'CliMpi'

# ThreadSanitizer (GCC, -O1): the campaign, stress, determinism and shared-model tests, and a campaign and a stress
# suite of the CLI, 2 threads each. Not the MPI tests: OpenMPI is uninstrumented and its progress threads and
# shared-memory transport touch memory TSan cannot see being synchronised (docs/reliability.md).
TSAN_TESTS = Campaign|Stress|Shards|ControlModelThreads|Jobs|Determin
tsan: deps
	@cmake -S . -B build-tsan $(SAN_FLAGS) -DRCBF_SANITIZE=thread > build-tsan.configure.log 2>&1 || (cat build-tsan.configure.log; exit 1)
	@cmake --build build-tsan -j $(JOBS) --target rcbf_cli test_walking_experiment test_walking_stance test_apps
	@cd build-tsan && ctest --output-on-failure -j $(JOBS) --timeout 1800 -R '$(TSAN_TESTS)' -E 'CliMpi|NOT_BUILT'
	@rm -rf build-tsan/campaign build-tsan/stress
	@build-tsan/rcbf campaign --runs 8 --seed 1 --jobs 2 --out build-tsan/campaign
	@build-tsan/rcbf stress --runs 4 --seed 1 --jobs 2 --scenarios paper,anywhere --controllers robust,adaptive --out build-tsan/stress
	@echo "tsan: no report"

# libFuzzer (clang-14, ASan + UBSan): builds fuzz/ as fuzzers and runs each target for SECONDS or FUZZ_RUNS
# executions (whichever comes first), JOBS targets at a time (one core each), from its committed corpus
# (fuzz/corpus/NAME, read only).
fuzz: deps
	@cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
	  -DRCBF_FUZZ=ON -DRCBF_SANITIZE=address,undefined -DRCBF_BUILD_TESTS=OFF -DRCBF_BUILD_BENCH=OFF -DRCBF_BUILD_PYTHON=OFF \
	  > build-fuzz.configure.log 2>&1 || (cat build-fuzz.configure.log; exit 1)
	@cmake --build build-fuzz -j $(JOBS) --target rcbf_fuzzers
	@JOBS=$(JOBS) bash scripts/run-fuzz build-fuzz $(SECONDS) $(FUZZ_RUNS)

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
