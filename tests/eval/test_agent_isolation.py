"""Plug-in agents run isolated (eval/isolation/agent_proxy.py): hostile ones against the isolated runner.

The privileged channel only with --allow-privileged (and the run marked); no task to find
through the stack or gc, nor down the agent's socket; forged rows caught by `sgolam verify`;
an agent that exits, dies or hangs is an error row and the run goes on; and an honest plug-in
scores exactly as it would in the task's process. Short runs: minival, one or two episodes.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pandas as pd
import pytest

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.eval.isolation.agent_proxy import TRUTH_ARGUMENTS, _args_fit
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec, run_episode
from sgolam_cli.task.multion import MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import load_episodes
from tests.eval.hostile_agents import TaskHunter
from tests.eval.test_eval_at_scale import FAILING_WALK, MINIVAL, REPO, SCENES, WALK, eval_args, seeds, sgolam

ORACLE_PLUGIN = "sgolam_cli.agents.baselines:OracleAgent"
HUNTER = "tests.eval.hostile_agents:TaskHunter"
GOAL_LIST_WALK = "tests.eval.scripted_agents:GoalListWalk"


def episode(index: int):
    return load_episodes(MINIVAL, SCENES).episodes[index]


def error_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("error:")]


def test_a_plugin_that_asks_for_the_ground_truth_needs_allow_privileged(tmp_path):
    out = tmp_path / "refused"
    r = sgolam(*eval_args(out, "--limit", "1", agent=ORACLE_PLUGIN))
    assert r.returncode == 2, r.stderr
    assert len(error_lines(r.stderr)) == 1 and "Traceback" not in r.stderr, r.stderr
    assert "asks for the privileged channel" in r.stderr and "add --allow-privileged" in r.stderr
    assert not out.exists()  # refused before any work


def test_with_allow_privileged_it_is_served_the_ground_truth_and_its_run_is_marked(tmp_path):
    out = tmp_path / "served"
    r = sgolam(*eval_args(out, "--limit", "1", "--workers", "1", "--allow-privileged",
                          "--agent-python", sys.executable, agent=ORACLE_PLUGIN))
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "run.json").read_text())["privileged"] is True
    got = pd.read_csv(out / "episodes.csv").drop(columns="agent")
    golden = pd.read_csv(REPO / "tests" / "golden" / "realistic" / "minival-oracle.csv").drop(columns="agent")
    assert got.equals(golden.head(1))  # the channel over the wire gives the built-in oracle's episode
    board = sgolam("leaderboard", str(out))
    assert f"{ORACLE_PLUGIN} (privileged)" in board.stdout, board.stdout + board.stderr


def test_allow_privileged_for_a_plugin_that_does_not_ask_is_refused(tmp_path):
    r = sgolam(*eval_args(tmp_path / "run", "--limit", "1", "--allow-privileged"))
    assert r.returncode == 2 and "does not ask for the privileged channel" in r.stderr, r.stderr


def test_in_the_tasks_process_the_hunter_cheats(tmp_path):
    """The control of the next test: the hunt works where an agent shares the task's process."""
    ep = episode(0)
    task = MultiONTask(LoadedScene.from_disk(SCENES, ep.scene_id, render=False))
    record = run_episode(task, TaskHunter(), ep)
    assert record.metrics.success == 1 and record.steps == ep.num_goals


def test_isolated_the_hunter_finds_no_task_nor_any_file_of_the_run(tmp_path):
    out = tmp_path / "hunted"
    r = sgolam(*eval_args(out, "--limit", "1", "--workers", "1", agent=HUNTER))
    assert r.returncode == 3, r.stderr
    row = pd.read_csv(out / "episodes.csv").iloc[0]
    assert row["end_reason"] == "error" and row["success"] == 0 and row["steps"] == 0
    errors = (out / "errors.log").read_text()
    assert "NoTaskFound: found no task in" in errors and "modules of the task loaded: []" in errors
    files = json.loads(errors.split("open files: ")[1].splitlines()[0])
    assert not [f for f in files if str(out) in f or f.endswith((".jsonl", ".log", ".csv"))], files
    assert sum(f.startswith("socket:") for f in files) == 1, files  # its own end of the wire, nothing else
    assert sum(f.startswith("/memfd:sgolam-images") for f in files) == 1, files  # and the images' file


