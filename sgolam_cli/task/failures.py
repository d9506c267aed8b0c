"""Why an episode failed: one reason, of the goal it ended on (the first goal not found).

A pure function of the episode's record (its end, its trajectory and collisions, and the goal
facts a ``goal_tracking.GoalTracker`` filled in). The reasons, tried in this order, the first
that holds being the episode's (empty for a success):

    error                an error ended the episode (the agent's or the renderer's)
    wrong_found          FOUND was called farther than the success distance from the goal
    then, the episode having run out of steps:
    approached_no_found  the goal was within the success distance (geodesic) at some step while
                         it was the current goal, but FOUND was never called there
    stuck                over the last STUCK_WINDOW steps the agent stayed within STUCK_RADIUS
                         of where the window began, or collided at STUCK_COLLISIONS steps or more
    seen_not_approached  a pixel of the goal was in the agent's view at some step (any step,
                         also while an earlier goal was current), but it never came within reach
    exploring            never in view, and the agent was still reaching new ground: in the last
                         STUCK_WINDOW steps it entered a NEW_GROUND_CELL square its trajectory had
                         not entered before; more steps might have found it
    never_seen           never in view, and the last STUCK_WINDOW steps went over ground already
                         covered: the search had stopped finding new places without seeing it

The window is 100 steps, 4 % of MultiON's 2,500: long enough for a blocked agent's attempts to
turn and go round (a MOVE_FORWARD is 0.25 m, so 100 steps could cover 25 m), short enough to
name the end of an episode and not its middle.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from sgolam_cli.task.multion import EpisodeRecord

FAILURE_REASONS = ("never_seen", "seen_not_approached", "approached_no_found", "wrong_found", "stuck",
                   "exploring", "error")
STUCK_WINDOW = 100  # [steps]
STUCK_RADIUS = 1.0  # [m] no farther than this from the window's first position: no progress
STUCK_COLLISIONS = STUCK_WINDOW // 5  # collisions in the window that make it stuck: one step in five
NEW_GROUND_CELL = 0.5  # [m] side of the squares that count as ground covered (two forward steps)


def failure_reason(record: EpisodeRecord) -> str:
    """The reason of a failed episode (one of FAILURE_REASONS), empty for a success."""
    end = record.end_reason
    if end == "success":
        return ""
    if end in ("error", "wrong_found"):
        return end
    if end != "max_steps":
        raise ValueError(f"episode {record.episode_id} has not ended (end reason {end!r})")
    goal = len(record.found_steps)
    positions = [(x, y) for x, y, _ in record.trajectory[:record.steps + 1]]  # after each step, from 0
    if record.first_near_steps[goal] is not None:
        return "approached_no_found"
    if is_stuck(positions, record.collision_steps, record.steps):
        return "stuck"
    if record.first_seen_steps[goal] is not None:
        return "seen_not_approached"
    return "exploring" if reached_new_ground(positions) else "never_seen"


def is_stuck(positions: Sequence[tuple[float, float]], collision_steps: Sequence[int], steps: int) -> bool:
    """Whether the last STUCK_WINDOW steps made no progress (the positions after them all within
    STUCK_RADIUS of the window's first) or collided at STUCK_COLLISIONS steps or more.

    Args:
        positions: the agent's position after each step, from step 0 (the start).
        collision_steps: the steps (from 1) whose MOVE_FORWARD collided.
        steps: the episode's steps.
    """
    if steps < STUCK_WINDOW:
        return False
    first = steps - STUCK_WINDOW
    if sum(1 for s in collision_steps if s > first) >= STUCK_COLLISIONS:
        return True
    x0, y0 = positions[first]
    return all(math.hypot(x - x0, y - y0) <= STUCK_RADIUS for x, y in positions[first + 1:])


def reached_new_ground(positions: Sequence[tuple[float, float]]) -> bool:
    """Whether a position of the last STUCK_WINDOW steps lies in a NEW_GROUND_CELL square that no
    earlier position lay in."""
    cut = max(1, len(positions) - STUCK_WINDOW)
    covered = {_cell(p) for p in positions[:cut]}
    return any(_cell(p) not in covered for p in positions[cut:])


def _cell(p: tuple[float, float]) -> tuple[int, int]:
    return math.floor(p[0] / NEW_GROUND_CELL), math.floor(p[1] / NEW_GROUND_CELL)
