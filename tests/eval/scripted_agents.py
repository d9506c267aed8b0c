"""Small deterministic agents for the tests of tests/eval, independent of the real agents' tuning.

``ShortWalk`` walks (mostly forward, turning left after a collision) for a seeded 50-119 steps,
then calls FOUND, which ends the episode within a few steps: short episodes with collisions,
sometimes a found goal, the same for the same episode. ``FailingWalk`` is the same walk, except
on the episode seeds its config file names, one ``SEED MODE`` a line: ``raise`` makes act()
raise on the 5th step, ``invalid`` makes it return 7 (no action) on the 5th step, ``none`` return None there, ``exit`` makes the worker process die at once (as from a segfault).
Used as ``--agent tests.eval.scripted_agents:ShortWalk``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT


class PlannedFailure(RuntimeError):
    """Raised on purpose by FailingWalk."""


class ShortWalk:
    def reset(self, task_info: Any) -> None:
        self.rng = np.random.default_rng(task_info.seed)
        self.steps_left = int(self.rng.integers(50, 120))

    def act(self, observations: dict) -> int:
        self.steps_left -= 1
        if self.steps_left <= 0:
            return FOUND
        if observations["collided"]:
            return TURN_LEFT
        return int(self.rng.choice((MOVE_FORWARD, MOVE_FORWARD, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT)))


class FailingWalk(ShortWalk):
    def __init__(self, config: Path | None = None):
        self.modes: dict[int, str] = {}
        if config is not None:
            for line in Path(config).read_text().splitlines():
                if line.strip():
                    seed, mode = line.split()
                    self.modes[int(seed)] = mode

    def reset(self, task_info: Any) -> None:
        super().reset(task_info)
        self.mode = self.modes.get(task_info.seed)
        self.steps = 0

    def act(self, observations: dict) -> int:
        self.steps += 1
        if self.mode == "exit":
            os._exit(7)
        if self.mode == "raise" and self.steps == 5:
            raise PlannedFailure("planned failure of the test agent")
        if self.mode in ("invalid", "none") and self.steps == 5:
            return 7 if self.mode == "invalid" else None
        return super().act(observations)
