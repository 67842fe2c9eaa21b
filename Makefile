# acsim — two commands do everything on a fresh machine:
#   make demo   build, fly the default F-16 scenario, write demo/out/{flight.csv,flight.png,flight.rrd}
#   make test   build and run every test (cargo tests, clippy, rustfmt, the demo, pytest)
.DEFAULT_GOAL := help
SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c

CARGO ?= cargo
PYTHON ?= python3
TARGET_DIR := $(or $(CARGO_TARGET_DIR),target)
BIN := $(TARGET_DIR)/release/acsim
VENV := .venv
PY := $(VENV)/bin/python
OUT := demo/out
# The CLI is built with the rerun recorder for the demo and the tests.
FEATURES := --features rerun
# Keep rerun quiet and local in builds, demos and tests.
export RERUN_ANALYTICS := 0

.PHONY: help venv build demo test lint cargo-test pytest bench clean

help:
	@echo "make demo   - build, trim the F-16 and fly the demo scenario (CSV, PNG, .rrd in $(OUT)/)"
	@echo "make test   - rustfmt, clippy, cargo tests, the demo and the pytest checks"
	@echo "make bench  - criterion benchmarks (derivative, RK4 step, 60 s flight, trim, linearize)"
	@echo "make venv   - the project's Python environment ($(VENV), pinned by requirements.txt)"

$(VENV)/.installed: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
	touch $@

venv: $(VENV)/.installed

build:
	$(CARGO) build --release $(FEATURES)

demo: build venv
	mkdir -p $(OUT)
	# xcg = 0.3: statically stable (at 0.35 the open-loop F-16 diverges in pitch, root +0.1/s).
	$(BIN) simulate --aircraft f16 --xcg 0.3 --vt-fps 600 --alt-ft 10000 \
	    --duration-s 60 --dt-s 0.01 --integrator rk4 \
	    --schedule demo/scenario.csv --schedule-relative \
	    --out $(OUT)/flight.csv --rrd $(OUT)/flight.rrd
	$(PY) demo/plot_flight.py $(OUT)/flight.csv $(OUT)/flight.png \
	    --title "acsim F-16: 600 ft/s, 10 000 ft, doublet, turn and roll"
	@echo
	@echo "demo outputs:"
	@echo "  $(OUT)/flight.csv   trajectory (t_s, states, controls, outputs)"
	@echo "  $(OUT)/flight.png   plots of the key variables"
	@echo "  $(OUT)/flight.rrd   rerun recording: open with '$(VENV)/bin/rerun $(OUT)/flight.rrd'"
	@echo "                      (or any rerun viewer >= 0.36: pip install rerun-sdk)"

test: lint cargo-test pytest

lint:
	$(CARGO) fmt --all --check
	$(CARGO) clippy --workspace --all-targets $(FEATURES) -- -D warnings

cargo-test:
	$(CARGO) test --workspace $(FEATURES)

pytest: demo
	$(PY) -m pytest -q tests/python

bench:
	$(CARGO) bench --bench core --bench analysis

clean:
	rm -rf $(OUT) $(VENV)
	$(CARGO) clean
