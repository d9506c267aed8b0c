"""Per goal, when the agent first had it in view and first stood within reach of it.

A ``GoalTracker`` looks at the task after every observation the agent is given (the first one
at reset, step 0, and one after each step that does not end the episode) and fills the record's
``first_seen_steps`` and ``first_near_steps``, the facts that ``failures`` classifies. It reads
the task and the frame already drawn and changes neither: the agent sees what it saw before.

- Seen: a pixel of the goal's cylinder is in the agent's frame (``sim.goal_visibility``, pixel
  exact), any goal, from step 0; a goal once seen is not tested again.
- Near: the current goal within the success distance (geodesic, as FOUND measures it) while
  it is the current goal, so that FOUND there would have counted; the Euclidean distance, never
  more than the geodesic, rules out the far steps without a geodesic query.

Without a renderer (a replay that draws nothing, as ``sgolam verify`` runs), what was seen can
only come from a stored run: ``stored_seen`` gives each goal's first-seen step, or None.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from sgolam_cli.sim.goal_visibility import Cylinder, GoalVisibility
from sgolam_cli.task.multion import MultiONTask


class GoalTracker:
    """Fills a task's record with the first-seen and first-near steps of each goal.

    Args:
        task: the task, reset for the episode before the first ``update``.
        stored_seen: each goal's first-seen step from a stored run, for a task without a
            renderer; None to test the frames (nothing is seen without a renderer).
    """

    def __init__(self, task: MultiONTask, stored_seen: Sequence[int | None] | None = None):
        self.task, self.stored_seen = task, stored_seen
        renderer = task.scene.renderer
        self.visibility = GoalVisibility(renderer) if renderer is not None and stored_seen is None else None
        self.cylinders = [Cylinder(g.category_id, g.position[0], g.position[1], g.radius)
                          for g in task.episode.goals]

    def update(self) -> None:
        """Record what the observation just given shows (call after reset and each step)."""
        task, rec = self.task, self.task.record
        step = rec.steps
        unseen = [j for j, s in enumerate(rec.first_seen_steps) if s is None]
        if unseen:
            for j, seen in zip(unseen, self._seen(unseen)):
                if seen:
                    rec.first_seen_steps[j] = step
        j = task.goal_index
        if j < rec.num_goals and rec.first_near_steps[j] is None and self._near(j):
            rec.first_near_steps[j] = step

    def _seen(self, goals: list[int]) -> list[bool]:
        if self.stored_seen is not None:
            return [self.stored_seen[j] == self.task.record.steps for j in goals]
        if self.visibility is None:
            return [False] * len(goals)
        return self.visibility.visible(self.task.position, self.task.yaw, [self.cylinders[j] for j in goals])

    def _near(self, j: int) -> bool:
        reach, goal = self.task.config.success_distance, self.cylinders[j]
        if math.hypot(self.task.position[0] - goal.x, self.task.position[1] - goal.y) > reach:
            return False
        return self.task.goal_distance(j) <= reach
