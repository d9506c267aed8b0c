"""sgolam/MultiON-v0 in gymnasium.vector.AsyncVectorEnv: spawned processes, one renderer each, as
docs/guide.md tells to run it; the same steps as the env in this process."""

from __future__ import annotations

from pathlib import Path

import gymnasium
import numpy as np

from sgolam_cli.embodiment import CameraSpec
from sgolam_cli.task.gym_env import ENV_ID
from sgolam_cli.task.spec import MOVE_FORWARD, TURN_LEFT, TURN_RIGHT

REPO = Path(__file__).resolve().parents[2]
KWARGS = {"episodes": str(REPO / "episodes" / "minival.json"), "root": str(REPO / "scenes"),
          "camera": CameraSpec(32, 32), "max_steps": 4}
ACTIONS = [(MOVE_FORWARD, TURN_LEFT), (TURN_RIGHT, MOVE_FORWARD), (MOVE_FORWARD, MOVE_FORWARD),
           (TURN_LEFT, TURN_RIGHT), (MOVE_FORWARD, MOVE_FORWARD), (TURN_LEFT, MOVE_FORWARD)]


def test_two_spawned_envs_step_as_the_env_does_here():
    envs = gymnasium.vector.AsyncVectorEnv(
        [lambda: gymnasium.make("sgolam_cli.task.gym_env:" + ENV_ID, **KWARGS)] * 2, context="spawn")
    try:
        obs, infos = envs.reset(seed=0)  # env i gets seed i
        steps = [envs.step(np.array(a)) for a in ACTIONS]
    finally:
        envs.close()
    assert obs["rgb"].shape == (2, 32, 32, 3) and obs["depth"].shape == (2, 32, 32, 1)
    assert obs["gps"].shape == (2, 2) and obs["compass"].shape == (2, 1) and obs["multiobjectgoal"].shape == (2,)
    # The 4-step limit ends both episodes at step 4; the next step resets them (the default
    # autoreset: its reward is 0 and it takes no action).
    assert steps[3][3].all() and not steps[2][3].any()
    assert (steps[4][1] == 0).all() and not steps[4][3].any() and not steps[5][3].any()

    for i in range(2):
        env = gymnasium.make(ENV_ID, **KWARGS)
        first, info = env.reset(seed=i)
        assert info["episode_id"] == infos["episode_id"][i]
        assert same(first, obs, i)
        for t, actions in enumerate(ACTIONS[:4]):
            mine, reward, terminated, truncated, _ = env.step(actions[i])
            assert same(mine, steps[t][0], i)
            assert (reward, terminated, truncated) == (steps[t][1][i], steps[t][2][i], steps[t][3][i])
        env.close()


def same(observation: dict, batch: dict, i: int) -> bool:
    """Whether an env's observation is row i of a vector env's, every key, bit for bit."""
    return all(np.array_equal(np.asarray(observation[k]), batch[k][i]) for k in observation)
