"""An example agent plug-in: a colour seeker that explores, from the observations only.

Evaluate it from the checkout's root (the current folder is importable for ``--agent``):

    sgolam eval episodes/minival.json --agent examples.my_agent:MyAgent --out runs/my_agent

It finds all goals in some episodes and wanders to the step limit in others (its exploration is
a visit count, not a map): a starting point to copy, not a baseline.

An agent is any class with two methods (the protocol of ``sgolam_cli/agents/base.py``):

- ``reset(task_info)``: called before every episode with a ``TaskInfo`` (image size, field of
  view, step sizes, max steps, a seed; no ground truth, and not the goals to come);
- ``act(observations) -> int``: called every step with a dict of ``rgb`` (H, W, 3) uint8,
  ``depth`` (H, W) float32 [m], ``gps`` (2,) [m], ``compass`` [rad], ``multiobjectgoal`` (the
  current goal in MultiON's ids; ``category_id`` turns it into ours, the index of
  ``CATEGORY_RGB``) and ``collided``; returns 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT or
  3 TURN_RIGHT.

The constructor takes no argument, or one: the path given by ``--agent-config`` (unused here).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sgolam_cli.agents.base import CATEGORY_RGB, FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, TaskInfo, category_id

CELL = 0.5  # [m]: the size of the cells whose visits the agent counts


def goal_pixels(rgb: np.ndarray, category: int) -> np.ndarray:
    """A boolean (H, W) mask of the pixels of a goal's exact colour (category: our id)."""
    return np.all(rgb == np.asarray(CATEGORY_RGB[category], np.uint8), axis=-1)


