"""The MultiON task: reset(episode), step(action), the FOUND rule, and the episode's record.

One class with a small contract, in the spirit of a dm_control suite task. It owns no rendering
or geometry of its own: a ``LoadedScene`` brings the renderer, the kinematic body and the
navigation map, and the task applies MultiON's rules on top of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sgolam_cli.categories import multion_id
from sgolam_cli.errors import InvalidAction
from sgolam_cli.task.metrics import EpisodeMetrics, episode_metrics
from sgolam_cli.task.noise_actuation import LoCoBotActuationNoise, Motion
from sgolam_cli.task.noise_depth import RedwoodDepthNoise
from sgolam_cli.task.noise_rgb import GaussianRGBNoise
from sgolam_cli.task.noise_seeds import (ACTUATION_STREAM, DEFAULT_NOISE_KEY, DEPTH_STREAM, RGB_STREAM, agent_seed,
                                         noise_rng, noise_seed)
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.spec import (FOUND, GOAL_LIST_SENSOR, MOVE_FORWARD, TURN_LEFT, Observations, TaskConfig, TaskInfo,
                                  is_action)
from sgolam_cli.world.dataset.episodes import Episode, Goal
from sgolam_cli.world.nav.navigation import Disc, GoalDistance


@dataclass
class EpisodeRecord:
    """What happened in one episode, enough to compute every metric and to draw it."""

    episode_id: str
    scene_id: str
    num_goals: int
    legs: tuple[float, ...]
    euclidean_distance: float
    steps: int = 0
    path_length: float = 0.0
    collisions: int = 0
    found_at: list[float] = field(default_factory=list)  # path length at each correct FOUND
    found_steps: list[int] = field(default_factory=list)
    end_reason: str = ""
    trajectory: list[tuple[float, float, float]] = field(default_factory=list)  # (x, y, yaw)
    collision_points: list[tuple[float, float]] = field(default_factory=list)
    collision_steps: list[int] = field(default_factory=list)
    # Per goal, filled by a goal_tracking.GoalTracker: the first step its pixels were in the
    # agent's frame, and the first step within the success distance while it was the current goal.
    first_seen_steps: list[int | None] = field(default_factory=list)
    first_near_steps: list[int | None] = field(default_factory=list)
    wrong_found_distance: float | None = None  # geodesic to the current goal at a wrong FOUND [m]

    @classmethod
    def empty(cls, episode: Episode) -> EpisodeRecord:
        """The record of an episode before its first step."""
        k = episode.num_goals
        return cls(episode.episode_id, episode.scene_id, k, episode.geodesic_distances, episode.euclidean_distance,
                   first_seen_steps=[None] * k, first_near_steps=[None] * k)

    @property
    def metrics(self) -> EpisodeMetrics:
        return episode_metrics(self.legs, self.found_at, self.path_length)


def to_gps(episode: Episode, points: np.ndarray) -> np.ndarray:
    """The GPS sensor's reading at world points (..., 2) [m]: forward and left of the episode's
    start pose."""
    d = np.asarray(points, float) - np.asarray(episode.start_position[:2])
    c, s = math.cos(episode.start_yaw), math.sin(episode.start_yaw)
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def wrap_angle(a: float) -> float:
    """Angle in (-pi, pi]."""
    a = math.fmod(a + math.pi, 2 * math.pi)
    a = a + 2 * math.pi if a <= 0 else a
    return a - math.pi


class MultiONTask:
    """MultiON on one loaded scene; reset it with each episode of that scene in turn."""

    def __init__(self, scene: LoadedScene, config: TaskConfig = TaskConfig(), noise_key: str = DEFAULT_NOISE_KEY):
        self.scene, self.config, self.noise_key = scene, config, noise_key
        self.episode: Episode | None = None
        noise = config.noise  # each part only when switched on: a noiseless run draws nothing
        self.rgb_noise = GaussianRGBNoise(noise.rgb_intensity) if noise.rgb_intensity else None
        self.depth_noise = RedwoodDepthNoise(noise.depth_multiplier) if noise.depth_multiplier else None
        self.actuation_noise = (LoCoBotActuationNoise(noise.actuation_multiplier)
                                if noise.actuation_multiplier else None)

    def task_info(self) -> TaskInfo:
        ep, cfg, cam = self._episode(), self.config, self.scene.camera
        return TaskInfo(
            goals=self._goal_list(), image_size=(cam.height, cam.width),
            hfov_deg=cam.hfov_deg, camera_height=cam.height_m, max_depth=cam.max_depth,
            forward_step=cfg.forward_step, turn_angle_deg=cfg.turn_angle_deg,
            success_distance=cfg.success_distance, max_steps=cfg.max_steps,
            agent_radius=self.scene.nav.agent_radius, seed=agent_seed(ep.seed), success_to=cfg.success_to,
            rgb_noise_intensity=cfg.noise.rgb_intensity, depth_noise_multiplier=cfg.noise.depth_multiplier,
            actuation_noise_multiplier=cfg.noise.actuation_multiplier,
        )

    def _goal_list(self) -> tuple[int, ...] | None:
        """Our ids of every goal in visiting order, where the goal sensor hands them out."""
        if self.config.goal_sensor != GOAL_LIST_SENSOR:
            return None
        return tuple(g.category_id for g in self._episode().goals)

    def _episode(self) -> Episode:
        if self.episode is None:
            raise RuntimeError("call reset(episode) first")
        return self.episode

    def reset(self, episode: Episode) -> dict:
        """Place the cylinders and the agent; returns the first observations."""
        self.episode = episode
        self.noise_seed = noise_seed(self.noise_key, episode.seed)  # what the agent is not told
        self.record = EpisodeRecord.empty(episode)
        self.scene.place_cylinders(episode.cylinders)
        self.position = np.array(episode.start_position[:2], float)
        self.start_yaw = episode.start_yaw
        self.turns = 0  # yaw = start_yaw + turns * turn angle (+ drift), kept exact without noise
        self.drift = 0.0  # [rad] the heading's error from actuation noise
        self.goal_index = 0
        self._goal_fields: dict[int, GoalDistance] = {}
        self.done = False
        self.collided = False
        self.record.trajectory.append((*self.position, self.yaw))
        return self.observe()

    @property
    def yaw(self) -> float:
        return wrap_angle(self.start_yaw + self.turns * math.radians(self.config.turn_angle_deg) + self.drift)

    def observe(self) -> dict:
        rgb, depth = self.scene.render(self.position, self.yaw)
        ep = self._episode()
        step = self.record.steps
        if self.rgb_noise is not None and rgb is not None:
            rgb = self.rgb_noise.apply(rgb, noise_rng(self.noise_seed, step, RGB_STREAM))
        if self.depth_noise is not None and depth is not None:
            depth = self.depth_noise.apply(depth, self.scene.camera.max_depth, noise_rng(self.noise_seed, step, DEPTH_STREAM))
        goal = ep.goals[min(self.goal_index, ep.num_goals - 1)]
        observations = Observations(
            rgb=rgb,
            depth=depth,
            gps=to_gps(ep, self.position).astype(np.float32),
            compass=wrap_angle(self.turns * math.radians(self.config.turn_angle_deg) + self.drift),
            multiobjectgoal=multion_id(goal.category_id),
            collided=self.collided,
        )
        goals = self._goal_list()
        if goals is not None:
            observations.update(objectgoal=goal.category_id, goals=goals)
        return observations

    def obstacle_discs(self, goal: Goal) -> tuple[Disc, ...]:
        """Every cylinder of the episode but the given goal's, as obstacles."""
        return tuple(Disc(c.position[0], c.position[1], c.radius) for c in self._episode().cylinders if c is not goal)

    def found_distance(self, index: int | None = None) -> float:
        """The distance FOUND's rule measures [m] to the current goal (or goal index): to its
        centre, or with ``success_to = "view_points"`` to its view points, the navigable points
        touching the cylinder. The shortest path to the centre (its own cylinder not counted)
        ends in a straight segment through that ring, so the view points are exactly goal radius
        + agent radius nearer."""
        index = self.goal_index if index is None else index
        distance = self.goal_distance(index)
        if self.config.success_to == "view_points":
            goal = self._episode().goals[index]
            distance = max(0.0, distance - goal.radius - self.scene.nav.agent_radius)
        return distance

    def goal_distance(self, index: int | None = None, position=None) -> float:
        """Geodesic distance from the agent (or a position) to a goal's centre [m], that goal's
        own cylinder not counted."""
        index = self.goal_index if index is None else index
        if index not in self._goal_fields:
            goal = self._episode().goals[index]
            self._goal_fields[index] = self.scene.nav.distance_field(goal.position[:2], self.obstacle_discs(goal))
        return self._goal_fields[index](self.position if position is None else position)

    def step(self, action: int) -> tuple[dict | None, bool]:
        """Apply one action; returns (observations, done). Observations are None once done."""
        if self.done:
            raise RuntimeError("episode is over; call reset(episode)")
        if not is_action(action):
            raise InvalidAction(action)
        rec = self.record
        rec.steps += 1
        self.collided = False
        if action == FOUND:
            distance = self.found_distance()
            if distance <= self.config.success_distance:
                rec.found_at.append(rec.path_length)
                rec.found_steps.append(rec.steps)
                self.goal_index += 1
                if self.goal_index == rec.num_goals:
                    return self._end("success")
            else:
                rec.wrong_found_distance = distance
                return self._end("wrong_found")
        elif self.actuation_noise is not None:
            self._noisy_motion(action)
        elif action == MOVE_FORWARD:
            self._translate(self.yaw, self.config.forward_step)
        else:
            self.turns += 1 if action == TURN_LEFT else -1
        rec.trajectory.append((float(self.position[0]), float(self.position[1]), self.yaw))
        if rec.steps >= self.config.max_steps:
            return self._end("max_steps")
        return self.observe(), False

    def _translate(self, heading: float, distance: float) -> None:
        """Moves the body along heading, stopping at the first contact (counted as a collision)."""
        new, moved, collided = self.scene.body.move_forward(self.position, heading, distance)
        self.position = np.asarray(new, float)
        self.record.path_length += moved
        if collided:
            self.collided = True
            self.record.collisions += 1
            self.record.collision_steps.append(self.record.steps)
            self.record.collision_points.append((float(self.position[0]), float(self.position[1])))

    def _noisy_motion(self, action: int) -> None:
        """A move or turn with actuation noise: the translation (exact against the walls, its
        length the path's), then the rotation; the turn count keeps the command, drift the error."""
        rng = noise_rng(self.noise_seed, self.record.steps, ACTUATION_STREAM)
        turn = math.radians(self.config.turn_angle_deg)
        if action == MOVE_FORWARD:
            motion: Motion = self.actuation_noise.forward(self.config.forward_step, rng)
            commanded = 0.0
        else:
            commanded = turn if action == TURN_LEFT else -turn
            motion = self.actuation_noise.turn(commanded, rng)
            self.turns += 1 if action == TURN_LEFT else -1
        distance = math.hypot(motion.along, motion.right)
        if distance > 0:
            self._translate(self.yaw - math.atan2(motion.right, motion.along), distance)
        self.drift = wrap_angle(self.drift + motion.rotation - commanded)

    def _end(self, reason: str) -> tuple[None, bool]:
        self.done = True
        self.record.end_reason = reason
        if reason != "success":
            self.record.trajectory.append((float(self.position[0]), float(self.position[1]), self.yaw))
        return None, True

    def ground_truth(self) -> GroundTruth:
        """Privileged state, for oracle agents only: pass it to them explicitly."""
        return GroundTruth(self)


class GroundTruth:
    """The privileged channel (a ``GroundTruthView``): the true pose, exact geodesics to the
    current goal, and what a MOVE_FORWARD would do, without changing the task.

    It exposes five read-only functions of the task and no attribute of it. That narrows what an
    in-process agent (the built-in oracle) is handed, but is no wall: the functions' closures
    hold the task. Plug-in agents run in a process of their own, where each call is a request
    the worker answers (eval/isolation/agent_proxy.py).
    """

    __slots__ = ("pose", "goal_index", "goal_distance", "forward_from_here", "path_to_goal")

    def __init__(self, task: MultiONTask):
        def pose() -> tuple[float, float, float]:
            return float(task.position[0]), float(task.position[1]), task.yaw

        def goal_index() -> int:
            return task.goal_index

        def goal_distance(position=None) -> float:
            """Geodesic distance to the current goal from position (default: the agent's) [m]."""
            return task.goal_distance(position=position)

        def forward_from_here(yaw: float) -> tuple[np.ndarray, float]:
            """Where a MOVE_FORWARD along yaw from the agent's position would end, and how far."""
            new, moved, _ = task.scene.body.move_forward(task.position, yaw, task.config.forward_step)
            return np.asarray(new, float), moved

        def path_to_goal() -> np.ndarray:
            """Waypoints (K, 2) of the shortest path to the current goal's centre; empty if none."""
            goal = task._episode().goals[task.goal_index]
            length, path = task.scene.nav.shortest_path(task.position, goal.position[:2], task.obstacle_discs(goal))
            return path if math.isfinite(length) else np.zeros((0, 2))

        self.pose, self.goal_index, self.goal_distance = pose, goal_index, goal_distance
        self.forward_from_here, self.path_to_goal = forward_from_here, path_to_goal
