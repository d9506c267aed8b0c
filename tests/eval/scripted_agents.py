"""Small deterministic agents for the tests of tests/eval, independent of the real agents' tuning.

``ShortWalk`` walks (mostly forward, turning left after a collision) for a seeded 50-119 steps,
then calls FOUND, which ends the episode within a few steps: short episodes with collisions,
sometimes a found goal, the same for the same episode. ``FailingWalk`` is the same walk, except
on the episode seeds its config file names, one ``SEED MODE`` a line, on the 5th step: ``raise``
makes act() raise, ``invalid`` return 7 (no action), ``none`` return None; ``exit`` makes the
agent's process die at once with exit code 7 (as from a segfault), ``exit0`` call os._exit(0),
``sysexit`` call sys.exit(0), ``hang`` sleep for an hour; ``slow`` makes every step take 50 ms.
``GoalListWalk`` is ShortWalk reading the goal-list keys (``objectgoal``, ``TaskInfo.goals``).
Used as ``--agent tests.eval.scripted_agents:ShortWalk``.
"""

from __future__ import annotations

import os
import sys
import time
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
        if self.mode == "slow":
            time.sleep(0.05)
        if self.steps == 5:
            if self.mode == "raise":
                raise PlannedFailure("planned failure of the test agent")
            if self.mode in ("invalid", "none"):
                return 7 if self.mode == "invalid" else None
            if self.mode in ("exit", "exit0"):
                os._exit(7 if self.mode == "exit" else 0)
            if self.mode == "sysexit":
                sys.exit(0)
            if self.mode == "hang":
                time.sleep(3600)
        return super().act(observations)


class GoalListWalk(ShortWalk):
    """ShortWalk that reads the goal as our sgolam did before MultiON's sensor: ``objectgoal``
    and ``TaskInfo.goals``, which only the goal-list track gives."""

    def reset(self, task_info: Any) -> None:
        super().reset(task_info)
        self.goals = tuple(task_info.goals or ())

    def act(self, observations: dict) -> int:
        assert observations["objectgoal"] in self.goals
        return super().act(observations)
