"""The Agent protocol, in the habitat style: reset once per episode, then one act per step.

Agents see observations only. Observations (a dict, one per step):
    rgb      (H, W, 3) uint8 image
    depth    (H, W) float32 z-depth [m], clipped to [0, max_depth]; max_depth means no return
    gps      (2,) float32: (forward, left) of the agent from its start pose, in the start frame [m]
    compass  float: heading relative to the start heading [rad], counter-clockwise, in (-pi, pi]
    objectgoal  int: the current goal's category id (0..7)
    goals    tuple[int, ...]: every goal's category id, in visiting order
    collided bool: the previous MOVE_FORWARD was blocked
Actions: 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT, 3 TURN_RIGHT.
"""

from __future__ import annotations

from dataclasses import dataclass
from numbers import Integral
from typing import Any, Protocol, runtime_checkable

from sgolam_cli.categories import CATEGORY_RGB, COLOURS  # noqa: F401  (re-exported for agents)

FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT = 0, 1, 2, 3
ACTIONS = (FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT)


def is_action(value: Any) -> bool:
    """Whether value is one of the four action ids: an int or numpy integer, not a bool or a
    float (1.0 or True would hide a bug in the agent)."""
    return isinstance(value, Integral) and not isinstance(value, bool) and int(value) in ACTIONS


@dataclass(frozen=True)
class TaskInfo:
    """What an agent may know about the task before its first step (no ground truth).

    Args:
        goals: category ids of the goals, in visiting order.
        image_size: (height, width) of rgb and depth [px].
        hfov_deg: horizontal field of view [deg].
        camera_height: camera height above the floor [m].
        max_depth: depth clip [m].
        forward_step: MOVE_FORWARD distance [m].
        turn_angle_deg: TURN_LEFT / TURN_RIGHT angle [deg].
        success_distance: FOUND succeeds within this geodesic distance of the goal [m].
        max_steps: the step limit of an episode.
        agent_radius: body radius [m].
        seed: the episode's seed, for agents that draw random numbers.
    """

    goals: tuple[int, ...]
    image_size: tuple[int, int] = (256, 256)
    hfov_deg: float = 79.0
    camera_height: float = 0.88
    max_depth: float = 10.0
    forward_step: float = 0.25
    turn_angle_deg: float = 30.0
    success_distance: float = 1.5
    max_steps: int = 2500
    agent_radius: float = 0.1
    seed: int = 0


@runtime_checkable
class Agent(Protocol):
    """An agent: reset(task_info) at the start of every episode, then act(observations) -> action."""

    def reset(self, task_info: TaskInfo) -> None: ...

    def act(self, observations: dict[str, Any]) -> int: ...
