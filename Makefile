# The two commands of the README's quick start. Each does all of its own set-up:
# installs missing Debian packages, configures and builds, then runs.
#   make verify   the verification suite on data/, summary on the terminal, reports in $(REPORT_DIR)
#                 (make verify-long: its long tier, reports in $(REPORT_DIR)-long)
#   make test     every test, in the release build and in the sanitizer build
# Tests labelled "long" (studies) are left out; run them with `make test-long`.

JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
WERROR     ?= ON
REPORT_DIR ?= build/verify-report
CMAKE_FLAGS = -DVACUUMATICS_WERROR=$(WERROR)

.PHONY: verify verify-long test test-long bench deps release sanitize clean fuzz python

deps:
	@scripts/install-deps.sh

release: deps
	@cmake --preset release $(CMAKE_FLAGS) > build-release-configure.log 2>&1 || (cat build-release-configure.log; exit 1)
	@rm -f build-release-configure.log
	cmake --build --preset release -j $(JOBS)

sanitize: deps
	@cmake --preset sanitize $(CMAKE_FLAGS) > build-sanitize-configure.log 2>&1 || (cat build-sanitize-configure.log; exit 1)
	@rm -f build-sanitize-configure.log
	cmake --build --preset sanitize -j $(JOBS)

verify: release
	build/release/cli/vacuumatics verify --data data --out $(REPORT_DIR)

# The long tier: every scenario's [long] settings (the finest bead sizes, the stiffest membranes).
verify-long: release
	build/release/cli/vacuumatics verify --long --data data --out $(REPORT_DIR)-long

test: release sanitize
	ctest --preset release -j $(JOBS)
	ctest --preset sanitize -j $(JOBS)

test-long: release
	ctest --test-dir build/release -L long --output-on-failure

bench: release
	@for b in build/release/bench/bench_*; do echo "== $$b"; $$b; done
	@echo "== bench/python_calc_sweep.py"; PYTHONPATH=build/release/python /usr/bin/python3 bench/python_calc_sweep.py

# The Python module alone (it is also part of the release build): build/release/python/vacuumatics*.so
python: deps
	@cmake --preset release $(CMAKE_FLAGS) > build-release-configure.log 2>&1 || (cat build-release-configure.log; exit 1)
	@rm -f build-release-configure.log
	cmake --build --preset release -j $(JOBS) --target vacuumatics_python
	@echo "import it with: PYTHONPATH=$(CURDIR)/build/release/python python3 -c 'import vacuumatics'"

clean:
	rm -rf build

# libFuzzer over every reader, FUZZ_SECONDS each (default 60), starting from the committed corpus;
# new inputs stay in build/fuzz/corpus, crashes in build/fuzz/crashes (add each to
# tests/fuzz/regressions/<harness>/ once fixed: CI replays them in `make test`).
FUZZ_SECONDS ?= 60
FUZZ_HARNESSES = scene_reader disk_csv scenario restart cli_numbers figures
fuzz:
	@scripts/install-deps.sh --fuzz
	@cmake --preset fuzz > build-fuzz-configure.log 2>&1 || (cat build-fuzz-configure.log; exit 1)
	@rm -f build-fuzz-configure.log
	cmake --build --preset fuzz -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_HARNESSES))
	@mkdir -p build/fuzz/crashes
	@for h in $(FUZZ_HARNESSES); do \
	  mkdir -p build/fuzz/corpus/$$h && cp -n tests/fuzz/corpus/$$h/* build/fuzz/corpus/$$h/ 2>/dev/null; \
	  echo "== fuzz_$$h for $(FUZZ_SECONDS) s"; \
	  build/fuzz/tests/fuzz/fuzz_$$h build/fuzz/corpus/$$h -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=4096 \
	    -artifact_prefix=build/fuzz/crashes/$$h- -print_final_stats=1 2>&1 | grep -E "stat::number_of_executed_units|ERROR|SUMMARY" ; \
	done
