# Two commands do all the set-up: `make demo` runs the default pipeline, `make test` the tests.
# Both install the Debian packages first (scripts/install-deps.sh does nothing when they are there).
# `make test` also makes a small Python virtual environment ($(PYTHON_ENV): NumPy, Gymnasium,
# pytest, nanobind) and builds the Python package's extension with it, so ctest runs its pytest
# suite as well. `make test-sb3` runs the tests that need Stable-Baselines3 and PyTorch in a
# second environment ($(SB3_ENV), several GB).
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
RUN ?= runs/demo
PYTHON_ENV ?= $(BUILD)/venv
SB3_ENV ?= $(BUILD)/venv-sb3

.PHONY: all deps configure build test test-sb3 demo clean python-env

all: build

deps:
	@CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/install-deps.sh

# The Python extension is built whenever the virtual environment is there (after `make test`).
# A new build folder gets Ninja (install-deps.sh installs it): Make's generator compiles a
# library's sources only once the libraries it links are built, which left one of two cores idle
# for much of a clean build; a folder made before keeps its generator.
configure: deps
	@generator=""; [ -f $(BUILD)/CMakeCache.txt ] || ! command -v ninja > /dev/null || generator="-G Ninja"; \
	cmake -S . -B $(BUILD) $$generator -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) \
	  $$(test -x $(PYTHON_ENV)/bin/python && echo -DHERNAV_PYTHON=ON -DPython_EXECUTABLE=$(abspath $(PYTHON_ENV))/bin/python) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

python-env: deps
	@scripts/python-env.sh $(PYTHON_ENV)

test: python-env
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-sb3: python-env
	@$(MAKE) --no-print-directory build
	@scripts/python-env.sh $(SB3_ENV) python/requirements-sb3.txt
	@PYTHONPATH=$(abspath $(BUILD))/python HERNAV_BINARY=$(abspath $(BUILD))/bin/hernav OMP_NUM_THREADS=1 \
	  $(SB3_ENV)/bin/python -m pytest -q -p no:cacheprovider -m sb3 python/tests

# The demo builds the binary alone (the test programs are `make test`'s), after saying how long
# a clean build took on this CPU (scripts/demo_plan.py --build; demo.sh plans the stages).
demo: configure
	@if command -v python3 > /dev/null; then python3 scripts/demo_plan.py --build || true; fi
	@cmake --build $(BUILD) -j $(JOBS) --target hernav
	@scripts/demo.sh $(BUILD)/bin/hernav $(RUN)

clean:
	rm -rf $(BUILD)
