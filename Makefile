# make demo: set up everything, then run every seed experiment into mobman-out/.
# make test: set up everything, then ctest (C++, under AddressSanitizer and UBSan) and pytest (Python).
# make sanitize: the C++ tests under AddressSanitizer and UBSan (make test's ctest).
# make fuzz: each fuzz harness (fuzz/) for FUZZ_TIME seconds.
# make mutate: the mutation suite (tests/mutation/mutants.toml, docs/testing.md).
# Set-up: Debian packages (when missing), .venv, the package with its test extras.
SHELL := /bin/bash
PY ?= python3
VENV := .venv
BUILD := build/cpp
JOBS ?= $(shell nproc)
# chromium and chromium-driver: the replay page's tests in a real browser (tests/python/test_viewer_browser.py).
DEB_PACKAGES := build-essential cmake pkg-config libeigen3-dev liborocos-kdl-dev liburdfdom-dev \
                libgtest-dev libbenchmark-dev libcereal-dev python3-pykdl python3-venv ninja-build \
                chromium chromium-driver
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all demo test system-deps venv install cpp-test py-test sanitize fuzz bench mutate clean

all: test

system-deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/bin/python:
	$(PY) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip

venv: system-deps $(VENV)/bin/python

# The build reuses its work: the build requirements (pyproject.toml's
# [build-system] requires, read from there) are installed into .venv once,
# and pip builds without isolation, so that the build tree
# (build/<wheel tag>, pyproject.toml) keeps the same paths from run to run
# and recompiles only what changed; pip runs at all only when a file that goes
# into the package is newer than the last install (INSTALL_STAMP).
BUILD_DEPS_STAMP := $(VENV)/.build-requires
INSTALL_STAMP := $(VENV)/.mobman-installed
INSTALL_SOURCES := $(shell find cpp python cmake -type f -not -path '*/__pycache__/*') \
                   CMakeLists.txt pyproject.toml README.md

$(BUILD_DEPS_STAMP): pyproject.toml | venv
	$(VENV)/bin/python -c 'import tomllib; print(*tomllib.load(open("pyproject.toml", "rb"))["build-system"]["requires"], sep="\n")' > $@.txt
	$(VENV)/bin/pip install -q -r $@.txt
	touch $@

$(INSTALL_STAMP): $(INSTALL_SOURCES) $(BUILD_DEPS_STAMP) | venv
	$(VENV)/bin/pip install -q --no-build-isolation ".[test]"
	@# PyKDL (Debian's python3-pykdl) is used as an oracle and a peer in tests and bench/.
	@site=$$($(VENV)/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])'); \
	for f in /usr/lib/python3/dist-packages/PyKDL*.so; do [ -e "$$f" ] && ln -sf "$$f" "$$site/"; done; true
	touch $@

install: venv $(INSTALL_STAMP)

demo: install
	$(VENV)/bin/mobman demo --out mobman-out

# The C++ builds find ProxSuite (a build requirement, pyproject.toml) in .venv.
CMAKE_PY := -DPython_EXECUTABLE=$(abspath $(VENV))/bin/python

# The C++ tests run in the sanitized build (below; docs/design.md, "Build"):
# its library is the one build of the C++ core besides the package's, and the
# C++ examples build against the pip-installed package in .venv, as a user's.
cpp-test: install sanitize

# The oracles (Pinocchio, PyKDL) are installed above: a missing one fails
# the run instead of skipping its tests (tests/python/conftest.py); the
# hypothesis profile "ci" draws the same examples on every run. One pytest
# worker per CPU (pytest-xdist), each given whole test files (--dist loadfile),
# so that a module's fixture (an experiment run once for its file's tests) still
# runs once: 6.1 min on one worker, 3.2-3.8 min on two (2 vCPU).
py-test: install
	MOBMAN_REQUIRE_ORACLES=1 HYPOTHESIS_PROFILE=ci $(VENV)/bin/python -m pytest -q -n $(JOBS) --dist loadfile

test: install cpp-test py-test

