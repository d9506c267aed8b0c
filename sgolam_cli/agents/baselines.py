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
    """Follows exact shortest paths through the goals in order, with ground truth.

    It takes the task's privileged channel explicitly (``uses_ground_truth``): the true pose, the
    geodesic distance to the current goal and the shortest path to it. It calls FOUND as soon as
    the goal is within ``found_distance``, replans every step, and turns away from a heading that
    was just blocked. Its discrete motion (0.25 m steps, 30 deg turns) is why its SPL is not 1.

    Args:
        found_distance: call FOUND within this geodesic distance of the goal [m].
        clearance: extra clearance kept from obstacles when planning [m].
    """

    uses_ground_truth = True

    def __init__(self, found_distance: float = 1.4, clearance: float = 0.05):
        self.found_distance, self.clearance = found_distance, clearance

    def reset(self, task_info: TaskInfo, ground_truth: Any = None) -> None:
        if ground_truth is None:
            raise ValueError("the oracle agent needs the task's ground truth")
        self.truth, self.info = ground_truth, task_info
        self.turn = math.radians(task_info.turn_angle_deg)
        self.blocked: set[float] = set()  # headings [rad] blocked at the current position
        self.last_pose: tuple[float, float] | None = None

    def act(self, observations: dict[str, Any]) -> int:
        if self.truth.goal_distance() <= self.found_distance:
            return FOUND
        x, y, yaw = self.truth.pose()
        if self.last_pose is None or math.dist(self.last_pose, (x, y)) > 1e-9:
            self.blocked.clear()
        self.last_pose = (x, y)
        if observations.get("collided"):
            self.blocked.add(round(yaw, 3))
        path = self.truth.path_to_goal(self.clearance)
        if len(path) < 2:  # unreachable: nothing sensible to do but look around
            return TURN_LEFT
        target = next((p for p in path[1:] if math.dist(p, (x, y)) > 1e-6), path[-1])
        desired = math.atan2(target[1] - y, target[0] - x)
        # The reachable headings are yaw + m turns; take the one nearest the path, unblocked.
        turns = [m for m in range(-5, 7) if round(_wrap(yaw + m * self.turn), 3) not in self.blocked]
        best = min(turns, key=lambda m: (abs(_wrap(yaw + m * self.turn - desired)), abs(m)))
        if best == 0:
            return MOVE_FORWARD
        return TURN_LEFT if best > 0 else TURN_RIGHT


def _wrap(a: float) -> float:
    """Angle in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi
