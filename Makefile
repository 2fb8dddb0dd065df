# SPDX-License-Identifier: GPL-3.0-or-later
# Brisance: `make demo` runs the quick-start scenario, `make test` runs the test suite.
# Both install the Debian packages they need when missing (as root, via apt-get).

BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES = g++ cmake make pkg-config libgmsh-dev libtomlplusplus-dev libcli11-dev libfmt-dev \
           nlohmann-json3-dev libeigen3-dev libsuitesparse-dev libcairo2-dev libgtest-dev libbenchmark-dev python3-numpy python3-meshio clang-format

.PHONY: all deps configure build demo test test-all bench format clean

all: build

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  SUDO=$$([ "$$(id -u)" -eq 0 ] || echo sudo); \
	  export DEBIAN_FRONTEND=noninteractive; \
	  $$SUDO apt-get install -y -q --no-install-recommends $$missing || \
	  { $$SUDO apt-get update -q && $$SUDO apt-get install -y -q --no-install-recommends $$missing; }; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/bin/brisance run examples/quickstart/scenario.toml -o results/quickstart --overwrite
	@echo "Results are in results/quickstart/ (open results/quickstart/fields.pvd in ParaView)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

test-all: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/brisance_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

format:
	tools/check_format.sh --fix

clean:
	rm -rf $(BUILD)
