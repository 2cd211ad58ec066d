# Zero2Skill — the two commands a user types are `make run` and `make test`; both set up first.
SHELL := /bin/bash
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.setup-stamp
APT_PACKAGES := libegl1 libgl1-mesa-dri libgomp1 libusb-1.0-0 libudev1
# Only the tests need these: a browser (the operator page in headless Chromium) and FFmpeg's
# libraries (LeRobot's video decoder in the export's conformance test).
TEST_APT_PACKAGES := chromium chromium-driver libavcodec59 libavformat59 libavutil57 libswscale6 \
	libswresample4 libavdevice59 libavfilter8
export MUJOCO_GL ?= egl
export PYTHONPATH := $(CURDIR)

.PHONY: setup system-packages test-packages apt-install run up test check lint format bench experiments clean lerobot-check

setup: $(STAMP)

# System packages: Mesa EGL for MuJoCo offscreen rendering, libusb/libgomp for open3d.
system-packages:
	@$(MAKE) --no-print-directory apt-install PACKAGES="$(APT_PACKAGES)"

test-packages:
	@$(MAKE) --no-print-directory apt-install PACKAGES="$(TEST_APT_PACKAGES)"

apt-install:
	@missing=""; for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing system packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(STAMP): pyproject.toml
	@$(MAKE) --no-print-directory system-packages
	@test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	@touch $(STAMP)

# The whole cell (deploy/cell.yaml) and a demo collection run in sim; Ctrl-C stops everything.
run: setup
	$(BIN)/z2s up --demo

# The cell without a demo run: start runs with the REST API (README).
up: setup
	$(BIN)/z2s up

# The suite on TEST_WORKERS processes (each with its own Zenoh router, cells and ports), a
# test file to one process so its module fixtures (a running cell) start once.
TEST_WORKERS ?= 2
test: check test-packages
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) --dist loadfile

check: setup
	$(BIN)/ruff format --check .
	$(BIN)/ruff check .
	$(BIN)/mypy

format: setup
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: setup
	$(BIN)/python -m bench

# The report's experiments in sim, regenerated with fixed seeds (hours: see README);
# CONFIG=small runs every step once on one episode per source; RESUME=1 goes on with a stopped run;
# REDEPLOY=1 with it deploys the saved policies again (their training kept); RERUN="exp1:scripted"
# with it runs those stages again and what is built on them.
CONFIG ?= full
experiments: setup
	$(BIN)/python -m experiments --config $(CONFIG) $(if $(RESUME),--resume) $(if $(REDEPLOY),--redeploy) $(if $(RERUN),--rerun $(RERUN))

# The export read by LeRobot 0.6 too (make test reads it with LeRobot 0.4.4), in its own Python
# 3.12 virtualenv made once under ~/.cache/zero2skill (its CUDA torch: a 5.4 GB download);
# `make test` then runs the check on it as well.
lerobot-check: setup
	Z2S_LEROBOT_INSTALL=1 $(BIN)/python -m pytest -q -k lerobot tests/e2e/test_lerobot_export.py

clean:
	rm -rf $(VENV) var .pytest_cache .mypy_cache .ruff_cache
