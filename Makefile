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

# The shipped scenes and episodes, regenerated from fixed seeds (train/test likewise, not committed).
SEEDS_MINIVAL := 100
SEEDS_VAL := 200
.PHONY: data train-data test-data
data:
	rm -rf scenes/minival scenes/val
	sgolam scenes generate --split minival --count 2 --seed $(SEEDS_MINIVAL) --max-footprint 95
	sgolam scenes generate --split val --count 10 --seed $(SEEDS_VAL)
	sgolam scenes import ../shared/data/houseexpo/house_expo_room_0000.json --format houseexpo --split val --furnish-seed $(SEEDS_VAL)
	sgolam episodes generate --split minival --goals 3 --count 4 --seed $(SEEDS_MINIVAL) --out episodes/minival.json
	sgolam episodes generate --split val --goals 3 --count 110 --seed $(SEEDS_VAL) --out episodes/val.json
	sgolam episodes generate --split val --goals 1 --count 110 --seed $(SEEDS_VAL)1 --out episodes/1_ON/val.json
	sgolam episodes generate --split val --goals 2 --count 110 --seed $(SEEDS_VAL)2 --out episodes/2_ON/val.json

train-data:
	sgolam scenes generate --split train --count 40 --seed 400
	sgolam episodes generate --split train --goals 3 --count 400 --seed 400 --out episodes/train.json

test-data:
	sgolam scenes generate --split test --count 20 --seed 300
	sgolam episodes generate --split test --goals 3 --count 200 --seed 300 --out episodes/test.json
