"""The Agent protocol, in the habitat style: reset once per episode, then one act per step.

Agents see observations only; the contract they share with the task (action ids, ``TaskInfo``,
the observation keys) is ``sgolam_cli.task.spec``, re-exported here for agents' convenience.

A privileged agent (the oracle) declares ``uses_ground_truth = True`` and is reset with a
second argument, a read-only ``GroundTruthView`` (the true pose, exact geodesics to the current
goal, what a step would do). Its runs are marked as privileged in ``run.json``, on the
leaderboard and in comparisons, so they never rank beside honest ones unmarked.
"""

from __future__ import annotations

from typing import Any, Literal, Protocol, runtime_checkable

from sgolam_cli.categories import CATEGORY_RGB, COLOURS, category_id  # noqa: F401  (re-exported for agents)
from sgolam_cli.task.spec import (  # noqa: F401  (re-exported for agents)
    ACTIONS, FOUND, MOVE_FORWARD, OBSERVATION_KEYS, TURN_LEFT, TURN_RIGHT, GroundTruthView, TaskInfo, is_action)


@runtime_checkable
class Agent(Protocol):
    """An agent: reset(task_info) at the start of every episode, then act(observations) -> action."""

    def reset(self, task_info: TaskInfo) -> None: ...

    def act(self, observations: dict[str, Any]) -> int: ...


class PrivilegedAgent(Protocol):
    """An agent that takes the privileged channel: it says so, and is reset with the view."""

    uses_ground_truth: Literal[True]

    def reset(self, task_info: TaskInfo, ground_truth: GroundTruthView) -> None: ...

    def act(self, observations: dict[str, Any]) -> int: ...


def is_privileged(agent: Any) -> bool:
    """Whether an agent asks for the privileged channel (``uses_ground_truth = True``, exactly)."""
    return getattr(agent, "uses_ground_truth", False) is True
