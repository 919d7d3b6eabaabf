# The two commands of the README's quick start. Each does all of its own set-up:
# installs missing Debian packages, configures and builds, then runs.
#   make verify   the verification suite on data/, summary on the terminal, reports in $(REPORT_DIR)
#   make test     every test, in the release build and in the sanitizer build
# Tests labelled "long" (studies) are left out; run them with `make test-long`.

JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
WERROR     ?= ON
REPORT_DIR ?= build/verify-report
CMAKE_FLAGS = -DVACUUMATICS_WERROR=$(WERROR)

.PHONY: verify test test-long bench deps release sanitize clean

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

test: release sanitize
	ctest --preset release -j $(JOBS)
	ctest --preset sanitize -j $(JOBS)

test-long: release
	ctest --test-dir build/release -L long --output-on-failure

bench: release
	@for b in build/release/bench/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf build