class MyAgent:
    """Walks to the current goal's colour when it sees it, and explores little-visited space.

    It counts its visits of the floor's 0.5 m cells (from the GPS). Each step, in order:
    1. while a detour is under way (a blocked walk towards the goal starts one: turn to the
       more open side until the way is clear, then walk 1 m), take its next action;
    2. the goal's colour fills at least ``min_pixels`` pixels: call FOUND when their median
       depth is under ``found_depth``, else turn to face them, else walk towards them;
    3. while turns are queued (to face a chosen heading), take the next one;
    4. every ``scan_every`` steps of walking, look around: turn a full circle, noting how far
       the view reaches at each heading, then face the open heading (a clear lane, and no
       blocked step here) that leads farthest into the least visited cells;
    5. when the way ahead is blocked (a blocked step, or anything nearer than ``clearance`` in
       the lane the body sweeps), turn towards the more open side, and keep turning that way
       until the lane is clear;
    6. otherwise walk forward.

    Args:
        config: the ``--agent-config`` path; this example has nothing to configure.
        found_depth: call FOUND when the goal's surface is nearer than this [m] (the success
            radius, 1.5 m, counts to the cylinder's centre, 0.15 m behind its surface).
        clearance: free depth needed ahead before walking on [m].
        scan_every: steps of walking between two look-arounds.
        min_pixels: pixels of the goal's colour that count as seeing it.
    """

    def __init__(self, config: Any = None, found_depth: float = 1.0, clearance: float = 0.45,
                 scan_every: int = 25, min_pixels: int = 12):
        self.found_depth, self.clearance = found_depth, clearance
        self.scan_every, self.min_pixels = scan_every, min_pixels

    def reset(self, task_info: TaskInfo) -> None:
        self.turn = math.radians(task_info.turn_angle_deg)
        self.turns_per_circle = round(2 * math.pi / self.turn)
        # The goal counts as straight ahead within the pixel offset of half a turn, so that
        # one turn always brings it nearer the image's centre.
        self.ahead = math.tan(self.turn / 2) / math.tan(math.radians(task_info.hfov_deg) / 2)
        self.walked = self.scan_every  # steps since the last look-around: look around first
        self.views: list[tuple[float, float, float]] | None = None  # (heading, reach, lane) while looking
        self.queued: list[int] = []  # turns towards the chosen heading
        self.detour = 0  # steps left of walking around an obstacle between the agent and the goal
        self.detour_turns = 0  # turns taken in this detour
        self.turning: int | None = None  # the way it turns while the lane ahead is blocked
        self.visits: dict[tuple[int, int], int] = {}  # steps spent in each cell
        self.blocked: set[int] = set()  # headings (in turns from the start) blocked at this spot
        self.spot: tuple[float, ...] = ()  # where the agent is (gps, rounded to 1 cm)
        self.still = 0  # steps since the agent last moved
        self.last_aim: int | None = None  # the last turn towards the goal
        self.gps = np.zeros(2)

    def act(self, observations: dict[str, Any]) -> int:
        rgb, depth, heading = observations["rgb"], observations["depth"], float(observations["compass"])
        self.gps = np.asarray(observations["gps"], float)
        cell = self._cell(self.gps)
        self.visits[cell] = self.visits.get(cell, 0) + 1
        spot = tuple(np.round(self.gps, 2))
        if spot != self.spot:  # headings blocked elsewhere may be open here
            self.spot, self.blocked, self.still = spot, set(), 0
        self.still += 1
        if observations["collided"]:
            self.blocked.add(self._turns(heading))
        free = self._lane_clear(depth) and self._turns(heading) not in self.blocked
        if self.detour and self.detour_turns < self.turns_per_circle:
            if free:
                self.detour -= 1
                return MOVE_FORWARD
            self.detour_turns += 1
            return self.turning
        mask = goal_pixels(rgb, category_id(observations["multiobjectgoal"]))
        if mask.sum() >= self.min_pixels:
            self.views, self.queued, self.walked = None, [], 0
            action = self._approach(mask, depth)
            if action == MOVE_FORWARD and not free:
                self.turning, self.detour, self.detour_turns = self._open_side(depth), 4, 1
                return self.turning
            return action
        self.detour = 0
        if self.views is not None:
            return self._look_around(heading, depth)
        if self.queued:
            return self.queued.pop()
        if self.walked >= self.scan_every:
            self.views = []
            return self._look_around(heading, depth)
        if not free:
            if self.turning is None:  # keep one direction until clear, or it swings in a corner
                self.turning = self._open_side(depth)
            return self.turning
        self.turning = None
        self.walked += 1
        return MOVE_FORWARD

    def _approach(self, mask: np.ndarray, depth: np.ndarray) -> int:
        if float(np.median(depth[mask])) < self.found_depth:
            return FOUND
        width = mask.shape[1]
        offset = (np.nonzero(mask)[1].mean() - (width - 1) / 2) / (width / 2)  # -1 left .. 1 right
        turn = TURN_LEFT if offset < -self.ahead else TURN_RIGHT if offset > self.ahead else None
        if turn is None or {turn, self.last_aim} == {TURN_LEFT, TURN_RIGHT}:  # no swinging back
            self.last_aim = None
            return MOVE_FORWARD
        self.last_aim = turn
        return turn

    def _look_around(self, heading: float, depth: np.ndarray) -> int:
        """One step of a full circle to the left; at its end, queue the turns to the best heading."""
        self.views.append((heading, self._reach(depth), self._lane(depth)))
        if len(self.views) < self.turns_per_circle:
            return TURN_LEFT
        open_views = [v for v in self.views if v[2] > self.clearance and self._turns(v[0]) not in self.blocked]
        if open_views:
            best = max(open_views, key=lambda view: self._promise(view[0], view[1]))[0]
        else:  # boxed in: face the most room there is
            best = max(self.views, key=lambda view: view[2])[0]
        self.views, self.walked = None, 0
        turns = round(heading_difference(best, heading) / self.turn)
        self.queued = [TURN_LEFT if turns > 0 else TURN_RIGHT] * abs(turns)
        return self.queued.pop() if self.queued else MOVE_FORWARD

    def _promise(self, heading: float, reach: float) -> float:
        """How much open, little-visited floor lies along a heading: the free length [m] (up to
        4 m) over one plus the visits of the cells along it."""
        length = min(reach, 4.0)
        direction = np.array([math.cos(heading), math.sin(heading)])  # compass and GPS share a frame
        cells = {self._cell(self.gps + t * direction) for t in np.arange(CELL, length + 1e-9, CELL)}
        return length / (1 + sum(self.visits.get(c, 0) for c in cells))

    @staticmethod
    def _cell(xy: np.ndarray) -> tuple[int, int]:
        return (math.floor(xy[0] / CELL), math.floor(xy[1] / CELL))

    def _turns(self, heading: float) -> int:
        return round(heading / self.turn) % self.turns_per_circle

    @staticmethod
    def _reach(depth: np.ndarray) -> float:
        """How far the view reaches straight ahead at eye level [m] (a low percentile, so a
        narrow gap the body cannot pass does not count as open)."""
        h, w = depth.shape
        return float(np.percentile(depth[int(h * 0.45): int(h * 0.55), int(w * 0.4): int(w * 0.6)], 20))

    @staticmethod
    def _lane(depth: np.ndarray) -> float:
        """The nearest depth in the central half of the image from eye level down [m]: the lane
        the body sweeps when it walks on."""
        h, w = depth.shape
        return float(depth[h // 2:, w // 4: 3 * w // 4].min())

    def _lane_clear(self, depth: np.ndarray) -> bool:
        """Is the lane clear? After two full circles on one spot, any gap wider than the
        body will do (the start may be in a tight corner)."""
        stuck = self.still > 2 * self.turns_per_circle
        return self._lane(depth) > (self.clearance if not stuck else 0.15)

    @staticmethod
    def _open_side(depth: np.ndarray) -> int:
        h, w = depth.shape
        band = depth[h // 3: 2 * h // 3]
        return TURN_LEFT if band[:, : w // 2].mean() >= band[:, w // 2:].mean() else TURN_RIGHT


def heading_difference(a: float, b: float) -> float:
    """a - b wrapped into [-pi, pi) [rad]."""
    return (a - b + math.pi) % (2 * math.pi) - math.pi