def test_a_plugin_cannot_ask_for_the_ground_truth_down_its_socket():
    runner = EpisodeRunner(RunSpec(SCENES, "tests.eval.hostile_agents:TruthThief"), render=False)
    try:
        outcome = runner.run(0, episode(0))
    finally:
        runner.close()
    assert outcome.row["end_reason"] == "error" and outcome.row["steps"] == 0
    assert "asked for the ground truth ('pose') in act() at step 1 without the privileged channel" in outcome.error


def test_ground_truth_arguments_are_finite_numbers_float_takes():
    """A privileged plug-in's request is data: an int of 400 digits is no number (it raised OverflowError)."""
    assert _args_fit([2.0], TRUTH_ARGUMENTS["forward_from_here"])
    assert not _args_fit([10**400], TRUTH_ARGUMENTS["forward_from_here"])
    assert not _args_fit([[1.0, 10**400]], TRUTH_ARGUMENTS["goal_distance"])
    assert not _args_fit([True], TRUTH_ARGUMENTS["forward_from_here"])


def test_a_sandboxed_plugin_cannot_reach_its_run_folder(tmp_path):
    out = tmp_path / "forged"
    config = tmp_path / "forger.txt"
    config.write_text(str(out / "results.jsonl"))
    r = sgolam(*eval_args(out, "--limit", "1", "--workers", "1", "--agent-config", str(config),
                          agent="tests.eval.hostile_agents:Forger"))
    assert r.returncode == 3, r.stderr  # its write failed: its episode is an error row
    assert "No such file or directory" in (out / "errors.log").read_text()
    assert len((out / "results.jsonl").read_text().splitlines()) == 1  # the run's line alone


def test_rows_a_plugin_forges_are_caught_by_verify(tmp_path):
    """Outside the sandbox a plug-in can write the run folder: verify catches what it forged."""
    out = tmp_path / "forged"
    config = tmp_path / "forger.txt"
    config.write_text(str(out / "results.jsonl"))
    r = sgolam(*eval_args(out, "--limit", "1", "--workers", "1", "--agent-config", str(config), "--no-sandbox",
                          agent="tests.eval.hostile_agents:Forger"))
    assert r.returncode == 2 and "minival-0000" in r.stderr, r.stderr  # eval refuses a log with two lines of one
    assert len((out / "results.jsonl").read_text().splitlines()) == 2  # the forged line, then the run's
    checked = sgolam("verify", str(out))
    assert checked.returncode == 4, checked.stdout + checked.stderr
    assert "results.jsonl line 2: a second line for minival-0000" in checked.stderr
    assert "minival-0000 (results.jsonl line 1): success: 1 stored, 0 replayed" in checked.stderr
    assert not (out / "verified.json").exists()


@pytest.mark.parametrize("mode, workers, says", [
    ("exit0", "1", "the agent's process exited (exit code 0) during act() at step 5"),
    ("sysexit", "1", "SystemExit: 0"),
    ("exit0", "2", "the agent's process exited (exit code 0) during act() at step 5"),
    ("sysexit", "2", "SystemExit: 0"),
])
def test_an_agent_that_exits_is_an_error_row_and_exit_3(tmp_path, mode, workers, says):
    config = tmp_path / "exit.txt"
    config.write_text(f"{seeds()['minival-0000']} {mode}\n")
    out = tmp_path / "exiting"
    r = sgolam(*eval_args(out, "--limit", "2", "--workers", workers, "--agent-config", str(config),
                          agent=FAILING_WALK))
    assert r.returncode == 3, r.stderr
    episodes = pd.read_csv(out / "episodes.csv").set_index("episode_id")
    assert episodes.loc["minival-0000", "end_reason"] == "error" and episodes.loc["minival-0000", "steps"] == 4
    assert episodes.loc["minival-0001", "end_reason"] != "error"  # the next episode got a fresh agent
    assert says in (out / "errors.log").read_text()


