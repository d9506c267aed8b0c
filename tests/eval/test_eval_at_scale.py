"""`sgolam eval` at scale on the shipped minival set (4 episodes, 3-ON): pictures and videos,
serial = parallel, a killed run resumed, failing agents and workers, episode selection, and
`sgolam show` replaying a finished run. The agent is a scripted short walk (tests/eval/
scripted_agents.py): 50-125 steps an episode whatever the real agents' tuning, with collisions."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import pytest

from sgolam_cli.eval.pictures.episode import TRAJECTORY_BGR
from sgolam_cli.eval.replay import show_episode
from sgolam_cli.eval.selection import Selection
from sgolam_cli.errors import InputError
from sgolam_cli.task.noise_seeds import agent_seed
from sgolam_cli.world.dataset.episodes import load_episodes

REPO = Path(__file__).resolve().parents[2]
MINIVAL = REPO / "episodes" / "minival.json"
SCENES = REPO / "scenes"
WALK = "tests.eval.scripted_agents:ShortWalk"
FAILING_WALK = "tests.eval.scripted_agents:FailingWalk"


def command(*args: str) -> list[str]:
    return [sys.executable, "-m", "sgolam_cli.cli", *args]


def sgolam(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(command(*args), capture_output=True, text=True, cwd=REPO, timeout=600, env=env)


def eval_args(out: Path, *extra: str, agent: str = WALK) -> list[str]:
    return ["eval", str(MINIVAL), "--agent", agent, "--root", str(SCENES), "--out", str(out), *extra]


def results_lines(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines() if line.strip()]


def frames(path: Path) -> list[np.ndarray]:
    capture = cv2.VideoCapture(str(path))
    assert capture.isOpened(), path
    out = []
    while True:
        ok, frame = capture.read()
        if not ok:
            return out
        out.append(frame)


@pytest.fixture(scope="module")
def clean_run(tmp_path_factory) -> Path:
    """One serial run of minival with every picture: the reference of the other tests."""
    out = tmp_path_factory.mktemp("clean") / "run"
    r = sgolam(*eval_args(out, "--workers", "1", "--topdown", "--video"))
    assert r.returncode == 0, r.stderr
    return out


def test_every_episode_gets_a_topdown_picture_and_a_video(clean_run):
    episodes = pd.read_csv(clean_run / "episodes.csv")
    assert len(episodes) == 4 and episodes["end_reason"].isin(["wrong_found", "success"]).all()
    assert episodes["collisions"].sum() > 0 and episodes["steps"].between(50, 130).all()
    for row in episodes.itertuples():
        image = cv2.imread(str(clean_run / "topdown" / f"{row.episode_id}.png"))
        assert image is not None and image.shape[0] > 300 and image.shape[1] >= 520
        assert len(np.unique(image.reshape(-1, 3), axis=0)) > 100  # a drawn house, not a blank
        assert (image == TRAJECTORY_BGR).all(axis=2).sum() > 50  # the trajectory is on it
        video = frames(clean_run / "videos" / f"{row.episode_id}.mp4")
        assert len(video) == row.steps  # one frame per step
        assert video[0].shape[0] == 296 and video[0].shape[1] > 2 * 256 + 150  # header; RGB | depth | top-down
        assert video[0].std() > 20 and np.abs(video[-1].astype(int) - video[0]).mean() > 1
    assert not (clean_run / "errors.log").exists()
    lines = results_lines(clean_run)
    assert all(len(r["actions"]) == r["steps"] and set(r["actions"]) <= set("0123") for r in lines)


def test_parallel_run_gives_the_serial_episodes_csv(clean_run, tmp_path):
    r = sgolam(*eval_args(tmp_path / "par", "--workers", "2"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "par" / "episodes.csv").read_bytes() == (clean_run / "episodes.csv").read_bytes()
    assert not (tmp_path / "par" / "topdown").exists()  # pictures only when asked


def test_a_killed_run_resumes_to_every_episode_exactly_once(clean_run, tmp_path):
    out = tmp_path / "killed"
    proc = subprocess.Popen(command(*eval_args(out, "--workers", "2")), cwd=REPO, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = out / "results.jsonl"
    deadline = time.monotonic() + 300
    while not (log.exists() and log.read_text().count("\n") >= 1):
        assert proc.poll() is None and time.monotonic() < deadline, "the run ended before it could be killed"
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the CLI and its workers, with no chance to clean up
    proc.wait()
    before = {r["index"] for r in results_lines(out)}
    assert 1 <= len(before) < 4
    r = sgolam(*eval_args(out, "--workers", "2", "--resume"))
    assert r.returncode == 0, r.stderr
    lines = results_lines(out)
    assert sorted(r["index"] for r in lines) == [0, 1, 2, 3]  # nothing run twice, nothing lost
    episodes = pd.read_csv(out / "episodes.csv")
    assert episodes["episode_id"].is_unique and len(episodes) == 4
    assert (out / "episodes.csv").read_bytes() == (clean_run / "episodes.csv").read_bytes()


def seeds() -> dict[str, int]:
    """The seed each minival episode's agent is told (TaskInfo.seed), by which a scripted agent knows it."""
    return {e.episode_id: agent_seed(e.seed) for e in load_episodes(MINIVAL, SCENES).episodes}


