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
    position it takes, among the reachable headings nearest the shortest path's direction (all
    12 if none of those helps), the one whose forward step lowers the geodesic distance most,
    turning there first, so it never oscillates; where no heading helps (a corner the 30 deg
    headings cannot round) it steers along the shortest path.
    It calls FOUND as soon as the goal is within ``found_distance``. MultiON measures d_k to the
    goals' centres while FOUND counts from 1.5 m away, so an oracle can be shorter than d_k and
    SPL caps at 1; ``found_distance`` near 0 shows the cost of discrete motion instead.

    Args:
        found_distance: call FOUND within this geodesic distance of the goal [m]; on a track with
            a smaller success distance, within that distance less FOUND_MARGIN instead (0.9 m at 1.0 m).
    """

    uses_ground_truth = True
    FOUND_MARGIN = 0.1  # [m] inside the success distance, as 1.4 m is inside MultiON 2021's 1.5 m

    def __init__(self, found_distance: float = 1.4):
        self.found_distance = found_distance

    def reset(self, task_info: TaskInfo, ground_truth: Any = None) -> None:
        if ground_truth is None:
            raise ValueError("the oracle agent needs the task's ground truth")
        self.truth = ground_truth
        self.found_within = min(self.found_distance, task_info.success_distance - self.FOUND_MARGIN)
        self.turn = math.radians(task_info.turn_angle_deg)
        self.turns_per_circle = round(2 * math.pi / self.turn)
        self.plan: tuple[tuple[float, float], int] | None = None  # (position, heading offset to take)
        self.visited: set[tuple[float, float]] = set()  # positions [cm], so detours never loop

    def act(self, observations: dict[str, Any]) -> int:
        distance = self.truth.goal_distance()
        if distance <= self.found_within:
            return FOUND
        x, y, yaw = self.truth.pose()
        if self.plan is None or math.dist(self.plan[0], (x, y)) > 1e-9:
            self.visited.add(self._key((x, y)))
            self.plan = ((x, y), self._best_heading(distance, x, y, yaw))
        (px, py), offset = self.plan
        if offset == 0:
            self.plan = None
            return MOVE_FORWARD
        self.plan = ((px, py), offset - 1 if offset > 0 else offset + 1)
        return TURN_LEFT if offset > 0 else TURN_RIGHT

    def _best_heading(self, distance: float, x: float, y: float, yaw: float) -> int:
        """Turns (+ left, - right) to the heading whose forward step gains the most: first among
        the headings nearest the shortest path's direction, then among all of them."""
        half = self.turns_per_circle // 2
        offsets = list(range(-half + 1, half + 1))
        path = self.truth.path_to_goal()
        if len(path) < 2:
            return 1  # unreachable: look around
        target = next((p for p in path[1:] if math.dist(p, (x, y)) > 1e-6), path[-1])
        desired = math.atan2(target[1] - y, target[0] - x)
        offsets.sort(key=lambda m: (abs(_wrap(yaw + m * self.turn - desired)), abs(m)))
        for candidates in (offsets[:3], offsets[3:]):
            best = self._most_gain(candidates, distance, yaw)
            if best is not None:
                return best
        # No heading helps (the agent is pressed into a corner the 30 deg headings cannot round):
        # step off along the free heading nearest the path, to somewhere not yet visited.
        free = [m for m in offsets if self._step(yaw + m * self.turn)[1] >= 0.05]
        fresh = [m for m in free if self._key(self._step(yaw + m * self.turn)[0]) not in self.visited]
        return (fresh or free or offsets)[0]

    def _key(self, p) -> tuple[float, float]:
        return round(float(p[0]), 2), round(float(p[1]), 2)

    def _step(self, heading: float) -> tuple[np.ndarray, float]:
        return self.truth.forward_from_here(heading)

    def _most_gain(self, offsets: list[int], distance: float, yaw: float) -> int | None:
        """The offset whose step lowers the distance most (nearer the path first on near ties),
        skipping steps that go back to a visited place."""
        best, best_gain = None, 0.0
        for m in offsets:
            new, moved = self._step(yaw + m * self.turn)
            if moved < 1e-6 or self._key(new) in self.visited:
                continue
            gain = distance - self.truth.goal_distance(new)
            if gain > 1e-6 and (best is None or gain > best_gain + 1e-3):
                best, best_gain = m, gain
        return best


def _wrap(a: float) -> float:
    """Angle in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi
