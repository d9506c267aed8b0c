"""The one episode loop (``runner.run_episode``) and its hook, and ``EpisodeRunner.run``'s one way
of failing an episode."""

from __future__ import annotations

from pathlib import Path

import pytest

from sgolam_cli.agents.baselines import RandomAgent
from sgolam_cli.eval.bench import bench_loop
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec, StepHook, run_episode
from sgolam_cli.task.multion import MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import load_episodes

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"
MINIVAL = REPO / "episodes" / "minival.json"
EPISODES = load_episodes(MINIVAL, SCENES).episodes


class Calls(StepHook):
    """Every call of the hook in order, ending the episode after ``steps`` steps."""

    def __init__(self, steps: int):
        self.steps, self.calls = steps, []

    def started(self, task):
        self.calls.append(("started", task.record.steps))

    def go_on(self):
        self.calls.append(("go_on",))
        return sum(c[0] == "stepped" for c in self.calls) < self.steps

    def acted(self, obs, action):
        self.calls.append(("acted", action))

    def stepped(self, obs, done):
        self.calls.append(("stepped", done))

    def tracked(self, tracker):
        self.calls.append(("tracked",))


@pytest.mark.parametrize("max_steps, cut, expected_steps", [(500, 3, 3), (2, 5, 2)])
def test_the_hook_sees_each_step_and_can_end_the_episode(max_steps, cut, expected_steps):
    scene = LoadedScene.from_disk(SCENES, EPISODES[0].scene_id, render=False)
    try:
        task, hook, actions = MultiONTask(scene, TaskConfig(max_steps=max_steps)), Calls(cut), []
        record = run_episode(task, RandomAgent(), EPISODES[0], actions, hook)
    finally:
        scene.close()
    assert record.steps == len(actions) == expected_steps
    done = record.end_reason != ""
    step = [("go_on",), ("acted",), ("stepped", False), ("tracked",)]
    want = [("started", 0)] + step * expected_steps + ([] if done else [("go_on",)])
    if done:
        want[-2:] = [("stepped", True)]  # the last step ends it: nothing to track
    assert [c[:1] if c[0] == "acted" else c for c in hook.calls] == want
    assert [c[1] for c in hook.calls if c[0] == "acted"] == actions


def test_bench_runs_the_loop_of_eval_so_a_privileged_agent_gets_its_ground_truth():
    r = bench_loop(MINIVAL, SCENES, steps=10, agent_spec="oracle")
    assert r["steps"] == 10 and r["agent_ms"] > 0


def test_a_picture_that_cannot_be_drawn_fails_its_episode_as_an_error_does(monkeypatch):
    runner = EpisodeRunner(RunSpec(SCENES, "random", task_config=TaskConfig(max_steps=5), topdown=True), render=False)

    def broken(*args):
        raise RuntimeError("no picture today")

    monkeypatch.setattr(runner, "_draw", broken)
    try:
        outcome = runner.run(0, EPISODES[0])
        assert outcome.row["end_reason"] == "error" and outcome.row["failure"] == "error"
        assert "no picture today" in outcome.error and outcome.files == {}
        assert runner.agent is None  # a fresh agent for the next episode, as after any failure
    finally:
        runner.close()