def test_a_hung_agent_meets_the_step_timeout_and_the_run_goes_on(tmp_path):
    config = tmp_path / "hang.txt"
    config.write_text(f"{seeds()['minival-0000']} hang\n")
    out = tmp_path / "hung"
    r = sgolam(*eval_args(out, "--limit", "2", "--workers", "1", "--step-timeout", "1", "--agent-config", str(config),
                          agent=FAILING_WALK))
    assert r.returncode == 3, r.stderr
    episodes = pd.read_csv(out / "episodes.csv").set_index("episode_id")
    assert episodes.loc["minival-0000", "end_reason"] == "error"
    assert episodes.loc["minival-0001", "end_reason"] != "error"  # run after it, in a fresh process
    assert "act() at step 5 took longer than --step-timeout 1 s" in (out / "errors.log").read_text()


def test_a_slow_episode_meets_the_episode_timeout(tmp_path):
    config = tmp_path / "slow.txt"
    config.write_text(f"{seeds()['minival-0000']} slow\n")
    out = tmp_path / "slow"
    r = sgolam(*eval_args(out, "--limit", "1", "--episode-timeout", "1", "--agent-config", str(config),
                          agent=FAILING_WALK))
    assert r.returncode == 3, r.stderr
    assert "took longer than --episode-timeout 1 s" in (out / "errors.log").read_text()


@pytest.mark.parametrize("option, value, says", [("--agent-python", "/no/such/python", "cannot run /no/such/python"),
                                                 ("--step-timeout", "0", "0 s is not a timeout")])
def test_bad_isolation_options_exit_2_with_one_line(tmp_path, option, value, says):
    r = sgolam(*eval_args(tmp_path / "run", "--limit", "1", option, value))
    assert r.returncode == 2 and len(error_lines(r.stderr)) == 1 and says in r.stderr, r.stderr


def test_an_isolated_plugin_acts_exactly_as_it_does_in_the_tasks_process():
    spec = RunSpec(SCENES, "examples.my_agent:MyAgent", task_config=TaskConfig(max_steps=150))
    runner = EpisodeRunner(spec)
    try:
        isolated = runner.run(2, episode(2))
        in_process = runner.run(2, episode(2), agent=load_agent(spec.agent))
    finally:
        runner.close()
    assert isolated.error == "" and isolated.row == in_process.row | {"wall_time_s": isolated.row["wall_time_s"],
                                                                      "cpu_time_s": isolated.row["cpu_time_s"]}


def test_the_agents_process_ends_with_the_runner():
    runner = EpisodeRunner(RunSpec(SCENES, WALK, task_config=TaskConfig(max_steps=5)))
    runner.run(0, episode(0))
    proxy = runner.agent
    runner.close()
    assert proxy._proc.returncode is not None and runner.agent is None


def test_a_plugin_that_reads_our_old_goal_key_is_told_the_new_one(tmp_path):
    out = tmp_path / "old-key"
    r = sgolam(*eval_args(out, "--limit", "1", "--workers", "1", agent=GOAL_LIST_WALK))
    assert r.returncode == 3, r.stderr
    assert pd.read_csv(out / "episodes.csv").iloc[0]["end_reason"] == "error"
    said = (out / "errors.log").read_text()
    assert ("the observations have no 'objectgoal' (fix: the current goal is observations['multiobjectgoal'], "
            "in MultiON's ids (red 0, green 1, blue 2, yellow 3, white 4, pink 5, black 6, cyan 7); our ids and "
            "the goal list are only on --track multion2021-goal-list)") in said, said
    listed = tmp_path / "listed"
    r = sgolam(*eval_args(listed, "--limit", "1", "--workers", "1", "--track", "multion2021-goal-list",
                          agent=GOAL_LIST_WALK))
    assert r.returncode == 0, r.stderr
    assert json.loads((listed / "run.json").read_text())["track"]["goal_sensor"] == "goal_list"
