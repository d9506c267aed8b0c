"""An example Gymnasium-style policy: a function from the env's observation to an action.

The same function runs in the Gymnasium env and in ``sgolam eval`` (the ``gym:`` prefix feeds it
the env's observation format: ``depth`` is (H, W, 1), ``compass`` is (1,), ``multiobjectgoal`` an
int, the current goal in MultiON's ids):

    sgolam eval episodes/minival.json --agent gym:examples.my_policy:policy --out runs/my_policy

    import gymnasium, sgolam_cli.task.gym_env
    from examples.my_policy import policy
    env = gymnasium.make("sgolam/MultiON-v0", episodes="episodes/minival.json", root="scenes")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(policy(obs))

It keeps no state: it walks to the goal's colour when it sees it and otherwise walks ahead,
turning left at obstacles (so it often circles one room: see ``my_agent.py`` for an agent with
memory). A class with ``__call__`` (and an optional ``reset()``) works too.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from sgolam_cli.agents.base import CATEGORY_RGB, FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, category_id


def policy(obs: dict[str, Any]) -> int:
    """The action for one observation of ``sgolam/MultiON-v0``."""
    rgb, depth = obs["rgb"], obs["depth"][..., 0]
    h, w = depth.shape
    mask = np.all(rgb == np.asarray(CATEGORY_RGB[category_id(obs["multiobjectgoal"])], np.uint8), axis=-1)
    if mask.sum() >= 12:
        if np.median(depth[mask]) < 1.0:  # the surface within 1 m: the centre within 1.15 m
            return FOUND
        column = np.nonzero(mask)[1].mean()
        if column < 0.4 * w:
            return TURN_LEFT
        if column > 0.6 * w:
            return TURN_RIGHT
        return MOVE_FORWARD
    # The lane the body sweeps: the central half of the image, from eye level down. Walls and
    # furniture block it within 0.5 m; near the bottom, where the bare floor reads 1.07 to
    # 1.5 m (camera 0.88 m up, 39.5 deg half field of view), anything under 0.95 m is a low
    # obstacle, such as a stool, that would slip below the view as the agent closes in.
    lane = depth[h // 2:, w // 4: 3 * w // 4]
    low = depth[int(h * 0.85):, w // 4: 3 * w // 4]
    return MOVE_FORWARD if lane.min() > 0.5 and low.min() > 0.95 else TURN_LEFT
