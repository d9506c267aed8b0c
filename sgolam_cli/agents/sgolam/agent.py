"""The SGoLAM agent: Simultaneous Goal Localization and Mapping, no training.

Kim, Lee, Kim, Yoon, Park and Kim, "SGoLAM: Simultaneous Goal Localization and Mapping for
Multi-Object Goal Navigation" (2021), with the details of the authors' CVPR 2021 challenge
entry (spec/sgolam.md). Each step the depth is registered into the occupancy map, the colours
into the goal map, and the planning grid is refreshed; then the first rule that applies acts:
  0. the entry's own rules, each a switch: FOUND on every step past hover_steps, and one
     TURN_LEFT on the step after a FOUND (turn_after_found), before anything else;
  1. FOUND when the current goal's estimate is within the FOUND distance of the agent
     (found_distance, or found_margin inside the track's success distance; optionally
     only with a clear line of sight to it, or a short way round over open cells);
  2. the start-up sweep: startup_turns turns to startup_side (the entry's full turn) to seed
     the maps, after a left and a right turn with startup_halt;
  3. after a collision, the recovery actions, to a side drawn per episode or per run of
     collisions (recovery_side; optionally, collision_memory instead: never forward again
     along a heading just blocked where the agent stands);
  4. the current goal is localized: plan (planner.planner) to every open planning cell from
     which rule 1 would fire (within the FOUND distance of the estimate, in sight of it when
     required), so the path ends where the goal first comes in reach, and follow it (to the
     first path point past waypoint_lookahead, or with line_of_sight_waypoint to the farthest
     one in straight sight); where the path ends, steer straight at the estimate (with the
     line-of-sight rule, a cell reached without FOUND is dropped and the plan goes on);
  5. optionally, while the current goal is not localized, a full turn in place every
     sweep_interval metres travelled: turns cost no path length, and a look around often
     shows the goal before the agent walks to a frontier for it;
  6. otherwise explore: plan to a frontier target chosen by frontier_rule (on the planning
     cells, or as the entry on the occupancy map's own cells; kept until reached, or as the
     entry chosen again at every step); with no frontier left, wander to a random reachable
     free cell and sweep there; with nowhere to plan to at all (the agent stands in a pocket
     that the inflated map closes), escape along the heading that the raw map leaves clear
     longest.
The agent sees observations only (agents/base.py) and imports nothing of the simulator.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from sgolam_cli.agents.base import CATEGORY_RGB, FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, TaskInfo, category_id
from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import SGoLAMConfig, load_config
from sgolam_cli.agents.sgolam.costmap import CostMap, block_any, disc_mask
from sgolam_cli.agents.sgolam.frontier import FrontierChoice, choose_frontier, path_distances, reachable_from
from sgolam_cli.agents.sgolam.goals import GoalLocalizer
from sgolam_cli.agents.sgolam.mapping import FREE, OCCUPIED, UNKNOWN, OccupancyMap
from sgolam_cli.agents.sgolam.navigator import Navigator
from sgolam_cli.agents.sgolam.policy import (choose_waypoint, collided, found_distance, heading_number,
                                             recovery_actions, steer, steer_around, visible_prefix)
from sgolam_cli.agents.sgolam.profiling import StepProfiler

SECTIONS = ("mapping", "goals", "costmap", "frontier", "planner", "policy")
_GOAL_RETRY_STEPS = 20  # after an unreachable goal plan, explore this long before trying again
_GOAL_SELF_CLEARANCE = 0.3  # [m] a cylinder's radius (0.15) plus a cell or so of its own points
_SAME_PLACE = 0.01  # [m] blocked headings are forgotten once the agent has moved this far
# [m] a collision this close to an earlier one marks the map: a single graze of a door jamb
# (mapped already) must not close the door, while what the band misses stops the body again
# and again
_BUMP_REPEAT = 0.3


class SGoLAMAgent:
    """The training-free SGoLAM agent (the Agent protocol of agents/base.py).

    Args:
        config: a configuration, or 'paper' / 'default' / a TOML path for load_config.
        colours: the category colours on 0..255, indexed by category id.
    """

    def __init__(self, config: SGoLAMConfig | str | Path = "default",
                 colours: tuple[tuple[int, int, int], ...] = CATEGORY_RGB):
        self.config = config if isinstance(config, SGoLAMConfig) else load_config(config)
        self.colours = colours
        self.profiler = StepProfiler(SECTIONS)
        self._task: TaskInfo | None = None

    def reset(self, task_info: TaskInfo) -> None:
        """Starts an episode: empty maps, the start-up turns, a fresh random side for recoveries."""
        config = self.config
        self._task = task_info
        self._found_distance = found_distance(config.policy.found_distance, config.policy.found_margin, task_info)
        camera = PinholeCamera.from_task(task_info)
        self.occupancy = OccupancyMap(config.mapping, camera)
        self.goals = GoalLocalizer(config.goals, camera, self.occupancy.frame, self.prototypes(),
                                   task_info.rgb_noise_intensity, task_info.depth_noise_multiplier,
                                   also=self.colours if config.goals.match_category_colours else ())
        self.costmap = CostMap(config.planner, self.occupancy.frame)
        self.navigator = Navigator(config.planner, self.costmap)
        self._rng = np.random.default_rng(task_info.seed)
        self._recovery_side = self._random_side()
        self._queue: deque[int] = deque()
        self._recovery_left = 0  # how many of the queued actions are a collision recovery's
        self._recovering = False  # the last action was one of a recovery's
        policy = config.policy
        side = TURN_LEFT if policy.startup_side == "left" else TURN_RIGHT
        self._startup = deque(([TURN_LEFT, TURN_RIGHT] if policy.startup_halt else []) + [side] * policy.startup_turns)
        self._excluded = np.zeros((self.costmap.size, self.costmap.size), bool)
        self._frontier: FrontierChoice | None = None
        self._frontier_offset = (0, 0)
        self._mode: str | None = None  # "goal", "frontier", "wander" or None
        self._anchor: tuple[float, float] | None = None  # the estimate the goal target was made from
        self._failed_goal_cells: set[tuple[int, int]] = set()  # reached, but FOUND did not fire
        self._goal_retry_step = 0
        self._goal_id: int | None = None
        self._previous_action: int | None = None
        self._previous_pose: Pose | None = None
        self._step = 0
        self._turn = math.radians(task_info.turn_angle_deg)
        self._turns_per_circle = max(int(round(2 * math.pi / self._turn)), 1)
        self._travelled = 0.0  # [m] since the last look around (sweep_interval)
        self._look_left = 0
        self._blocked_headings: set[int] = set()  # headings a MOVE_FORWARD was blocked along, here
        self._blocked_at: tuple[float, float] | None = None
        self._bumps: list[tuple[float, float]] = []  # where collisions happened (collision_marks_obstacle)

    def act(self, observations: dict[str, Any]) -> int:
        """Returns the action for one step's observations."""
        if self._task is None:
            raise RuntimeError("call reset(task_info) before act()")
        profiler = self.profiler
        profiler.begin_step()
        pose = Pose.from_observation(observations)
        goal_id = category_id(int(observations["multiobjectgoal"]))  # our id: the colours' index
        bumped = collided(self._previous_action, self._previous_pose, pose,
                          bool(observations.get("collided", False)), self.config.policy.collision_distance)
        self.occupancy.integrate(observations["depth"], pose)
        self.occupancy.clear_disc(pose.x, pose.y, self._task.agent_radius - self.occupancy.frame.cell_size / 2)
        if bumped and self.config.policy.collision_marks_obstacle:
            self._mark_repeated_bump(pose)
        profiler.lap("mapping")
        self.goals.observe(observations["rgb"], observations["depth"], pose, goal_id)
        profiler.lap("goals")
        self.navigator.apply_changes(*self.costmap.refresh(self.occupancy, *self.occupancy.take_dirty()))
        profiler.lap("costmap")
        action = self._decide(pose, goal_id, bumped)
        profiler.lap("policy")
        profiler.end_step()
        self._previous_action, self._previous_pose = action, pose
        self._step += 1
        return action

    def _mark_repeated_bump(self, pose: Pose) -> None:
        """Marks the map cell just ahead occupied when this collision happened within _BUMP_REPEAT
        of an earlier one: something there keeps stopping the body that the map does not show."""
        here = (pose.x, pose.y)
        if any(math.dist(here, bump) <= _BUMP_REPEAT for bump in self._bumps):
            ahead = self._task.agent_radius + self.occupancy.frame.cell_size / 2
            self.occupancy.mark_occupied(pose.x + ahead * math.cos(pose.yaw), pose.y + ahead * math.sin(pose.yaw))
        self._bumps.append(here)

    def applied(self, action: int) -> None:
        """The environment applied this action instead of the one act() returned (a student's,
        while this agent labels its states): the next step's collision check (and with
        ``turn_after_found``, the after-FOUND turn) reads the action that was taken. Queued
        actions (start-up turns, a recovery, a look-around) go on as planned."""
        self._previous_action = action

    def prototypes(self) -> tuple[tuple[int, int, int], ...]:
        """The colours that pixels are matched against on 0..255: goals.colour_prototypes where
        given (rounded to 8 bits), else the category colours."""
        given = self.config.goals.colour_prototypes
        if not given:
            return self.colours
        return tuple(tuple(int(round(255 * c)) for c in rgb) for rgb in given)

    def _random_side(self) -> int:
        return TURN_LEFT if self._rng.random() < 0.5 else TURN_RIGHT

    def _decide(self, pose: Pose, goal_id: int, bumped: bool) -> int:
        policy = self.config.policy
        was_recovering, self._recovering = self._recovering, False
        if policy.hover_steps and self._step >= policy.hover_steps:
            return FOUND  # the entry's gamble: total_steps > hover_steps, checked first
        if policy.turn_after_found and self._previous_action == FOUND:
            return TURN_LEFT  # the entry's first action after every FOUND
        if goal_id != self._goal_id:
            self._goal_id = goal_id
            self._drop_target()
            self._excluded[:] = False
            self._goal_retry_step = 0
            self._failed_goal_cells = set()
        estimate = self.goals.goal_map.estimate(goal_id)
        if estimate is not None and self._goal_is_found(pose, estimate):
            self._drop_target()
            self._queue.clear()
            self._recovery_left = 0
            return FOUND
        if self._startup:
            return self._startup.popleft()
        if policy.collision_memory:
            if self._blocked_at is not None and math.dist(self._blocked_at, (pose.x, pose.y)) > _SAME_PLACE:
                self._blocked_headings.clear()
                self._blocked_at = None
            if bumped:
                self._blocked_headings.add(heading_number(pose.yaw, self._turn))
                self._blocked_at = (pose.x, pose.y)
        if bumped:
            if policy.recovery_side == "streak" and not was_recovering:
                self._recovery_side = self._random_side()  # the entry: a new side once the last streak ended
            self._queue = deque(recovery_actions(self._recovery_side, policy.recovery_turns, policy.recovery_forwards))
            self._recovery_left = len(self._queue)
        if self._queue:
            self._recovering = self._recovery_left > 0
            self._recovery_left = max(self._recovery_left - 1, 0)
            return self._queue.popleft()
        if estimate is not None and self._step >= self._goal_retry_step:
            self._look_left = 0
            return self._go_to_goal(pose, estimate)
        if policy.sweep_interval > 0:
            # Turning is free in path length: while searching, look all around every so often
            # (stopped as soon as the goal is seen: then the branch above takes over).
            if self._previous_pose is not None:
                self._travelled += math.hypot(pose.x - self._previous_pose.x, pose.y - self._previous_pose.y)
            if self._look_left == 0 and self._travelled >= policy.sweep_interval:
                self._look_left, self._travelled = self._turns_per_circle, 0.0
            if self._look_left > 0:
                self._look_left -= 1
                return TURN_LEFT
        return self._explore(pose)

    def _goal_is_found(self, pose: Pose, estimate: tuple[float, float]) -> bool:
        """Within the FOUND distance; optionally also in sight over the occupancy map, so that a goal
        just behind a wall (close, but far by path) is not called."""
        distance = pose.distance_to(*estimate)
        if distance > self._found_distance:
            return False
        if not self.config.policy.found_requires_line_of_sight:
            return True
        if self.occupancy.in_sight(np.array([[pose.x, pose.y]]), estimate, _GOAL_SELF_CLEARANCE)[0]:
            return True
        # Out of straight sight (a furniture corner's cells may clip the line): a short way
        # round, through open planning cells, will do as well.
        return self._path_to_goal(pose, estimate) <= self._found_distance

    def _path_to_goal(self, pose: Pose, estimate: tuple[float, float]) -> float:
        """Returns the shortest path [m] from the agent over open planning cells near it to the
        goal estimate (the last _GOAL_SELF_CLEARANCE and a bit as the crow flies), inf if none
        within the FOUND distance."""
        costmap, reach_m = self.costmap, self._found_distance
        row, col = costmap.to_cell(pose.x, pose.y)
        reach = int(math.ceil(reach_m / costmap.cell_size)) + 1
        r0, r1 = max(int(round(row)) - reach, 0), min(int(round(row)) + reach + 1, costmap.size)
        c0, c1 = max(int(round(col)) - reach, 0), min(int(round(col)) + reach + 1, costmap.size)
        start = self.navigator.start_cell(row, col)
        if start is None or not (r0 <= start[0] < r1 and c0 <= start[1] < c1):
            return math.inf
        passable = ~costmap.blocked[r0:r1, c0:c1]
        local = (start[0] - r0, start[1] - c0)
        distances = path_distances(passable, local) * costmap.cell_size
        distances += math.hypot(row - start[0], col - start[1]) * costmap.cell_size
        goal_row, goal_col = costmap.to_cell(*estimate)
        rows, cols = np.ogrid[r0:r1, c0:c1]
        to_goal = np.hypot(rows - goal_row, cols - goal_col) * costmap.cell_size
        near = to_goal <= _GOAL_SELF_CLEARANCE + costmap.cell_size
        return float((distances + to_goal)[near].min(initial=math.inf))

    def _drop_target(self) -> None:
        self._mode = None
        self._anchor = None
        self._frontier = None
        self.navigator.set_target(None)

    # Goal navigation.

    def _go_to_goal(self, pose: Pose, estimate: tuple[float, float]) -> int:
        costmap = self.costmap
        target = self.navigator.target
        stale = (self._mode != "goal" or self._anchor is None or target is None
                 or math.dist(self._anchor, estimate) > costmap.cell_size / 2 or not costmap.passable(*target))
        if stale:
            targets = self._goal_targets(estimate)
            if targets is None:
                return self._steer(pose, estimate)  # nothing open near it: head straight at it
            self._drop_target()
            self.navigator.set_target(*targets)
            self._mode, self._anchor = "goal", estimate
        planned = self._waypoint(pose)
        if planned is None:
            self._drop_target()
            self._goal_retry_step = self._step + _GOAL_RETRY_STEPS
            return self._explore(pose)
        point, arrived = planned
        if arrived and self.config.policy.found_requires_line_of_sight and len(self.navigator.goal_cells) > 1:
            # At a goal cell, yet FOUND did not fire: from here the goal is out of sight after
            # all (its cell's centre saw past a corner). Drop the cells around and plan on,
            # rather than steer straight at a goal behind a wall.
            self._failed_goal_cells |= self._cells_around(self.navigator.start or self.navigator.target)
            self._drop_target()
            targets = self._goal_targets(estimate)
            if targets is not None:
                self.navigator.set_target(*targets)
                self._mode, self._anchor = "goal", estimate
                planned = self._waypoint(pose)
                if planned is not None and not planned[1]:
                    return self._steer(pose, planned[0])
        return self._steer(pose, estimate if arrived else point)

    def _cells_around(self, cell: tuple[int, int]) -> set[tuple[int, int]]:
        row, col = cell
        return {(row + dr, col + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)}

    def _goal_targets(self, estimate: tuple[float, float]) -> tuple[tuple[int, int], tuple[tuple[int, int], ...]] | None:
        """Returns (representative, cells): the open planning cells from which FOUND would be
        called (within the FOUND distance of the estimate, less a cell's half diagonal, and in sight of
        it when FOUND needs that), so the path ends where the goal first comes in reach; the
        representative is the one nearest the estimate. Without any, the open cell nearest the
        estimate; None if there is none."""
        costmap, policy = self.costmap, self.config.policy
        row, col = costmap.to_cell(*estimate)
        radius = max(self._found_distance - costmap.cell_size * math.sqrt(0.5), 0.0) / costmap.cell_size
        reach = int(math.ceil(radius)) + 1
        r0, r1 = max(int(row) - reach, 0), min(int(row) + reach + 2, costmap.size)
        c0, c1 = max(int(col) - reach, 0), min(int(col) + reach + 2, costmap.size)
        rows, cols = np.nonzero(~costmap.blocked[r0:r1, c0:c1])
        rows, cols = rows + r0, cols + c0
        gaps = np.hypot(rows - row, cols - col)
        keep = gaps <= radius
        rows, cols, gaps = rows[keep], cols[keep], gaps[keep]
        if rows.size and policy.found_requires_line_of_sight:
            # In sight from the whole cell (its centre and four points a quarter cell off), as
            # the agent may stand anywhere in it.
            x, y = costmap.to_world(rows, cols)
            seen = np.ones(rows.size, bool)
            quarter = costmap.cell_size / 4
            for dx, dy in ((0, 0), (quarter, quarter), (quarter, -quarter), (-quarter, quarter), (-quarter, -quarter)):
                seen &= self.occupancy.in_sight(np.stack([x + dx, y + dy], axis=1), estimate, _GOAL_SELF_CLEARANCE)
            rows, cols, gaps = rows[seen], cols[seen], gaps[seen]
        if rows.size == 0:
            reach = int(math.ceil(self._found_distance / costmap.cell_size)) + 1
            cell = costmap.nearest_passable(row, col, reach)
            return None if cell is None else (cell, (cell,))
        cells = [cell for cell in zip(rows.tolist(), cols.tolist()) if cell not in self._failed_goal_cells]
        if not cells:
            return None
        gaps = np.hypot(np.array(cells)[:, 0] - row, np.array(cells)[:, 1] - col)
        return cells[int(np.argmin(gaps))], tuple(cells)

    # Exploration.

    def _explore(self, pose: Pose) -> int:
        useful = self._mode in ("frontier", "wander") and self._target_still_useful(pose)
        if not useful or (self._mode == "frontier" and self.config.policy.frontier_every_step):
            if not useful:
                self._drop_target()
            if not self._choose_exploration_target(pose):
                self._drop_target()
                return self._escape(pose)  # nowhere to plan to: move where the raw map is open
        planned = self._waypoint(pose)
        if planned is None or planned[1]:
            if planned is not None and self._mode == "wander":
                self._queue.extend([TURN_LEFT] * self.config.policy.startup_turns)
            self._exclude_around(self.navigator.target)
            self._drop_target()
            return TURN_LEFT
        return self._steer(pose, planned[0])

    def _escape(self, pose: Pose) -> int:
        """With nothing to plan to (the agent stands in a pocket that the inflated map closes, or
        sees no way on), turns to the heading with the longest straight run that the raw occupancy
        map leaves clear for the body (fewest turns on ties) and moves up to 1 m along it; keeps
        turning left if no heading is clear for a step. (The entry would turn in place for good.)"""
        task = self._task
        turn = math.radians(task.turn_angle_deg)
        count = max(int(round(2 * math.pi / turn)), 1)
        turns = [k if k <= count // 2 else k - count for k in range(count)]
        runs = [self.occupancy.clear_run(pose.x, pose.y, pose.yaw + k * turn, 2.0, task.agent_radius) for k in turns]
        best = max(range(count), key=lambda i: (round(runs[i], 2), -abs(turns[i])))
        if runs[best] < task.forward_step:
            return TURN_LEFT
        k = turns[best]
        forwards = max(int(min(runs[best], 1.0) / task.forward_step), 1)
        self._queue.extend([TURN_LEFT] * k if k > 0 else [TURN_RIGHT] * -k)
        self._queue.extend([MOVE_FORWARD] * forwards)
        return self._queue.popleft()

    def _target_still_useful(self, pose: Pose) -> bool:
        target = self.navigator.target
        if target is None or not self.costmap.passable(*target):
            return False
        if self._mode == "wander":
            return True
        if pose.distance_to(*self.costmap.to_world(*target)) <= self.config.policy.frontier_reached_distance:
            self._exclude_around(target)
            return False
        row, col = target
        around = (slice(max(row - 1, 0), row + 2), slice(max(col - 1, 0), col + 2))
        unknown = ~self.costmap.known[around] & ~self.costmap.blocked[around]
        return bool(self.costmap.known[target] and unknown.any())

    def _choose_exploration_target(self, pose: Pose) -> bool:
        profiler, costmap, policy = self.profiler, self.costmap, self.config.policy
        profiler.lap("policy")
        r0, r1, c0, c1 = costmap.planning_box(self.occupancy.bbox, margin=1)
        window = (slice(r0, r1), slice(c0, c1))
        blocked, known = costmap.blocked[window], costmap.known[window]
        free, unknown = known & ~blocked, ~known & ~blocked
        start = self.navigator.start_cell(*costmap.to_cell(pose.x, pose.y))
        if start is None or not (r0 <= start[0] < r1 and c0 <= start[1] < c1):
            profiler.lap("frontier")
            return False
        local = (start[0] - r0, start[1] - c0)
        free[local] = True  # the agent stands there, whatever the map says
        if policy.frontier_grid == "map":
            choose = self._map_frontier_chooser(pose, (r0, r1, c0, c1))
        else:
            near_agent = costmap.disc(local, free.shape, policy.frontier_reached_distance)

            def choose(excluded: np.ndarray) -> FrontierChoice | None:
                return choose_frontier(free, unknown, local, policy.frontier_rule, policy.frontier_min_cluster,
                                       excluded=excluded | near_agent, through_unknown=policy.frontier_through_unknown)
        choice = choose(self._excluded[window])
        if choice is None and self._excluded.any():
            self._excluded[:] = False  # every frontier failed once: give them another chance
            choice = choose(self._excluded[window])
        if choice is not None:
            self._frontier, self._frontier_offset = choice, (r0, c0)
            self._mode = "frontier"
            self.navigator.set_target((choice.target[0] + r0, choice.target[1] + c0))
            profiler.lap("frontier")
            return True
        # No frontier: wander to a random reachable free cell far enough away, then sweep.
        reachable = np.argwhere(reachable_from(free, local))
        far = np.hypot(*(reachable - np.array(local)).T) * costmap.cell_size >= policy.wander_min_distance
        profiler.lap("frontier")
        if not far.any():
            return False
        row, col = reachable[far][self._rng.integers(int(far.sum()))]
        self._mode = "wander"
        self.navigator.set_target((int(row) + r0, int(col) + c0))
        return True

    def _map_frontier_chooser(self, pose: Pose,
                              box: tuple[int, int, int, int]) -> Callable[[np.ndarray], FrontierChoice | None]:
        """Returns choose(excluded) for the entry's frontier on the occupancy map's own cells
        (explore()): over the map cells of a window of planning cells, with the 4 x 4 cells
        round the agent open (the entry's "make sure agent is on 'open'", 2 cells either way at
        its 10 cm), the medoid of the largest cluster; the FrontierChoice it returns is in the
        window's planning cells. A medoid with no open planning cell next to it (inflation
        closes it) gives its cluster up for the next one: the entry planned to it regardless."""
        costmap, policy, factor = self.costmap, self.config.policy, self.costmap.factor
        r0, r1, c0, c1 = box
        window = (slice(r0 * factor, r1 * factor), slice(c0 * factor, c1 * factor))
        states = self.occupancy.states(*window)
        free, unknown, occupied = states == FREE, states == UNKNOWN, states == OCCUPIED
        row, col = (int(v) for v in self.occupancy.frame.to_index(pose.x, pose.y))
        local = (row - r0 * factor, col - c0 * factor)
        agent = (slice(max(local[0] - 2, 0), local[0] + 2), slice(max(local[1] - 2, 0), local[1] + 2))
        free[agent], unknown[agent], occupied[agent] = True, False, False
        near_agent = disc_mask(local, free.shape, policy.frontier_reached_distance / self.occupancy.frame.cell_size)

        def choose(excluded: np.ndarray) -> FrontierChoice | None:
            given_up = np.repeat(np.repeat(excluded, factor, axis=0), factor, axis=1) | near_agent
            while True:
                choice = choose_frontier(free, unknown, local, policy.frontier_rule, policy.frontier_min_cluster,
                                         excluded=given_up, occupied=occupied)
                if choice is None:
                    return None
                x, y = self.occupancy.frame.to_world(choice.target[0] + r0 * factor, choice.target[1] + c0 * factor)
                target = costmap.nearest_passable(*costmap.to_cell(x, y), 1)
                if target is not None:
                    cluster = np.unique(choice.cluster // factor, axis=0)
                    return FrontierChoice((target[0] - r0, target[1] - c0), cluster, block_any(choice.frontier, factor))
                given_up[tuple(choice.cluster.T)] = True
        return choose

    def _exclude_around(self, cell: tuple[int, int] | None) -> None:
        if cell is not None:
            reach = self.config.policy.frontier_reached_distance
            self._excluded |= self.costmap.disc(cell, self._excluded.shape, reach)

    # Planning.

    def _waypoint(self, pose: Pose) -> tuple[tuple[float, float], bool] | None:
        """Plans from the agent; returns (waypoint, arrived) or None if the target is unreachable."""
        self.profiler.lap("policy")
        known_box = self.costmap.planning_box(self.occupancy.bbox, margin=0)
        reachable = self.navigator.plan(*self.costmap.to_cell(pose.x, pose.y), known_box)
        result = None
        policy = self.config.policy
        if reachable and policy.line_of_sight_waypoint:
            result = self._visible_waypoint(pose)
        elif reachable:
            path = (self.costmap.to_world(*cell) for cell in self.navigator.walk())
            point, arrived = choose_waypoint(pose, path, policy.waypoint_lookahead)
            result = (point, arrived) if point is not None else None
        self.profiler.lap("planner")
        return result

    def _visible_waypoint(self, pose: Pose) -> tuple[tuple[float, float], bool] | None:
        """The farthest path point within the horizon in straight-line sight of the agent."""
        policy = self.config.policy
        path = list(self.navigator.walk())
        if not path:
            return None
        origin = self.costmap.to_cell(pose.x, pose.y)
        gaps = np.hypot(*(np.array(path, float) - np.array(origin)).T) * self.costmap.cell_size
        beyond = np.flatnonzero(gaps > policy.line_of_sight_horizon)
        ended = beyond.size == 0
        cells = path if ended else path[:int(beyond[0])]
        if not cells:
            return None
        seen = visible_prefix(origin, cells, self.costmap.tight)
        if seen:
            point = self.costmap.to_world(*cells[seen - 1])
            if pose.distance_to(*point) >= policy.waypoint_lookahead:
                return point, False
        # Nothing far enough in sight: the plain lookahead rule.
        points = (self.costmap.to_world(*cell) for cell in cells)
        point, arrived = choose_waypoint(pose, points, policy.waypoint_lookahead)
        return point, arrived and ended

    def _steer(self, pose: Pose, point: tuple[float, float]) -> int:
        tolerance = math.radians(self.config.policy.heading_tolerance_deg)
        if self.config.policy.collision_memory:
            return steer_around(pose, point, tolerance, self._turn, self._blocked_headings)
        return steer(pose, point, tolerance)

    # Inspection.

    def debug_state(self) -> dict[str, Any]:
        """Returns the agent's internals for pictures (all numpy arrays, copies).

        Keys: occupancy (M, M) uint8 0 unknown / 1 free / 2 occupied; goal_map (M, M, n) bool;
        frontier (M', M') bool and planning_cost (M', M') float on planning cells (M' = M /
        downsample); path (k, 2) map cells (row, col) of the planned path, agent first;
        target (2,) map cell or empty; agent_cell (2,) map cell; downsample int.
        """
        frame, costmap = self.occupancy.frame, self.costmap
        frontier = np.zeros((costmap.size, costmap.size), bool)
        if self._frontier is not None:
            r0, c0 = self._frontier_offset
            height, width = self._frontier.frontier.shape
            frontier[r0:r0 + height, c0:c0 + width] = self._frontier.frontier
        path = [costmap.map_cell(*cell) for cell in self.navigator.walk()] if self.navigator.target else []
        target = self.navigator.target
        agent = self._previous_pose
        agent_cell = frame.to_index(agent.x, agent.y) if agent is not None else (frame.origin, frame.origin)
        return {
            "occupancy": self.occupancy.states(),
            "goal_map": self.goals.goal_map.grid.copy(),
            "frontier": frontier,
            "planning_cost": costmap.cost.copy(),
            "path": np.array(path, dtype=float).reshape(-1, 2),
            "target": np.array(costmap.map_cell(*target) if target else [], dtype=float),
            "agent_cell": np.array([int(agent_cell[0]), int(agent_cell[1])]),
            "downsample": costmap.factor,
        }

    def timings(self) -> dict[str, dict[str, float]]:
        """Returns the per-step compute time by section: {section: {median_ms, p95_ms, mean_ms,
        max_ms}}, over every step since construction (or profiler.clear())."""
        return self.profiler.summary()