def test_an_agent_that_raises_gives_an_error_row_and_exit_3(clean_run, tmp_path):
    config = tmp_path / "fail.txt"
    config.write_text(f"{seeds()['minival-0002']} raise\n")
    out = tmp_path / "raising"
    r = sgolam(*eval_args(out, "--workers", "1", "--agent-config", str(config), "--topdown", agent=FAILING_WALK))
    assert r.returncode == 3, r.stderr
    assert "1 episode(s) ended in an error" in r.stderr, r.stderr
    episodes = pd.read_csv(out / "episodes.csv").set_index("episode_id")
    clean = pd.read_csv(clean_run / "episodes.csv").set_index("episode_id")
    assert episodes.loc["minival-0002", "end_reason"] == "error"
    assert episodes.loc["minival-0002", "steps"] == 4  # the four steps before the failure are kept
    others = episodes.drop(index="minival-0002", columns="agent")
    assert others.equals(clean.drop(index="minival-0002", columns="agent"))  # the others ran as ever
    errors = (out / "errors.log").read_text()
    assert "--- minival-0002 (minival/house_0000)" in errors and "Traceback" in errors
    assert "PlannedFailure: planned failure of the test agent" in errors
    assert errors.count("--- ") == 1
    assert (out / "topdown" / "minival-0002.png").exists()  # the error episode is drawn too
    shown = show_episode(out, "minival-0002", out_dir=tmp_path / "shown")  # and replays to its error
    assert shown.mismatches == [] and shown.outcome.row["steps"] == 4
    assert (tmp_path / "shown" / "topdown" / "minival-0002.png").read_bytes() == \
        (out / "topdown" / "minival-0002.png").read_bytes()


@pytest.mark.parametrize("workers, mode, returned, pictures", [("1", "invalid", "7", []),
                                                               ("2", "none", "None", ["--video", "--topdown"])])
def test_an_invalid_action_stops_the_run_with_one_line_and_exit_2(tmp_path, workers, mode, returned, pictures):
    config = tmp_path / "invalid.txt"
    config.write_text(f"{seeds()['minival-0002']} {mode}\n")
    out = tmp_path / "invalid"
    scratch = tmp_path / "tmp"  # the workers' temporary files (a video being written)
    scratch.mkdir()
    env = {**os.environ, "TMPDIR": str(scratch)}
    r = sgolam(*eval_args(out, "--workers", workers, "--agent-config", str(config), *pictures, agent=FAILING_WALK),
               env=env)
    assert r.returncode == 2, r.stderr
    lines = [line for line in r.stderr.splitlines() if line.startswith("error:")]  # the rest is the bar
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert f"--agent {FAILING_WALK}: act() returned {returned} at step 5 of episode minival-0002" in lines[0]
    assert not [p for p in scratch.iterdir() if p.name.startswith("sgolam-video-")]  # its video discarded
    assert "return 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT or 3 TURN_RIGHT from act()" in lines[0]
    kept = results_lines(out)  # the episodes finished before it stay, whole, and are counted
    assert f"keep the {len(kept)} episode(s) finished" in lines[0]
    assert "minival-0002" not in {row["episode_id"] for row in kept}
    assert all(row["end_reason"] != "error" for row in kept)
    if workers == "1":  # serial runs go in scene order: minival-0000 (same scene) came first
        assert [row["episode_id"] for row in kept] == ["minival-0000"]


