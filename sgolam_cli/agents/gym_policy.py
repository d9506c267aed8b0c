"""Gymnasium-style policies as agents: a callable ``observation -> action`` run by ``sgolam eval``.

A policy trained or written against the Gymnasium env (``sgolam/MultiON-v0``) sees the env's
observation format, which differs a little from the Agent protocol's (see ``task/spec.py``):

    rgb         (H, W, 3) uint8
    depth       (H, W, 1) float32 [m], in [0, max_depth]
    gps         (2,) float32 [m]: (forward, left) from the start pose, in the start frame
    compass     (1,) float32 [rad]: heading from the start heading, counter-clockwise
    multiobjectgoal  int: the current goal in MultiON's ids (red 0, green 1, blue 2, yellow 3,
                white 4, pink 5, black 6, cyan 7; ``categories.category_id`` gives ours)

:func:`gym_observation` makes that format from the task's observations; the env uses the same
function, so a policy sees identical inputs in both. Give a policy to ``sgolam eval`` with the
``gym:`` prefix and ``module:attribute``:

    sgolam eval episodes/minival.json --agent gym:examples.my_policy:policy

The attribute is either a callable (a function, or any object with ``__call__``) or a class,
which is instantiated (with the ``--agent-config`` path when one is given) and must be callable.
If the policy has a ``reset()`` method, it is called at the start of every episode. The action
may be an int or anything ``int()`` accepts (a NumPy scalar, a 0-d or 1-element array).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from sgolam_cli.task.spec import TaskInfo, as_action, gym_observation


class GymPolicyAgent:
    """An Agent that feeds a Gymnasium-style policy the env's observation format.

    Args:
        policy: a callable from the observation dict of :func:`gym_observation` to an action.
    """

    def __init__(self, policy: Callable[[dict[str, Any]], Any]):
        if not callable(policy):
            raise TypeError(f"expected a callable policy (observation -> action), got {type(policy).__name__}")
        self.policy = policy

    def reset(self, task_info: TaskInfo) -> None:
        reset = getattr(self.policy, "reset", None)
        if callable(reset):
            reset()

    def act(self, observations: dict[str, Any]) -> int:
        return as_action(self.policy(gym_observation(observations)))
