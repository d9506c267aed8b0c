"""Low-level control: waypoint choice, steering, collision detection and recovery.

As in SGoLAM's challenge entry (spec/sgolam.md): steer to the first path point at least
waypoint_lookahead away; move forward when the heading error is within the tolerance, else turn
toward the point; a MOVE_FORWARD that moved less than collision_distance (or that the simulator
reports blocked) is a collision, answered by recovery_turns turns to one side (drawn once per
episode, or at the first collision of each run of collisions as the entry did) and
recovery_forwards steps forward.

Optionally (not in the entry) the waypoint is instead the farthest path cell in straight-line
sight over unblocked planning cells, as in post-smoothing of grid paths (Botea, Mueller and
Schaeffer 2004; cf. Theta*, Nash et al. 2007): 8-connected paths zig-zag up to 8 % longer than
the straight line, and following each cell's centre with 30 degree turns costs path length.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

from sgolam_cli.agents.base import MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, TaskInfo
from sgolam_cli.agents.sgolam.camera import Pose
from sgolam_cli.categories import CYLINDER_RADIUS

Point = tuple[float, float]


def choose_waypoint(pose: Pose, path: Iterable[Point], lookahead: float) -> tuple[Point | None, bool]:
    """Returns the first path point at least lookahead [m] from the agent, and whether the path
    ended before it (then the point is the path's end: the agent has about arrived).

    Args:
        pose: the agent.
        path: start-frame points [m], nearest first.
        lookahead: [m].
    """
    last = None
    for point in path:
        last = point
        if pose.distance_to(*point) >= lookahead:
            return point, False
    return last, True


def visible_prefix(origin: tuple[float, float], cells: Sequence[tuple[int, int]], blocked: np.ndarray) -> int:
    """Returns how many leading path cells are each in straight-line sight of origin.

    A segment is in sight when samples every quarter cell along it fall in no blocked cell;
    the count stops at the first cell out of sight.

    Args:
        origin: the start, fractional (row, col) on the grid.
        cells: the path's cells, nearest first.
        blocked: the grid's blocked mask.
    """
    if not cells:
        return 0
    ends = np.asarray(cells, float)
    deltas = ends - np.asarray(origin, float)
    samples = int(np.ceil(np.abs(deltas).max() * 4)) + 1
    fractions = np.linspace(0.0, 1.0, samples)
    rows = np.rint(origin[0] + deltas[:, :1] * fractions).astype(int)
    cols = np.rint(origin[1] + deltas[:, 1:] * fractions).astype(int)
    inside = (rows >= 0) & (rows < blocked.shape[0]) & (cols >= 0) & (cols < blocked.shape[1])
    hits = ~inside
    hits[inside] = blocked[rows[inside], cols[inside]]
    clear = ~hits.any(axis=1)
    return len(cells) if clear.all() else int(np.argmin(clear))


def found_distance(most: float, margin: float, task: TaskInfo) -> float:
    """Returns the distance [m] from the goal's estimated centre within which to call FOUND:
    most, or margin inside the track's success distance where that is nearer. A success
    distance to the view points (success_to) reaches a goal radius plus the agent's radius
    farther from the centre."""
    reach = task.success_distance
    if task.success_to == "view_points":
        reach += CYLINDER_RADIUS + task.agent_radius
    return min(most, reach - margin)


def steer(pose: Pose, point: Point, tolerance: float) -> int:
    """Returns MOVE_FORWARD when point is within tolerance [rad] of the heading, else the turn
    toward it (left for counter-clockwise)."""
    error = pose.bearing_error(*point)
    if abs(error) <= tolerance:
        return MOVE_FORWARD
    return TURN_LEFT if error > 0 else TURN_RIGHT


def steer_around(pose: Pose, point: Point, tolerance: float, turn: float, blocked: set[int]) -> int:
    """Like steer, but never forward along a heading that was blocked where the agent stands.

    Headings are the ones the turns reach, numbered k = round(yaw / turn) modulo the turns in a
    circle. The current heading is kept while within tolerance of the point and unblocked; else
    the unblocked heading nearest the point's bearing is turned to (fewest turns, then left, on
    ties), as
    the oracle baseline does after a collision.

    Args:
        pose: the agent.
        point: start-frame target [m].
        tolerance: [rad].
        turn: the turn angle [rad].
        blocked: heading numbers that were blocked here.
    """
    error = pose.bearing_error(*point)
    count = max(int(round(2 * math.pi / turn)), 1)
    here = int(round(pose.yaw / turn)) % count
    if here not in blocked and abs(error) <= tolerance:
        return MOVE_FORWARD
    options = [m for m in range(-((count - 1) // 2), count // 2 + 1) if (here + m) % count not in blocked]
    if not options:
        return TURN_LEFT
    best = min(options, key=lambda m: (round(abs(math.remainder(error - m * turn, 2 * math.pi)), 9), abs(m), -m))
    if best == 0:
        return MOVE_FORWARD
    return TURN_LEFT if best > 0 else TURN_RIGHT


def heading_number(yaw: float, turn: float) -> int:
    """Returns the number of a reachable heading (see steer_around)."""
    return int(round(yaw / turn)) % max(int(round(2 * math.pi / turn)), 1)


def collided(previous_action: int | None, previous: Pose | None, pose: Pose, reported: bool,
             threshold: float) -> bool:
    """Returns whether the last MOVE_FORWARD was blocked: reported so, or it moved under
    threshold [m]."""
    if previous_action != MOVE_FORWARD or previous is None:
        return False
    return reported or math.hypot(pose.x - previous.x, pose.y - previous.y) < threshold


def recovery_actions(side: int, turns: int, forwards: int) -> list[int]:
    """Returns the actions after a collision: turns to side, then forward steps."""
    if side not in (TURN_LEFT, TURN_RIGHT):
        raise ValueError(f"side must be TURN_LEFT ({TURN_LEFT}) or TURN_RIGHT ({TURN_RIGHT}), got {side}")
    return [side] * turns + [MOVE_FORWARD] * forwards
