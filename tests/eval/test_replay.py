"""Replaying stored actions gives back the episode exactly: trajectory, collisions, FOUND calls."""

from __future__ import annotations

from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.replay import ReplayAgent, ReplayEnded, decode_actions
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec, encode_actions
from sgolam_cli.task.multion import TaskConfig
from sgolam_cli.world.dataset.episodes import load_episodes

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"
EPISODES = load_episodes(REPO / "episodes" / "minival.json", SCENES).episodes


def run_one(spec: RunSpec, index: int, render: bool = True, agent=None):
    """The outcome of one episode and the task's record of it (which stays in the worker)."""
    runner = EpisodeRunner(spec, render=render)
    try:
        return runner.run(index, EPISODES[index], agent=agent), runner.task.record
    finally:
        runner.close()


def replayed(spec: RunSpec, index: int, actions: str, render: bool = False, shadow=None):
    agent = ReplayAgent(decode_actions(actions), shadow)
    return *run_one(spec, index, render, agent), agent


def same_record(a, b) -> None:
    assert a.trajectory == b.trajectory  # exact floats, every step
    assert a.collision_points == b.collision_points
    assert (a.found_steps, a.found_at, a.steps, a.path_length, a.end_reason) == \
        (b.found_steps, b.found_at, b.steps, b.path_length, b.end_reason)


@pytest.mark.parametrize("agent, index, max_steps", [("tests.eval.scripted_agents:ShortWalk", 0, 2500),
                                                     ("random", 1, 300)])
def test_replay_reproduces_the_trajectory(agent, index, max_steps):
    spec = RunSpec(SCENES, agent, task_config=TaskConfig(max_steps=max_steps))
    outcome, record = run_one(spec, index, render=False)
    assert len(outcome.row["actions"]) == record.steps
    _, again, _ = replayed(spec, index, outcome.row["actions"])
    same_record(again, record)
    assert record.collisions > 0 and record.end_reason in ("max_steps", "wrong_found", "success")


def test_the_rebuilt_sgolam_agent_agrees_with_its_stored_actions():
    """With rendering, the SGoLAM agent fed the replayed frames acts as it did: its map can be shown."""
    from sgolam_cli.agents.registry import load_agent

    spec = RunSpec(SCENES, "sgolam", task_config=TaskConfig(max_steps=60))
    outcome, record = run_one(spec, 2)
    _, again, agent = replayed(spec, 2, outcome.row["actions"], render=True, shadow=load_agent("sgolam"))
    same_record(again, record)
    assert agent.diverged_at is None and agent.debug_state() is not None


def test_a_replay_stops_where_the_stored_actions_end():
    spec = RunSpec(SCENES, "random")
    outcome, _, _ = replayed(spec, 0, "1123")
    assert outcome.row["steps"] == 4 and outcome.row["end_reason"] == "error"
    assert ReplayEnded.__name__ in outcome.error


def test_actions_are_digits_0_to_3():
    assert encode_actions([1, 1, 2, 3, 0]) == "11230"
    assert decode_actions("11230") == [1, 1, 2, 3, 0]
    with pytest.raises(InputError, match=r"holds '49', not actions 0-3"):
        decode_actions("1194")
