"""Reference agents that bound the metrics: random (a floor) and oracle (a ceiling)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, TaskInfo


class RandomAgent:
    """Uniform over MOVE_FORWARD, TURN_LEFT and TURN_RIGHT; never calls FOUND. Seeded per episode."""

    def reset(self, task_info: TaskInfo) -> None:
        self.rng = np.random.default_rng(task_info.seed)

    def act(self, observations: dict[str, Any]) -> int:
        return int(self.rng.choice((MOVE_FORWARD, TURN_LEFT, TURN_RIGHT)))


class OracleAgent:
    """Descends the exact geodesic distance to each goal in turn, with ground truth.

    It takes the task's privileged channel explicitly (``uses_ground_truth``): the true pose,
    exact geodesic distances to the current goal and what a MOVE_FORWARD would do. At each new
    position it tries the 12 reachable headings and takes the one whose forward step lowers the
    geodesic distance most (turning there first), so it can never oscillate; where no heading
    helps (a corner that the 30 deg headings cannot round) it steers along the shortest path.
    It calls FOUND as soon as the goal is within ``found_distance``. MultiON measures d_k to the
    goals' centres while FOUND counts from 1.5 m away, so an oracle can be shorter than d_k and
    SPL caps at 1; ``found_distance`` near 0 shows the cost of discrete motion instead.

    Args:
        found_distance: call FOUND within this geodesic distance of the goal [m].
    """

    uses_ground_truth = True

    def __init__(self, found_distance: float = 1.4):
        self.found_distance = found_distance

    def reset(self, task_info: TaskInfo, ground_truth: Any = None) -> None:
        if ground_truth is None:
            raise ValueError("the oracle agent needs the task's ground truth")
        self.truth = ground_truth
        self.turn = math.radians(task_info.turn_angle_deg)
        self.turns_per_circle = round(2 * math.pi / self.turn)
        self.plan: tuple[tuple[float, float], int] | None = None  # (position, heading offset to take)

    def act(self, observations: dict[str, Any]) -> int:
        distance = self.truth.goal_distance()
        if distance <= self.found_distance:
            return FOUND
        x, y, yaw = self.truth.pose()
        if self.plan is None or math.dist(self.plan[0], (x, y)) > 1e-9:
            self.plan = ((x, y), self._best_heading(distance, x, y, yaw))
        (px, py), offset = self.plan
        if offset == 0:
            self.plan = None
            return MOVE_FORWARD
        self.plan = ((px, py), offset - 1 if offset > 0 else offset + 1)
        return TURN_LEFT if offset > 0 else TURN_RIGHT

    def _best_heading(self, distance: float, x: float, y: float, yaw: float) -> int:
        """Turns (+ left, - right) to the heading whose forward step gains the most."""
        best, best_gain = None, 1e-6
        for m in range(-(self.turns_per_circle // 2) + 1, self.turns_per_circle // 2 + 1):
            new, moved = self.truth.forward_from_here(yaw + m * self.turn)
            if moved < 1e-6:
                continue
            gain = distance - self.truth.goal_distance(new)
            # Prefer fewer turns when gains are nearly equal: turns cost steps, not metres.
            if gain > best_gain + 1e-3 or (best is not None and abs(gain - best_gain) <= 1e-3 and abs(m) < abs(best)):
                best, best_gain = m, max(gain, best_gain)
        if best is not None:
            return best
        path = self.truth.path_to_goal()
        if len(path) < 2:
            return 1  # unreachable: look around
        target = next((p for p in path[1:] if math.dist(p, (x, y)) > 1e-6), path[-1])
        desired = math.atan2(target[1] - y, target[0] - x)
        return min(range(-5, 7), key=lambda m: (abs(_wrap(yaw + m * self.turn - desired)), abs(m)))


def _wrap(a: float) -> float:
    """Angle in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi
