"""MultiON as a Gymnasium environment, ``sgolam/MultiON-v0``, over the same ``MultiONTask``.

Importing this module registers the id, so either of these works:

    import gymnasium, sgolam_cli.task.gym_env
    env = gymnasium.make("sgolam/MultiON-v0", episodes="episodes/minival.json", root="scenes")

    env = gymnasium.make("sgolam_cli.task.gym_env:sgolam/MultiON-v0", episodes=..., root=...)

(Gymnasium 1.x no longer loads ``gymnasium.envs`` entry points, so the ``module:id`` form is the
way to make the env without importing this module first.)
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import gymnasium
import numpy as np
from gymnasium import spaces

from sgolam_cli.categories import CATEGORIES
from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.task.spec import ACTIONS, GOAL_LIST_SENSOR, as_action, gym_observation
from sgolam_cli.task.tracks import DEFAULT_TRACK, check_track_episodes, get_track
from sgolam_cli.world.nav.distance_grid import DistanceGrid, FloorRaster
from sgolam_cli.world.dataset.episodes import Episode, load_episodes

if TYPE_CHECKING:
    from sgolam_cli.task.multion import MultiONTask
    from sgolam_cli.task.scene import LoadedScene

ENV_ID = "sgolam/MultiON-v0"
GPS_LIMIT = 1000.0  # [m]: a bound on |gps|, far beyond any house
GRID_CACHE = 16  # distance grids kept for the reward (1-2 MB each), so a repeated episode reuses its own


@dataclass(frozen=True)
class RewardConfig:
    """The reward of MultiON's PPO baselines (``NavRLEnv``); defaults are its challenge values.

    Args:
        slack: added at every step (a time penalty).
        goal_found: added for each goal correctly FOUND (MultiON's SUBSUCCESS_REWARD and, for the
            last goal, SUCCESS_REWARD: both 3.0).
        wrong_found: subtracted for a FOUND out of range, which ends the episode (MultiON's
            FALSE_FOUND_PENALTY is off by default; 2.5 when on).
        distance: weight of the decrease of the geodesic distance to the current goal [1/m];
            0 leaves the distance out, and nothing is spent on it.
    """

    slack: float = -0.01
    goal_found: float = 3.0
    wrong_found: float = 0.0
    distance: float = 1.0


class MultiONEnv(gymnasium.Env):
    """## Description

    Multi-Object Goal Navigation (MultiON) in a MuJoCo-rendered house: find the goal cylinders in
    order and call FOUND within 1.5 m (geodesic) of each. Every rule, observation and metric is
    that of ``MultiONTask``, which this env wraps; ``sgolam eval`` runs the same task.

    ## Action Space

    ``Discrete(4)``: 0 FOUND, 1 MOVE_FORWARD (0.25 m), 2 TURN_LEFT (30 deg), 3 TURN_RIGHT (30 deg).

    ## Observation Space

    ``Dict`` of ``rgb`` Box(0, 255, (H, W, 3), uint8); ``depth`` Box(0, 10, (H, W, 1), float32)
    z-depth [m]; ``gps`` Box(-1000, 1000, (2,), float32), (forward, left) from the start pose in
    the start frame [m]; ``compass`` Box(-pi, pi, (1,), float32), heading from the start heading,
    counter-clockwise [rad]; ``multiobjectgoal`` Discrete(8), the current goal in MultiON's ids
    (red 0, green 1, blue 2, yellow 3, white 4, pink 5 = our magenta, black 6, cyan 7), as
    MultiON's sensor of that name gives it. Only on a track whose goal sensor is ``goal_list``
    also ``objectgoal`` Discrete(8), the current goal's category id in our order (red, green,
    blue, cyan, magenta, yellow, black, white). Every call returns new arrays.

    ## Rewards

    MultiON's baseline shaping (``NavRLEnv`` with its ``ppo_multinav`` values, see
    :class:`RewardConfig`), per step:

        reward = slack                                   (-0.01)
               + distance * (d_before - d_after)         d: geodesic distance to the current goal [m]
               + goal_found   if the step's FOUND was correct         (+3.0)
               - wrong_found  if the step's FOUND was out of range    (0.0 by default)

    where d is the geodesic distance from a grid (``world/nav/distance_grid.py``): filled by fast
    marching on 2.5 cm cells the first time the reward needs a goal of an episode (66 ms median,
    0.22 s at most in the shipped houses; the last 16 grids are kept, so a repeated episode
    reuses them), then read by bilinear interpolation in microseconds, where the exact query
    (``MultiONTask.goal_distance``) costs 1-3 ms. Its error against the exact query, over 13679
    random navigable points of the shipped scenes (every goal of val and minival, by
    ``benchmarks/distance_grid_error.py``): absolute median 3.7 cm, p95 14 cm; relative median
    0.42 %, p95 1.1 %; of a step's distance decrease, what the reward adds, median 1.3 mm, p95
    10 mm. The grid errs long (its paths follow the cells), and it closes a passage less than
    2 cm wider than the agent, which the exact query lets through: the largest errors of d,
    1.2 m (42 %), come from two such passages in the minival houses (a step's, 26 cm). Where no
    grid node around the agent is navigable, d is the exact query. FOUND is judged by the task
    with the exact query, as in ``sgolam eval``. After a correct FOUND, d restarts from the
    distance to the next goal, so switching goals gives no jump. A step taken from an
    unreachable position has no distance term.

    ## Episode End

    ``terminated`` when all goals are found or a FOUND is wrong; ``truncated`` at the step limit
    (2500, or ``max_steps``). ``info`` holds ``episode_id``, ``scene_id``, ``goals_found`` and
    ``collided`` at every call, and at the episode's end also ``metrics``: success, progress,
    spl, ppl, steps, path_length, geodesic_distance, goals_found, collisions and end_reason,
    exactly as ``sgolam eval`` reports them.

    ## Episode Choice

    ``reset(seed=s)`` draws a new order of the file's episodes from ``s`` (a permutation, or file
    order with ``shuffle=False``) and starts its first one; ``reset()`` takes the next one, and a
    new order follows each full pass. ``reset(options={"episode_id": ID})`` starts that episode
    and leaves the order where it was.

    ## Vector Envs

    ``gymnasium.vector.AsyncVectorEnv([lambda: gymnasium.make(...)] * n, context="spawn")``: each
    spawned process loads its own scenes and renderer (a GL context does not survive a fork).

    ## Arguments

    - ``episodes``: an episode file (.json or .json.gz).
    - ``root``: the scenes folder.
    - ``render_mode``: None or "rgb_array" (the agent's camera image).
    - ``shuffle``: seeded random episode order (True) or the file's order (False).
    - ``max_steps``: the step limit; None keeps the track's (2500 on every shipped track).
    - ``track``: the challenge's rules (``task/tracks.py``): success distance, noise and the rest;
      an episode file made for another track is refused.
    - ``reward``: a :class:`RewardConfig`.
    - ``camera``: a ``CameraSpec`` (image size, field of view); None for MultiON's.
    - ``scene_cache``: how many loaded scenes (renderer, navigation) to keep.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, episodes: str | Path = "episodes/minival.json", root: str | Path = "scenes",
                 render_mode: str | None = None, shuffle: bool = True, max_steps: int | None = None,
                 reward: RewardConfig = RewardConfig(), camera: CameraSpec | None = None, scene_cache: int = 2,
                 track: str = DEFAULT_TRACK):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r} is not supported; expected None or 'rgb_array'")
        if max_steps is not None and max_steps < 1:
            raise ValueError(f"max_steps must be at least 1, got {max_steps}")
        if scene_cache < 1:
            raise ValueError(f"scene_cache must be at least 1, got {scene_cache}")
        self.root = Path(root)
        episode_set = load_episodes(episodes, self.root)
        self.track = get_track(track, "track")
        check_track_episodes(self.track, episode_set)
        self.episodes: tuple[Episode, ...] = episode_set.episodes
        self._by_id = {ep.episode_id: ep for ep in self.episodes}
        self.render_mode, self.shuffle, self.reward_config = render_mode, shuffle, reward
        self.camera = camera if camera is not None else MULTION_CAMERA
        rules = self.track.rules
        self.task_config = rules if max_steps is None else replace(rules, max_steps=max_steps)
        self.scene_cache = scene_cache
        h, w = self.camera.height, self.camera.width
        self.observation_space = spaces.Dict({
            "rgb": spaces.Box(0, 255, (h, w, 3), np.uint8),
            "depth": spaces.Box(0.0, self.camera.max_depth, (h, w, 1), np.float32),
            "gps": spaces.Box(-GPS_LIMIT, GPS_LIMIT, (2,), np.float32),
            "compass": spaces.Box(-math.pi, math.pi, (1,), np.float32),
            "multiobjectgoal": spaces.Discrete(len(CATEGORIES)),
            **({"objectgoal": spaces.Discrete(len(CATEGORIES))} if rules.goal_sensor == GOAL_LIST_SENSOR else {}),
        })
        self.action_space = spaces.Discrete(len(ACTIONS))
        self._scenes: OrderedDict[str, LoadedScene] = OrderedDict()
        self._task: MultiONTask | None = None
        self._order: np.ndarray | None = None
        self._next = 0
        self._distance = math.inf
        self._rasters: dict[str, FloorRaster] = {}  # per loaded scene
        self._grids: OrderedDict[tuple[str, int], DistanceGrid] = OrderedDict()  # (episode, goal)
        self._frame: np.ndarray | None = None

    # --- the Gymnasium contract ---

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[dict[str, Any], dict[str, Any]]:
        """Starts an episode; returns (observation, info). See the class docstring for the choice."""
        super().reset(seed=seed)
        options = options or {}
        if seed is not None or self._order is None:
            self._new_order()
        if "episode_id" in options:
            episode_id = str(options["episode_id"])
            if episode_id not in self._by_id:
                raise ValueError(f"no episode {episode_id!r} in the episode file; "
                                 f"it has {', '.join(list(self._by_id)[:5])}{'...' if len(self._by_id) > 5 else ''}")
            episode = self._by_id[episode_id]
        else:
            if self._next >= len(self.episodes):
                self._new_order()
            episode = self.episodes[int(self._order[self._next])]
            self._next += 1
        self._task = self._task_for(episode.scene_id)
        obs = self._task.reset(episode)
        self._distance = self._goal_distance()
        return self._observation(obs), self._info()

    def step(self, action: Any) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        """Applies one action; returns (observation, reward, terminated, truncated, info)."""
        task = self._task
        if task is None:
            raise RuntimeError("call reset() before step()")
        if task.done:
            raise RuntimeError("the episode is over; call reset()")
        action = as_action(action)  # what a policy gives: 2, np.int64(2), 2.0, an argmax array
        cfg, found_before = self.reward_config, task.goal_index
        obs, done = task.step(action)
        reward = cfg.slack
        if task.goal_index > found_before:
            reward += cfg.goal_found
            self._distance = self._goal_distance() if not done else 0.0
        elif task.record.end_reason == "wrong_found":
            reward -= cfg.wrong_found
        elif cfg.distance:
            distance = self._goal_distance()
            if math.isfinite(distance) and math.isfinite(self._distance):
                reward += cfg.distance * (self._distance - distance)
            self._distance = distance
        terminated = done and task.record.end_reason in ("success", "wrong_found")
        truncated = done and not terminated
        observation = self._observation(task.observe() if obs is None else obs)
        return observation, float(reward), terminated, truncated, self._info()

    def render(self) -> np.ndarray | None:
        """The agent's last camera image (H, W, 3) uint8 in "rgb_array" mode, else None."""
        if self.render_mode != "rgb_array" or self._frame is None:
            return None
        return self._frame.copy()

    def close(self) -> None:
        """Frees every loaded scene's renderer; safe to call twice."""
        while self._scenes:
            _, scene = self._scenes.popitem()
            scene.close()
        self._rasters.clear()
        self._task = None

    # --- helpers ---

    def _new_order(self) -> None:
        n = len(self.episodes)
        self._order = self.np_random.permutation(n) if self.shuffle else np.arange(n)
        self._next = 0

    def _task_for(self, scene_id: str) -> MultiONTask:
        from sgolam_cli.task.multion import MultiONTask
        from sgolam_cli.task.scene import LoadedScene

        if scene_id in self._scenes:
            self._scenes.move_to_end(scene_id)
        else:
            while len(self._scenes) >= self.scene_cache:
                old_id, old = self._scenes.popitem(last=False)
                old.close()
                self._rasters.pop(old_id, None)
            self._scenes[scene_id] = LoadedScene.from_disk(self.root, scene_id, self.camera)
        return MultiONTask(self._scenes[scene_id], self.task_config)

    def _goal_distance(self) -> float:
        """The reward's distance to the current goal [m]: the goal's grid (built on first use),
        or the exact query where the grid has no node around the agent; inf with the reward's
        distance term off."""
        task = self._task
        if not self.reward_config.distance:
            return math.inf
        key = (task.episode.episode_id, task.goal_index)
        grid = self._grids.get(key)
        if grid is None:
            scene = task.scene
            raster = self._rasters.get(scene.scene_id)
            if raster is None:
                raster = self._rasters[scene.scene_id] = FloorRaster(scene.nav)
            goal = task.episode.goals[task.goal_index]
            grid = self._grids[key] = raster.distance_grid(goal.position[:2], task.obstacle_discs(goal))
            if len(self._grids) > GRID_CACHE:
                self._grids.popitem(last=False)
        else:
            self._grids.move_to_end(key)
        distance = grid(task.position)
        return task.goal_distance() if math.isnan(distance) else distance

    def _observation(self, obs: dict[str, Any]) -> dict[str, Any]:
        self._frame = obs["rgb"]
        return gym_observation(obs)

    def _info(self) -> dict[str, Any]:
        task = self._task
        rec = task.record
        info: dict[str, Any] = {"episode_id": rec.episode_id, "scene_id": rec.scene_id,
                                "goals_found": len(rec.found_at), "collided": bool(task.collided)}
        if task.done:
            info["metrics"] = {**asdict(rec.metrics), "steps": rec.steps, "path_length": rec.path_length,
                               "geodesic_distance": float(sum(rec.legs)), "goals_found": len(rec.found_at),
                               "collisions": rec.collisions, "end_reason": rec.end_reason}
        return info


if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="sgolam_cli.task.gym_env:MultiONEnv")
