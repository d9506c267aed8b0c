"""Plug-ins: Gymnasium-style policies as agents, and agents from the current folder."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from sgolam_cli.agents.base import TURN_RIGHT, TaskInfo
from sgolam_cli.agents.gym_policy import GymPolicyAgent, as_action, gym_observation
from sgolam_cli.agents.registry import load_agent
from sgolam_cli.errors import InputError

REPO = Path(__file__).resolve().parents[2]


def task_observation(h=6, w=8) -> dict:
    return {"rgb": np.full((h, w, 3), 7, np.uint8), "depth": np.linspace(0, 10, h * w, dtype=np.float32).reshape(h, w),
            "gps": np.array([1.5, -0.25], np.float32), "compass": -0.5, "multiobjectgoal": 5,  # magenta
            "collided": False}


@pytest.fixture
def isolated_imports(monkeypatch):
    """sys.path and sys.modules as they were, after the test."""
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(REPO))])
    before = set(sys.modules)
    yield
    for name in set(sys.modules) - before:
        del sys.modules[name]


def test_gym_observation_has_the_env_layout_and_copies():
    raw = task_observation()
    obs = gym_observation(raw)
    assert set(obs) == {"rgb", "depth", "gps", "compass", "multiobjectgoal"}
    assert obs["depth"].shape == (6, 8, 1) and obs["depth"].dtype == np.float32
    assert obs["compass"].shape == (1,) and obs["compass"][0] == np.float32(-0.5)
    assert obs["multiobjectgoal"] == 5 and isinstance(obs["multiobjectgoal"], int)
    for key in ("rgb", "depth", "gps"):
        assert not np.shares_memory(obs[key], raw[key])
    np.testing.assert_array_equal(obs["depth"][..., 0], raw["depth"])


@pytest.mark.parametrize("value, action", [(2, 2), (np.int64(3), 3), (np.array([1]), 1), (np.array(0), 0), (2.0, 2)])
def test_actions_from_policies(value, action):
    assert as_action(value) == action and type(as_action(value)) is int


@pytest.mark.parametrize("value", [4, -1, 1.5, "1", True, np.array([1, 2]), None])
def test_bad_actions_are_rejected(value):
    with pytest.raises(ValueError, match="action"):
        as_action(value)


def test_agent_resets_the_policy_and_feeds_it_gym_observations():
    class Recorder:
        def __init__(self):
            self.resets, self.seen = 0, []

        def reset(self):
            self.resets += 1

        def __call__(self, obs):
            self.seen.append(obs)
            return np.int64(TURN_RIGHT)

    policy = Recorder()
    agent = GymPolicyAgent(policy)
    agent.reset(TaskInfo())
    assert agent.act(task_observation()) == TURN_RIGHT
    assert policy.resets == 1 and policy.seen[0]["depth"].shape == (6, 8, 1)
    with pytest.raises(TypeError, match="callable policy"):
        GymPolicyAgent(42)


def test_specs_load_from_the_current_folder(tmp_path, monkeypatch, isolated_imports):
    (tmp_path / "plugin_here.py").write_text(
        "class Walker:\n"
        "    def reset(self, task_info): pass\n"
        "    def act(self, observations): return 1\n"
        "def forward(obs): return 1\n"
        "class Spinner:\n"
        "    def __init__(self, config=None): self.config = config\n"
        "    def __call__(self, obs): return 2\n"
        "NOT_CALLABLE = 3\n")
    monkeypatch.chdir(tmp_path)
    assert load_agent("plugin_here:Walker").act({}) == 1
    assert str(tmp_path) in sys.path
    forward = load_agent("gym:plugin_here:forward")
    assert isinstance(forward, GymPolicyAgent) and forward.act(task_observation()) == 1
    spinner = load_agent("gym:plugin_here:Spinner", Path("cfg.toml"))
    assert spinner.act(task_observation()) == 2 and spinner.policy.config == Path("cfg.toml")
    with pytest.raises(InputError, match="gym:plugin_here:NOT_CALLABLE is a int, not a callable policy"):
        load_agent("gym:plugin_here:NOT_CALLABLE")
    with pytest.raises(InputError, match="module 'plugin_here' has no 'nothing'"):
        load_agent("gym:plugin_here:nothing")
    with pytest.raises(InputError, match="cannot import 'no_such_module'"):
        load_agent("gym:no_such_module:policy")


def test_the_shipped_examples_load_from_the_checkout(monkeypatch, isolated_imports):
    monkeypatch.chdir(REPO)
    agent = load_agent("examples.my_agent:MyAgent")
    agent.reset(TaskInfo())
    obs = task_observation(64, 64)
    obs["depth"][:] = 5.0
    assert agent.act(obs) in (0, 1, 2, 3)
    policy = load_agent("gym:examples.my_policy:policy")
    policy.reset(TaskInfo())
    obs["rgb"][20:40, 28:36] = (255, 0, 255)  # magenta, the goal, straight ahead
    obs["depth"][20:40, 28:36] = 0.7  # within reach
    assert policy.act(obs) == 0  # FOUND
