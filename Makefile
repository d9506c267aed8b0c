# Set-up and the two jobs of the README. Runs as root on a fresh Debian machine (apt for GL).
PYTHON ?= python3
GL_PACKAGES := libegl1 libgl1-mesa-dri libopengl0 libosmesa6

.PHONY: setup system-packages eval test bench

system-packages:
	@missing=$$(for p in $(GL_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	  else echo "missing Debian packages: $$missing (run: sudo apt-get install $$missing)"; exit 1; fi; \
	fi

setup: system-packages
	$(PYTHON) -m pip install -q --disable-pip-version-check -e ".[test]"

eval: setup
	sgolam eval episodes/val.json

test: setup
	$(PYTHON) -m pytest -q

bench: setup
	sgolam bench
