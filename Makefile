# hycoast: the two commands of the README, plus benchmarks.
#   make run    install what is missing, build, run the default scene end to end (CPU)
#   make test   the same set-up, then every test (ctest)
#   make bench  the benchmarks under bench/ (tables on stdout, results in build/bench/)
# Variables: BUILD (build folder), JOBS, PYTHON (an interpreter with Debian's
# numpy/scipy/netCDF4/xarray/matplotlib), SCENE (folder under cases/),
# CMAKE_FLAGS (e.g. -DHYCOAST_CPU_ONLY=ON), CTEST_FLAGS (e.g. -L format).
BUILD ?= build
JOBS ?= $(shell nproc)
PYTHON ?= /usr/bin/python3
SCENE ?= flat_flume
CMAKE_FLAGS ?=
CTEST_FLAGS ?=
BUILD_ABS := $(abspath $(BUILD))

.PHONY: all deps configure build run test bench clean

all: build

deps:
	@sh scripts/install-deps.sh

configure: deps
	@mkdir -p $(BUILD)
	@cmake -S . -B $(BUILD) -DHYCOAST_PYTHON=$(PYTHON) $(CMAKE_FLAGS) > $(BUILD)/configure.log 2>&1 \
	  || { cat $(BUILD)/configure.log; exit 1; }

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@test -f cases/$(SCENE)/Makefile || { echo "make run: cases/$(SCENE)/Makefile does not exist yet"; exit 1; }
	$(MAKE) -C cases/$(SCENE) all BUILD=$(BUILD_ABS) PYTHON=$(PYTHON)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_FLAGS)

bench: build
	cmake --build $(BUILD) --target bench

clean:
	rm -rf $(BUILD)
