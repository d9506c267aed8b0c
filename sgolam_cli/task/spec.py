"""The task's contract with agents: action ids, the rules an agent may know (``TaskInfo``), the
observation keys and the privileged channel's interface. The task and the agents both import
this small module, and agents import nothing else of world, sim or task.

Observations (an ``Observations`` dict, one per step):
    rgb      (H, W, 3) uint8 image
    depth    (H, W) float32 z-depth [m], clipped to [0, max_depth]; max_depth means no return
             within the clip, 0 a depth hole (realistic style: windows, as Habitat reads
             Matterport3D's mesh holes)
    gps      (2,) float32: (forward, left) of the agent from its start pose, in the start frame [m]
    compass  float: heading relative to the start heading [rad], counter-clockwise, in (-pi, pi]
    multiobjectgoal  int: the current goal's id in MultiON's numbering (red 0, green 1, blue 2,
             yellow 3, white 4, pink 5 = our magenta, black 6, cyan 7; ``categories.category_id``
             gives ours), as MultiON's goal sensor of that name gives it; nothing of the later goals
    collided bool: the previous MOVE_FORWARD was blocked (with actuation noise, also a turn's drift)
Only on a track whose goal sensor is ``goal_list`` (``GOAL_LIST_TRACK``), which hands out more
than MultiON did:
    objectgoal  int: the current goal's category id in our numbering (0..7, ``categories.COLOURS``)
    goals    tuple[int, ...]: every goal's category id (ours), in visiting order; ``TaskInfo.goals``
             the same
Actions: 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT, 3 TURN_RIGHT.

The Gymnasium env's observations (:func:`gym_observation`) differ a little:
    depth    (H, W, 1) float32 [m]
    compass  (1,) float32 [rad]
and carry only rgb, depth, gps, compass and multiobjectgoal (and objectgoal where the track gives it).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from sgolam_cli.categories import MULTION_CATEGORIES
from sgolam_cli.embodiment import AGENT_RADIUS, MULTION_CAMERA
from sgolam_cli.errors import InvalidAction, MissingObservation
from sgolam_cli.field_reader import is_integer

FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT = 0, 1, 2, 3
ACTIONS = (FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT)
OBSERVATION_KEYS = ("rgb", "depth", "gps", "compass", "multiobjectgoal", "collided")
GOAL_LIST_KEYS = ("objectgoal", "goals")  # only where the goal sensor is "goal_list"
# The goal sensor: MultiON's (the current goal, MultiON's ids), or ours before it, which also
# handed out our ids and the whole list (a track that does says so, and its runs are marked).
MULTION_SENSOR, GOAL_LIST_SENSOR = "multiobjectgoal", "goal_list"
GOAL_SENSORS = (MULTION_SENSOR, GOAL_LIST_SENSOR)
GOAL_LIST_TRACK = "multion2021-goal-list"  # MultiON 2021's rules with the goal list (task/tracks.py)
MULTION_IDS_TEXT = ", ".join(f"{name.removeprefix('cylinder_')} {i}" for i, name in enumerate(MULTION_CATEGORIES))


class Observations(dict):
    """One step's observations: a dict whose goal-list keys, where the track gives none, raise
    an error that says where the goal went instead of a bare KeyError."""

    def __missing__(self, key: Any) -> Any:
        if key in GOAL_LIST_KEYS:
            raise MissingObservation(key, "the current goal is observations['multiobjectgoal'], in MultiON's ids "
                                     f"({MULTION_IDS_TEXT}); our ids and the goal list are only on "
                                     f"--track {GOAL_LIST_TRACK}")
        raise KeyError(key)


def is_action(value: Any) -> bool:
    """Whether value is one of the four action ids: an int or numpy integer, not a bool or a
    float (1.0 or True would hide a bug in the agent)."""
    return is_integer(value) and int(value) in ACTIONS


def as_action(value: Any) -> int:
    """An action id from a Gymnasium-style policy's output: one number of integer value (2, 2.0,
    np.int64(2), an argmax array holding one).

    Raises:
        InvalidAction: the value is not one number, or not one of the four actions.
    """
    array = np.asarray(value)
    if array.size == 1 and (np.issubdtype(array.dtype, np.integer) or np.issubdtype(array.dtype, np.floating)):
        number = array.reshape(()).item()
        if number in ACTIONS:
            return int(number)
    raise InvalidAction(value)


def gym_observation(observations: Mapping[str, Any]) -> Observations:
    """Returns the Gymnasium env's observation dict made from the task's observations: our
    category id (objectgoal) only where the task's observations carry it.

    Every array is a fresh copy, so nothing returned shares memory with the task or a previous call.
    """
    gym = Observations(
        rgb=np.array(observations["rgb"], dtype=np.uint8, copy=True),
        depth=np.array(observations["depth"], dtype=np.float32, copy=True)[..., None],
        gps=np.array(observations["gps"], dtype=np.float32, copy=True).reshape(2),
        compass=np.array([observations["compass"]], dtype=np.float32),
        multiobjectgoal=int(observations["multiobjectgoal"]),
    )
    if "objectgoal" in observations:
        gym["objectgoal"] = int(observations["objectgoal"])
    return gym


SUCCESS_TO = ("centre", "view_points")  # what FOUND's success distance is measured to


@dataclass(frozen=True)
class NoiseSpec:
    """How noisy the sensors and the motion are; 0 turns a part off (the default: no noise).

    rgb_intensity: the Gaussian RGB model's intensity constant (task/noise_rgb.py).
    depth_multiplier: the Redwood-style depth model's noise multiplier (task/noise_depth.py).
    actuation_multiplier: the LoCoBot actuation model's multiplier (task/noise_actuation.py).
    """

    rgb_intensity: float = 0.0
    depth_multiplier: float = 0.0
    actuation_multiplier: float = 0.0


@dataclass(frozen=True)
class TaskConfig:
    """The rules of motion and success; the defaults are the MultiON 2021 challenge's (other
    challenges' rules are the tracks of task/tracks.py).

    success_to: "centre" (the goal's centre, MultiON 2021/2022) or "view_points" (the nearest
        navigable point touching the goal, as the 2023 challenge measured to its objects' view points).
    goal_sensor: "multiobjectgoal" (MultiON's: the current goal's MultiON id only) or "goal_list"
        (also our ids, ``objectgoal``, and every goal in visiting order, ``goals`` and
        ``TaskInfo.goals``), one of GOAL_SENSORS.
    """

    forward_step: float = 0.25  # [m]
    turn_angle_deg: float = 30.0
    success_distance: float = 1.5  # [m] geodesic, to the goal's centre
    max_steps: int = 2500
    success_to: str = "centre"
    noise: NoiseSpec = NoiseSpec()
    goal_sensor: str = MULTION_SENSOR


MULTION_RULES = TaskConfig()


@dataclass(frozen=True)
class TaskInfo:
    """What an agent may know about the task before its first step (no ground truth).

    Args:
        goals: our category ids of the goals, in visiting order, on a track whose goal sensor is
            "goal_list"; None on the others (MultiON's agents are told the current goal only,
            by ``multiobjectgoal``).
        image_size: (height, width) of rgb and depth [px].
        hfov_deg: horizontal field of view [deg].
        camera_height: camera height above the floor [m].
        max_depth: depth clip [m]: a reading of max_depth means no return within it, 0 a depth
            hole (scenes of the realistic style have them).
        forward_step: MOVE_FORWARD distance [m].
        turn_angle_deg: TURN_LEFT / TURN_RIGHT angle [deg].
        success_distance: FOUND succeeds within this geodesic distance of the goal [m].
        success_to: what success_distance is measured to (SUCCESS_TO): "centre", the goal's
            centre, or "view_points", the navigable points touching the goal (its radius plus
            agent_radius from its centre), as the track sets it.
        max_steps: the step limit of an episode.
        agent_radius: body radius [m].
        seed: the agent's seed for the episode, for agents that draw random numbers: a one-way
            function of the episode's seed (task/noise_seeds.py), never the seed the noise is drawn from.
        rgb_noise_intensity, depth_noise_multiplier, actuation_noise_multiplier: the track's
            published noise parameters (``NoiseSpec``; 0: that part is off), as a challenge
            participant reads them in the challenge's config; no draw of the noise.
    """

    goals: tuple[int, ...] | None = None
    image_size: tuple[int, int] = (MULTION_CAMERA.height, MULTION_CAMERA.width)
    hfov_deg: float = MULTION_CAMERA.hfov_deg
    camera_height: float = MULTION_CAMERA.height_m
    max_depth: float = MULTION_CAMERA.max_depth
    forward_step: float = MULTION_RULES.forward_step
    turn_angle_deg: float = MULTION_RULES.turn_angle_deg
    success_distance: float = MULTION_RULES.success_distance
    max_steps: int = MULTION_RULES.max_steps
    agent_radius: float = AGENT_RADIUS
    seed: int = 0
    success_to: str = MULTION_RULES.success_to
    rgb_noise_intensity: float = MULTION_RULES.noise.rgb_intensity
    depth_noise_multiplier: float = MULTION_RULES.noise.depth_multiplier
    actuation_noise_multiplier: float = MULTION_RULES.noise.actuation_multiplier


class GroundTruthView(Protocol):
    """The privileged channel, read-only: what the oracle needs of the true state, nothing more.
    Only agents that declare ``uses_ground_truth = True`` get one (see ``agents/base.py``), and
    their runs are marked as privileged."""

    def pose(self) -> tuple[float, float, float]:
        """The agent's true (x, y, yaw) in the house frame [m, m, rad]."""
        ...

    def goal_index(self) -> int:
        """How many goals were found so far (the index of the current one)."""
        ...

    def goal_distance(self, position: Any = None) -> float:
        """Exact geodesic distance to the current goal from position (default: the agent's) [m]."""
        ...

    def forward_from_here(self, yaw: float) -> tuple[np.ndarray, float]:
        """Where a MOVE_FORWARD along yaw from the agent's position would end, and how far it went."""
        ...

    def path_to_goal(self) -> np.ndarray:
        """Waypoints (K, 2) of the shortest path to the current goal's centre; empty if none."""
        ...