# A finding stops the test program with a non-zero status (ctest fails):
# halt_on_error for ASan, -fno-sanitize-recover (CMakeLists.txt) for UBSan.
SANITIZE_BUILD := build/sanitize
SANITIZE_ENV := ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_init_order=1:check_initialization_order=1 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
sanitize: install
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DMOBMAN_SANITIZE=ON -DMOBMAN_BUILD_TESTS=ON \
	  -DMOBMAN_EXAMPLE_PREFIX=$(abspath $(VENV)) $(CMAKE_PY)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS)

# Each harness of fuzz/ for FUZZ_TIME seconds (corpus and findings in
# build/fuzz/NAME); the first finding stops it with its input saved.
FUZZ_TIME ?= 300
FUZZ_HARNESSES := urdf toml_config arrays
fuzz: install
	@for h in $(FUZZ_HARNESSES); do \
	  echo "fuzz: $$h for $(FUZZ_TIME) s"; \
	  $(VENV)/bin/python fuzz/run.py $$h -max_total_time=$(FUZZ_TIME) -timeout=10 -print_final_stats=1 || exit 1; \
	done

# The mutants of tests/mutation/mutants.toml one at a time, against the
# incremental build of build/cpp (C++) and the installed package (Python);
# MUTANTS="id ..." runs only those. Not part of make test: each C++ mutant
# recompiles what includes its file (minutes). Report: build/mutation/.
MUTANTS ?=
# mutmut (Python, tests/mutation/mutmut.toml) runs after the listed mutants,
# unless MUTANTS selects some of those; it is installed here, not in the test extras.
MUTMUT_VERSION := 3.10.0
mutate: install
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DMOBMAN_BUILD_TESTS=ON $(CMAKE_PY)
	cmake --build $(BUILD) -j $(JOBS) --target mobman_tests
	$(VENV)/bin/python tests/mutation/run.py --build $(BUILD) $(if $(MUTANTS),--only $(MUTANTS))
	$(if $(MUTANTS),,$(VENV)/bin/pip install -q mutmut==$(MUTMUT_VERSION) && $(VENV)/bin/python tests/mutation/mutmut_run.py)

# Pinocchio's C++ headers come from the pin wheel in .venv (header-only, so
# they are compiled with mobman's flags); two builds: portable -O3 (as the
# wheel) and -march=native. compare.py runs both (bench_kinematics: the arm;
# bench_whole_body and bench_whole_body_dynamics: the arm on the base, whose
# robot the venv's mobman writes)
# and times the Python peers;
# it is pinned to one CPU (BENCH_CPU) for stable figures.
BENCH_CPU ?= 1
bench: install
	@pin=$$($(VENV)/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')/cmeel.prefix; \
	py=$(CURDIR)/$(VENV)/bin/python; \
	cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DMOBMAN_BUILD_BENCH=ON -DMOBMAN_PIN_PREFIX=$$pin \
	  -DMOBMAN_BENCH_PYTHON=$$py $(CMAKE_PY) && \
	cmake -S . -B build/bench-native -DCMAKE_BUILD_TYPE=Release -DMOBMAN_BUILD_BENCH=ON -DMOBMAN_NATIVE=ON \
	  -DMOBMAN_PIN_PREFIX=$$pin -DMOBMAN_BENCH_PYTHON=$$py $(CMAKE_PY)
	cmake --build build/bench -j $(JOBS)
	cmake --build build/bench-native -j $(JOBS)
	taskset -c $(BENCH_CPU) $(VENV)/bin/python bench/compare.py \
	  --bench-exe build/bench/bench/bench_kinematics --bench-exe build/bench-native/bench/bench_kinematics \
	  --whole-body-exe build/bench/bench/bench_whole_body --whole-body-exe build/bench-native/bench/bench_whole_body \
	  --whole-body-exe build/bench/bench/bench_whole_body_dynamics \
	  --whole-body-exe build/bench-native/bench/bench_whole_body_dynamics

clean:
	rm -rf build $(VENV) mobman-out
