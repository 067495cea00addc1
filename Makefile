# Thin wrapper over CMake presets. `make demo` and `make test` do all set-up themselves.
JOBS ?= $(shell nproc)
DEMO_CASE ?= cases/filter2d/case.toml
BUILD := build/release
FRAZIL := $(BUILD)/src/app/frazil

.PHONY: all deps build demo test test-unit sanitize fuzz bench format format-check clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	$(FRAZIL) run $(DEMO_CASE)
	@echo "results: results/filter2d/ (figures in results/filter2d/figures/, open fields.pvd in ParaView)"

# Tests run in parallel processes; one OpenMP thread each avoids oversubscribing the cores.
test: build
	OMP_NUM_THREADS=1 ctest --preset release -j $(JOBS)

test-unit: build
	OMP_NUM_THREADS=1 ctest --preset release -j $(JOBS) -L unit

sanitize: deps
	@cmake --preset sanitize >/dev/null
	@cmake --build --preset sanitize -j $(JOBS)
	OMP_NUM_THREADS=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --preset sanitize -j $(JOBS) -L unit

fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target fuzz_case_reader fuzz_checkpoint_reader fuzz_msh_reader
	@mkdir -p build/fuzz/corpus build/fuzz/corpus_checkpoint build/fuzz/corpus_msh
	build/fuzz/tests/fuzz/fuzz_case_reader -max_total_time=$${FUZZ_SECONDS:-60} \
	  -artifact_prefix=build/fuzz/ build/fuzz/corpus tests/fuzz/corpus
	build/fuzz/tests/fuzz/fuzz_checkpoint_reader -max_total_time=$${FUZZ_SECONDS:-60} \
	  -artifact_prefix=build/fuzz/checkpoint- build/fuzz/corpus_checkpoint tests/fuzz/corpus_checkpoint
	build/fuzz/tests/fuzz/fuzz_msh_reader -max_total_time=$${FUZZ_SECONDS:-60} \
	  -artifact_prefix=build/fuzz/msh- build/fuzz/corpus_msh tests/fuzz/corpus_msh

bench: build
	@for b in $(BUILD)/bench/bench_*; do echo "== $$b"; $$b --benchmark_min_time=0.2; done

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	@git ls-files '*.cpp' '*.hpp' | xargs -r clang-format --dry-run -Werror

clean:
	rm -rf build
