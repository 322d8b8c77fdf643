# rcbf: the two commands of the README's quick start are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
RUNS ?= 100
SEED ?= 1
OUT ?= results

.PHONY: all deps configure build test demo bench clean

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

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
