"""Gymnasium-style policies as agents: a callable ``observation -> action`` run by ``sgolam eval``.

A policy trained or written against the Gymnasium env (``sgolam/MultiON-v0``) sees the env's
observation format, which differs a little from the Agent protocol's (see ``agents/base.py``):

    rgb         (H, W, 3) uint8
    depth       (H, W, 1) float32 [m], in [0, max_depth]
    gps         (2,) float32 [m]: (forward, left) from the start pose, in the start frame
    compass     (1,) float32 [rad]: heading from the start heading, counter-clockwise
    objectgoal  int: the current goal's category id (0..7)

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

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from sgolam_cli.agents.base import ACTIONS, TaskInfo
from sgolam_cli.errors import InvalidAction

GYM_OBSERVATION_KEYS = ("rgb", "depth", "gps", "compass", "objectgoal")


def gym_observation(observations: Mapping[str, Any]) -> dict[str, Any]:
    """Returns the Gymnasium env's observation dict made from the task's observations.

    Every array is a fresh copy, so nothing returned shares memory with the task or a previous call.
    """
    return {
        "rgb": np.array(observations["rgb"], dtype=np.uint8, copy=True),
        "depth": np.array(observations["depth"], dtype=np.float32, copy=True)[..., None],
        "gps": np.array(observations["gps"], dtype=np.float32, copy=True).reshape(2),
        "compass": np.array([observations["compass"]], dtype=np.float32),
        "objectgoal": int(observations["objectgoal"]),
    }


def as_action(value: Any) -> int:
    """An action id (0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT, 3 TURN_RIGHT) from a policy's output:
    one number of integer value (2, 2.0, np.int64(2), an argmax array holding one).

    Raises:
        InvalidAction: the value is not one number, or not one of the four actions.
    """
    array = np.asarray(value)
    if array.size == 1 and (np.issubdtype(array.dtype, np.integer) or np.issubdtype(array.dtype, np.floating)):
        number = array.reshape(()).item()
        if number in ACTIONS:
            return int(number)
    raise InvalidAction(value)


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
