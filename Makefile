# Two commands do all the set-up: `make demo` runs the default pipeline, `make test` the tests.
# Both install the Debian packages first (scripts/install-deps.sh does nothing when they are there).
# `make test` also makes a Python virtual environment ($(PYTHON_ENV), scripts/python-env.sh) and
# builds the Python package's extension with it, so ctest runs its pytest suite as well.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
RUN ?= runs/demo
PYTHON_ENV ?= $(BUILD)/venv

.PHONY: all deps configure build test demo clean python-env

all: build

deps:
	@scripts/install-deps.sh

# The Python extension is built whenever the virtual environment is there (after `make test`).
configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) \
	  $$(test -x $(PYTHON_ENV)/bin/python && echo -DHERNAV_PYTHON=ON -DPython_EXECUTABLE=$(abspath $(PYTHON_ENV))/bin/python) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

python-env:
	@scripts/python-env.sh $(PYTHON_ENV)

test: python-env
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/bin/hernav $(RUN)

clean:
	rm -rf $(BUILD)