def test_an_agent_process_that_dies_becomes_an_error_row_and_the_run_goes_on(tmp_path):
    config = tmp_path / "die.txt"
    config.write_text(f"{seeds()['minival-0001']} exit\n")
    out = tmp_path / "dying"
    r = sgolam(*eval_args(out, "--workers", "2", "--agent-config", str(config), agent=FAILING_WALK))
    assert r.returncode == 3, r.stderr
    episodes = pd.read_csv(out / "episodes.csv").set_index("episode_id")
    assert episodes.loc["minival-0001", "end_reason"] == "error"
    assert (episodes.drop("minival-0001")["end_reason"] != "error").all()
    assert "the agent's process exited (exit code 7) during act() at step 5" in (out / "errors.log").read_text()


def test_selection_options_pick_episodes_by_index_id_and_scene(tmp_path):
    episodes = load_episodes(MINIVAL, SCENES).episodes

    def picked(**options) -> list[int]:
        options = {"episodes": None, "ids": None, "scenes": None, "limit": None} | options
        return [i for i, _ in Selection.from_options(**options).apply(episodes, MINIVAL)]

    assert picked(episodes="0-1,3") == [0, 1, 3]
    assert picked(ids="minival-0003, minival-0000") == [0, 3]
    assert picked(scenes="minival/house_0001") == [1, 3]
    assert picked(episodes="0-2", scenes="minival/house_0000") == [0, 2]
    assert picked(episodes="0-3", limit=2) == [0, 1]
    with pytest.raises(InputError, match=r"--episodes: range '3-1' runs backwards"):
        picked(episodes="3-1")
    r = sgolam(*eval_args(tmp_path / "one", "--ids", "minival-0002", "--scenes", "minival/house_0000"))
    assert r.returncode == 0, r.stderr
    assert pd.read_csv(tmp_path / "one" / "episodes.csv")["episode_id"].tolist() == ["minival-0002"]


BAD_SELECTIONS = [
    ("--episodes", "3-1", "runs backwards"),
    ("--episodes", "9", "past the end"),
    ("--episodes", "x", "is not an index or a range"),
    ("--ids", "minival-9999", "not in"),
    ("--scenes", "val/house_9999", "not in"),
]


@pytest.mark.parametrize("option, value, message", BAD_SELECTIONS)
def test_bad_selections_exit_2_with_one_line(tmp_path, monkeypatch, capsys, option, value, message):
    from sgolam_cli.cli import main  # in this process: the GL backend is chosen, the check is quick

    monkeypatch.setattr(sys, "argv", ["sgolam", *eval_args(tmp_path / "bad", option, value)])
    with pytest.raises(SystemExit) as exit_:
        main()
    stderr = capsys.readouterr().err
    assert exit_.value.code == 2, stderr
    assert message in stderr and stderr.strip().count("\n") == 0 and "Traceback" not in stderr
    assert not (tmp_path / "bad" / "run.json").exists()


def test_show_replays_the_same_pictures_from_the_stored_actions(clean_run, tmp_path):
    r = sgolam("show", str(clean_run), "minival-0002", "--video", "--out", str(tmp_path / "shown"))
    assert r.returncode == 0, r.stderr
    assert "warning" not in r.stderr
    shown = tmp_path / "shown"
    assert (shown / "topdown" / "minival-0002.png").read_bytes() == \
        (clean_run / "topdown" / "minival-0002.png").read_bytes()
    replayed = frames(shown / "videos" / "minival-0002.mp4")
    recorded = frames(clean_run / "videos" / "minival-0002.mp4")
    steps = pd.read_csv(clean_run / "episodes.csv").set_index("episode_id").loc["minival-0002", "steps"]
    assert len(replayed) == len(recorded) == steps
    assert all(np.array_equal(a, b) for a, b in zip(replayed, recorded))


def test_show_names_an_unknown_episode_and_an_unfinished_folder(clean_run, tmp_path):
    with pytest.raises(InputError, match=r"no episode 'minival-0042' in this run \(fix: use an id .*minival-0000"):
        show_episode(clean_run, "minival-0042")
    with pytest.raises(InputError, match=r"not a finished run folder \(no run.json\)"):
        show_episode(tmp_path, "minival-0000")
