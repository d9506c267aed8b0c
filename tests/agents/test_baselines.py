"""The reference agents on a hand-made house, without rendering."""

from __future__ import annotations

import pytest

from sgolam_cli.agents.baselines import OracleAgent, RandomAgent
from sgolam_cli.agents.registry import load_agent
from sgolam_cli.errors import InputError
from sgolam_cli.eval.runner import run_episode
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.generator import SceneSampler, generate_episodes
from tests.layouts import wide_two_rooms


@pytest.fixture(scope="module")
def setup():
    layout = wide_two_rooms()
    episodes = generate_episodes([SceneSampler("minival/two_rooms", layout)], 3, 4, seed=5, prefix="b")
    return MultiONTask(LoadedScene("minival/two_rooms", layout)), episodes


def test_oracle_finds_every_goal_efficiently(setup):
    task, episodes = setup
    for ep in episodes:
        record = run_episode(task, OracleAgent(), ep)
        assert record.end_reason == "success", ep.episode_id
        assert record.metrics.spl > 0.8


def test_random_never_calls_found_and_is_seeded(setup):
    task, episodes = setup
    first = run_episode(task, RandomAgent(), episodes[0])
    trajectory = list(first.trajectory)
    again = run_episode(task, RandomAgent(), episodes[0])
    assert first.end_reason == "max_steps" and first.found_at == []
    assert again.trajectory == trajectory


def test_registry_errors_list_the_choices():
    with pytest.raises(InputError, match="unknown agent .sglam.*nomap, oracle, projneural, random, sgolam, sgolam-paper"):
        load_agent("sglam")
    with pytest.raises(InputError, match="cannot import 'no_such_module'"):
        load_agent("no_such_module:Agent")
    with pytest.raises(InputError, match="has no 'Missing'"):
        load_agent("sgolam_cli.agents.baselines:Missing")
