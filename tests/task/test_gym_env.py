"""The Gymnasium env sgolam/MultiON-v0: Gymnasium's own checker, episode choice, reward and its
distance grid, ends."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sgolam_cli.task.gym_env  # noqa: F401  (registers the id)
from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT
from sgolam_cli.agents.baselines import OracleAgent
from sgolam_cli.agents.gym_policy import GymPolicyAgent
from sgolam_cli.eval.runner import run_episode
from sgolam_cli.task.gym_env import ENV_ID, MultiONEnv, RewardConfig
from sgolam_cli.task.multion import MultiONTask, TaskConfig
from sgolam_cli.world.nav.distance_grid import DistanceGrid, FloorRaster

REPO = Path(__file__).resolve().parents[2]
EPISODES, SCENES = REPO / "episodes" / "minival.json", REPO / "scenes"


@pytest.fixture(scope="module")
def env():
    e = MultiONEnv(EPISODES, SCENES, max_steps=40)
    yield e
    e.close()


def test_gymnasium_env_checker_passes_without_warnings():
    env = gymnasium.make(ENV_ID, episodes=str(EPISODES), root=str(SCENES), max_steps=30)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    gym_warnings = [str(w.message) for w in caught if "gymnasium" in w.filename]
    assert not gym_warnings
    env.close()


def test_module_colon_id_makes_the_env_without_an_import():
    env = gymnasium.make("sgolam_cli.task.gym_env:" + ENV_ID, episodes=str(EPISODES), root=str(SCENES))
    assert isinstance(env.unwrapped, MultiONEnv)
    assert env.unwrapped.spec.id == ENV_ID
    env.close()


def test_spaces_and_fresh_observations(env):
    space = env.observation_space
    assert space["rgb"].shape == (256, 256, 3) and space["rgb"].dtype == np.uint8
    assert space["depth"].shape == (256, 256, 1) and space["depth"].high.max() == 10.0
    assert space["gps"].shape == (2,) and space["compass"].shape == (1,)
    assert space["multiobjectgoal"].n == 8 and "objectgoal" not in space and env.action_space.n == 4
    obs, info = env.reset(seed=0)
    assert obs in space and isinstance(env.unwrapped, MultiONEnv)
    obs2, *_ = env.step(TURN_LEFT)
    for key in ("rgb", "depth", "gps", "compass"):
        assert not np.shares_memory(obs[key], obs2[key])
    frame = env.render()  # no render mode: nothing
    assert frame is None


def test_the_goal_is_multions_id_and_our_id_only_on_the_goal_list_track(env):
    obs, _ = env.reset(options={"episode_id": "minival-0000"})
    want = {"red": 0, "green": 1, "blue": 2, "yellow": 3, "white": 4, "magenta": 5, "black": 6, "cyan": 7}
    first = env.unwrapped._task.episode.goals[0].category.removeprefix("cylinder_")
    assert obs["multiobjectgoal"] == want[first] and "objectgoal" not in obs
    listed = MultiONEnv(EPISODES, SCENES, max_steps=5, track="multion2021-goal-list")
    try:
        assert listed.observation_space["objectgoal"].n == 8
        obs, _ = listed.reset(options={"episode_id": "minival-0000"})
        assert obs in listed.observation_space and obs["multiobjectgoal"] == want[first]
        assert obs["objectgoal"] == listed._task.episode.goals[0].category_id
    finally:
        listed.close()


def test_episode_order_is_a_seeded_permutation(env):
    def ids(seed):
        first = env.reset(seed=seed)[1]["episode_id"]
        return [first] + [env.reset()[1]["episode_id"] for _ in range(len(env.episodes) - 1)]

    a, b, c = ids(5), ids(5), ids(6)
    assert a == b and sorted(a) == sorted(ep.episode_id for ep in env.episodes)
    assert a != c or ids(7) != a  # another seed gives another order (4! orders: two tries)
    assert env.reset(options={"episode_id": "minival-0003"})[1]["episode_id"] == "minival-0003"
    with pytest.raises(ValueError, match="no episode 'nope'"):
        env.reset(options={"episode_id": "nope"})


def test_file_order_without_shuffle(env):
    env.shuffle = False
    try:
        got = [env.reset(seed=1)[1]["episode_id"]] + [env.reset()[1]["episode_id"] for _ in range(4)]
    finally:
        env.shuffle = True
    assert got == ["minival-0000", "minival-0001", "minival-0002", "minival-0003", "minival-0000"]


def oracle_walk(env: MultiONEnv, episode_id: str):
    """Walks the oracle through an episode of the env; yields (exact distance to the current goal
    before the step, goal index before it, the step's results)."""
    env.reset(options={"episode_id": episode_id})
    task = env.unwrapped._task
    assert isinstance(task, MultiONTask)
    oracle = OracleAgent()
    oracle.reset(task.task_info(), ground_truth=task.ground_truth())
    while True:
        before, goal = task.goal_distance(), task.goal_index
        results = env.step(oracle.act({"collided": task.collided}))
        yield before, goal, results
        if results[2] or results[3]:
            return


def test_reward_is_slack_plus_distance_decrease_plus_goal_bonus():
    """The oracle walks minival-0002 through the env; every step's reward is checked against the
    exact geodesics, within the distance grid's error (the oracle hugs corners, its worst case)."""
    env = MultiONEnv(EPISODES, SCENES)
    task, errors, bonuses, steps = None, [], 0, 0
    for before, goal, (obs, reward, terminated, truncated, info) in oracle_walk(env, "minival-0002"):
        task = env.unwrapped._task
        steps += 1
        if task.goal_index > goal:
            bonuses += 1
            assert reward == pytest.approx(-0.01 + 3.0)
        else:
            errors.append(abs(reward - (-0.01 + before - task.goal_distance())))
    assert max(errors) < 0.06 and np.mean(errors) < 0.004  # [m]: measured 0.036 and 0.0026
    assert terminated and not truncated and bonuses == 3
    m = info["metrics"]
    assert m["success"] == 1.0 and m["end_reason"] == "success" and m["steps"] == steps
    assert m["spl"] == pytest.approx(task.record.metrics.spl) and m["goals_found"] == 3
    assert obs in env.observation_space  # the final frame still comes back
    with pytest.raises(RuntimeError, match="episode is over"):
        env.step(MOVE_FORWARD)
    env.close()


def test_the_reward_builds_one_grid_per_goal_and_keeps_it(monkeypatch):
    builds = []
    build = FloorRaster.distance_grid
    monkeypatch.setattr(FloorRaster, "distance_grid", lambda self, *a: builds.append(a) or build(self, *a))
    env = MultiONEnv(EPISODES, SCENES)
    for _ in oracle_walk(env, "minival-0002"):
        pass
    assert len(builds) == 3  # one per goal, each built when the reward first needs it
    env.reset(options={"episode_id": "minival-0002"})
    env.step(MOVE_FORWARD)
    assert len(builds) == 3  # the episode again: its grids are kept
    env.close()


def test_found_is_judged_by_the_exact_query_not_the_grid(monkeypatch):
    """With a grid that says every point is 100 m away, the oracle still finds every goal, and
    its steps earn no distance term."""
    def far(self, target, discs=()):
        return DistanceGrid(self.origin, self.spacing, np.full(self.inside.shape, 100.0, np.float32))

    monkeypatch.setattr(FloorRaster, "distance_grid", far)
    env = MultiONEnv(EPISODES, SCENES)
    for _, goal, (_, reward, terminated, _, info) in oracle_walk(env, "minival-0002"):
        expected = -0.01 + (3.0 if env.unwrapped._task.goal_index > goal else 0.0)
        assert reward == pytest.approx(expected)
    assert terminated and info["metrics"]["success"] == 1.0
    env.close()


def test_a_zero_distance_weight_spends_nothing_on_distances(monkeypatch):
    monkeypatch.setattr(FloorRaster, "distance_grid", lambda *a: pytest.fail("built a grid"))
    monkeypatch.setattr(MultiONTask, "goal_distance", lambda *a, **k: pytest.fail("asked the exact query"))
    env = MultiONEnv(EPISODES, SCENES, reward=RewardConfig(distance=0.0))
    env.reset(options={"episode_id": "minival-0000"})
    rewards = [env.step(MOVE_FORWARD)[1] for _ in range(5)]
    assert rewards == [pytest.approx(-0.01)] * 5
    env.close()


def test_wrong_found_terminates_with_its_penalty_and_step_limit_truncates():
    env = MultiONEnv(EPISODES, SCENES, max_steps=3, reward=RewardConfig(wrong_found=2.5))
    env.reset(options={"episode_id": "minival-0000"})  # the first goal is 10 m away
    _, reward, terminated, truncated, info = env.step(FOUND)
    assert terminated and not truncated and reward == pytest.approx(-0.01 - 2.5)
    assert info["metrics"]["end_reason"] == "wrong_found"
    env.reset(options={"episode_id": "minival-0000"})
    results = [env.step(TURN_LEFT) for _ in range(3)]
    assert [r[3] for r in results] == [False, False, True] and not any(r[2] for r in results)
    assert results[-1][4]["metrics"]["end_reason"] == "max_steps" and "metrics" not in results[0][4]
    assert all(r[1] == pytest.approx(-0.01) for r in results)  # turning in place: no distance change
    with pytest.raises(ValueError, match="invalid action 7"):
        env.reset()
        env.step(7)
    env.reset()
    env.step(np.array([TURN_LEFT]))  # what policies give: an argmax array, an integral float
    env.step(2.0)
    with pytest.raises(ValueError, match="invalid action 1.5"):
        env.step(1.5)
    env.close()


def test_rgb_array_render_is_the_agent_view(env):
    env_r = MultiONEnv(EPISODES, SCENES, render_mode="rgb_array")
    obs, _ = env_r.reset(options={"episode_id": "minival-0001"})
    frame = env_r.render()
    assert frame.shape == (256, 256, 3) and np.array_equal(frame, obs["rgb"])
    frame[:] = 0
    assert not np.array_equal(env_r.render(), frame)  # a copy each call
    env_r.close()
    env_r.close()  # twice is fine
    with pytest.raises(ValueError, match="render_mode 'human'"):
        MultiONEnv(EPISODES, SCENES, render_mode="human")


def test_a_policy_sees_the_same_in_the_env_and_in_sgolam_eval(env):
    """A Gymnasium policy run through the env and through the eval runner gives one trajectory."""
    def policy(obs):
        return MOVE_FORWARD if obs["depth"][96:160, 96:160].min() > 0.6 else TURN_LEFT

    env_obs, _ = env.reset(options={"episode_id": "minival-0001"})
    env_actions = []
    for _ in range(40):
        env_actions.append(policy(env_obs))
        env_obs, _, terminated, truncated, _ = env.step(env_actions[-1])
        if terminated or truncated:
            break
    env_record = env.unwrapped._task.record

    seen = []

    def recording_policy(obs):
        seen.append(obs)
        return policy(obs)

    scene = env.unwrapped._scenes["minival/house_0001"]
    task = MultiONTask(scene, TaskConfig(max_steps=40))
    episode = next(ep for ep in env.episodes if ep.episode_id == "minival-0001")
    record = run_episode(task, GymPolicyAgent(recording_policy), episode)
    assert (record.steps, record.path_length, record.trajectory) == (
        env_record.steps, env_record.path_length, env_record.trajectory)
    assert set(seen[0]) == set(env_obs) and seen[0]["depth"].shape == (256, 256, 1)
    assert math.isclose(float(seen[0]["compass"][0]), 0.0)
