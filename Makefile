# Set-up and the two jobs of the README. Runs as root on a fresh Debian machine (apt for GL).
PYTHON ?= python3
GL_PACKAGES := libegl1 libgl1-mesa-dri libopengl0 libosmesa6
SANDBOX_PACKAGES := bubblewrap  # the sandbox of plug-in agents (eval/isolation/sandbox.py)
TEST_PACKAGES := chromium  # the browser test of `sgolam report` (headless; only `make test` needs it)
# Debian's own python3 comes without pip and venv (python3-pip, python3-venv): installed when missing.
PYTHON_PACKAGES := $(shell $(PYTHON) -m pip --version >/dev/null 2>&1 || echo python3-pip) \
                   $(shell $(PYTHON) -c "import ensurepip" >/dev/null 2>&1 || echo python3-venv)
PACKAGES ?= $(GL_PACKAGES) $(SANDBOX_PACKAGES) $(PYTHON_PACKAGES)

.PHONY: setup system-packages eval test bench

system-packages:
	@missing=$$(for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	  else echo "missing Debian packages: $$missing (run: sudo apt-get install $$missing)"; exit 1; fi; \
	fi

# The exact versions the suite passed with (requirements.lock, with hashes), installed by uv: the
# same set on every machine and every day, whatever was released since. pyproject.toml keeps the
# ranges for those who install sgolam into an environment of their own.
LOCK := requirements.lock
UV_VERSION := 0.13.15
UV := $(PYTHON) -m uv
# An interpreter of the system's own (Debian 12's /usr/bin/python3 is marked EXTERNALLY-MANAGED)
# takes packages only with this flag, which the README's as-root set-up means; a venv needs none.
SYSTEM_FLAG := $(shell $(PYTHON) -c "import os, sys, sysconfig; print('--break-system-packages' if sys.prefix == sys.base_prefix and os.path.exists(os.path.join(sysconfig.get_path('stdlib'), 'EXTERNALLY-MANAGED')) else '')" 2>/dev/null)
SGOLAM := $(PYTHON) -m sgolam_cli.cli  # the `sgolam` command of $(PYTHON)'s environment, on the PATH or not

# Bytecode compiled at install (uv leaves it to the first import otherwise): a process that cannot
# write __pycache__ (a sandboxed plug-in; any process under PYTHONDONTWRITEBYTECODE) would compile
# ~1,100 modules again at every start, about 3 s a process here.
setup: system-packages
	$(PYTHON) -m pip install -q --disable-pip-version-check $(SYSTEM_FLAG) "uv==$(UV_VERSION)"
	$(UV) pip install -q --python $(PYTHON) $(SYSTEM_FLAG) --compile-bytecode --require-hashes -r $(LOCK)
	$(UV) pip install -q --python $(PYTHON) $(SYSTEM_FLAG) --no-deps -e .
	$(PYTHON) -m compileall -q sgolam_cli
	@if command -v pyenv >/dev/null 2>&1; then pyenv rehash; fi  # pyenv's shims (pip's hook does it; uv has none)

eval: setup
	$(SGOLAM) eval episodes/val.json

test: PACKAGES = $(GL_PACKAGES) $(SANDBOX_PACKAGES) $(PYTHON_PACKAGES) $(TEST_PACKAGES)
test: setup
	$(PYTHON) -m pytest -q

# Writes requirements.lock anew from pyproject.toml's ranges: the newest releases they allow.
# Commit it only once `make test` passes with it.
.PHONY: lock test-latest
lock:
	$(PYTHON) -m pip install -q --disable-pip-version-check $(SYSTEM_FLAG) "uv==$(UV_VERSION)"
	$(UV) pip compile pyproject.toml --extra test --python-version 3.11 \
	  --python-platform x86_64-manylinux_2_28 --generate-hashes --no-header -q -o $(LOCK)

# The canary: the suite in a fresh virtual environment with the newest releases pyproject.toml
# allows (no lock), so a release that breaks sgolam shows here before a lock refresh takes it.
LATEST_VENV ?= /tmp/sgolam-latest
test-latest: PACKAGES = $(GL_PACKAGES) $(SANDBOX_PACKAGES) $(PYTHON_PACKAGES) $(TEST_PACKAGES)
test-latest: system-packages
	rm -rf $(LATEST_VENV) && $(PYTHON) -m venv $(LATEST_VENV)
	$(LATEST_VENV)/bin/python -m pip install -q --disable-pip-version-check "uv==$(UV_VERSION)"
	$(LATEST_VENV)/bin/python -m uv pip install -q --python $(LATEST_VENV)/bin/python --compile-bytecode --upgrade -e ".[test]"
	$(LATEST_VENV)/bin/python -m compileall -q sgolam_cli
	$(LATEST_VENV)/bin/python -m uv pip list --python $(LATEST_VENV)/bin/python | grep -iE "^(mujoco(-core)?|pyopengl|numpy|pandas|opencv-python-headless|scipy) "
	$(LATEST_VENV)/bin/python -m pytest -q

bench: setup
	$(SGOLAM) bench

# The shipped scenes and episodes, regenerated from fixed seeds (train/test likewise, not committed).
# Two worlds: the realistic style (scenes/, episodes/: the main job) and the clean style of the
# first benchmark (scenes/clean/, episodes/clean/: exact goals, box furniture, all 8 cylinders).
SEEDS_MINIVAL := 100
SEEDS_VAL := 200
HOUSEEXPO := data/houseexpo/house_expo_room_0000.json
CLEAN := scenes/clean
.PHONY: data realistic-data clean-data train-data test-data heldout-data
data: realistic-data clean-data

realistic-data:
	rm -rf scenes/minival scenes/val
	sgolam scenes generate --split minival --count 2 --seed $(SEEDS_MINIVAL) --max-footprint 95 --style realistic
	sgolam scenes generate --split val --count 10 --seed $(SEEDS_VAL) --style realistic
	sgolam scenes import $(HOUSEEXPO) --format houseexpo --split val --furnish-seed $(SEEDS_VAL) --style realistic
	sgolam episodes generate --split minival --goals 3 --count 4 --seed $(SEEDS_MINIVAL) --out episodes/minival.json
	sgolam episodes generate --split val --goals 3 --count 110 --seed $(SEEDS_VAL) --out episodes/val.json
	sgolam episodes generate --split val --goals 1 --count 110 --seed $(SEEDS_VAL)1 --out episodes/1_ON/val.json
	sgolam episodes generate --split val --goals 2 --count 110 --seed $(SEEDS_VAL)2 --out episodes/2_ON/val.json
	sgolam episodes generate --split val --goals 5 --distractors 3 --track multion2022 --count 110 --seed $(SEEDS_VAL)5 --out episodes/5_ON/val.json
	sgolam episodes generate --split val --goals 3 --distractors 5 --track multion2023-cylinders --count 110 --seed $(SEEDS_VAL)23 --out episodes/2023_cylinders/val.json

clean-data:
	rm -rf $(CLEAN)
	sgolam scenes generate --root $(CLEAN) --split minival --count 2 --seed $(SEEDS_MINIVAL) --max-footprint 95
	sgolam scenes generate --root $(CLEAN) --split val --count 10 --seed $(SEEDS_VAL)
	sgolam scenes import $(HOUSEEXPO) --root $(CLEAN) --format houseexpo --split val --furnish-seed $(SEEDS_VAL)
	sgolam episodes generate --root $(CLEAN) --split minival --goals 3 --distractors 5 --count 4 --seed $(SEEDS_MINIVAL) --out episodes/clean/minival.json
	sgolam episodes generate --root $(CLEAN) --split val --goals 3 --distractors 5 --count 110 --seed $(SEEDS_VAL) --out episodes/clean/val.json
	sgolam episodes generate --root $(CLEAN) --split val --goals 1 --distractors 7 --count 110 --seed $(SEEDS_VAL)1 --out episodes/clean/1_ON/val.json
	sgolam episodes generate --root $(CLEAN) --split val --goals 2 --distractors 6 --count 110 --seed $(SEEDS_VAL)2 --out episodes/clean/2_ON/val.json

# Tuning and testing sets, realistic like the shipped val (make them before tuning an agent).
train-data:
	sgolam scenes generate --split train --count 40 --seed 400 --style realistic
	sgolam episodes generate --split train --goals 3 --count 400 --seed 400 --out episodes/train.json

test-data:
	sgolam scenes generate --split test --count 20 --seed 300 --style realistic
	sgolam episodes generate --split test --goals 3 --count 200 --seed 300 --out episodes/test.json

# The held-out houses of the README's scores: made once after the world's last change, for
# measuring only (never tune on them).
HELDOUT := runs/heldout
heldout-data:
	rm -rf $(HELDOUT)/test $(HELDOUT)/episodes.json   # its scenes and episodes, not the runs beside them
	sgolam scenes generate --root $(HELDOUT) --split test --count 6 --seed 600 --style realistic
	sgolam episodes generate --root $(HELDOUT) --split test --goals 3 --count 60 --seed 600 --out $(HELDOUT)/episodes.json

# SGoLAM ablations: the default agent, then each config in sgolam_cli/agents/sgolam/configs/ablations
# (one change each, over base = "default"), on ABLATION_EPISODES; runs go to runs/ablation-<name>
# (an unfinished one is resumed), then one table. Narrow the set with ABLATION_ARGS, e.g.
# ABLATION_ARGS="--limit 22". The default run names its config file, so run.json records it.
ABLATION_EPISODES ?= episodes/val.json
ABLATION_ARGS ?=
ABLATION_WORKERS ?= 1
ABLATION_CONFIGS := sgolam_cli/agents/sgolam/configs/default.toml $(sort $(wildcard sgolam_cli/agents/sgolam/configs/ablations/*.toml))
.PHONY: ablations
ablations:
	@for config in $(ABLATION_CONFIGS); do \
	  name=$$(basename $$config .toml); out=runs/ablation-$$name; \
	  resume=$$([ -f $$out/run.json ] && echo --resume); \
	  sgolam eval $(ABLATION_EPISODES) --agent sgolam --agent-config $$config --out $$out \
	    --workers $(ABLATION_WORKERS) $$resume $(ABLATION_ARGS); \
	  status=$$?; [ $$status -eq 0 ] || [ $$status -eq 3 ] || exit $$status; \
	done
	sgolam leaderboard runs/ablation-* --sort ppl --format markdown
