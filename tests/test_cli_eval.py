"""`sgolam eval` and `sgolam leaderboard` end to end on a small scene folder made here."""

from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest

from sgolam_cli.world.dataset.generator import SceneSampler, generate_episodes
from sgolam_cli.world.dataset.episodes import save_episodes
from sgolam_cli.world.scene_store import save_scene
from tests.layouts import wide_two_rooms


def sgolam(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=600)


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    root = tmp_path_factory.mktemp("world")
    layout = wide_two_rooms()
    save_scene(layout, root / "scenes", "minival/two_rooms")
    episodes = generate_episodes([SceneSampler("minival/two_rooms", layout)], 2, 3, seed=2, prefix="m")
    save_episodes(episodes, root / "eps.json")
    return root


def test_oracle_run_writes_every_report_and_is_repeatable(world):
    for name in ("a", "b"):
        r = sgolam("eval", str(world / "eps.json"), "--agent", "oracle", "--root", str(world / "scenes"),
                   "--out", str(world / name))
        assert r.returncode == 0, r.stderr
    episodes = pd.read_csv(world / "a" / "episodes.csv")
    assert len(episodes) == 3 and (episodes["success"] == 1).all()
    assert episodes["spl"].min() > 0.8
    assert (world / "a" / "episodes.csv").read_bytes() == (world / "b" / "episodes.csv").read_bytes()
    summary = pd.read_csv(world / "a" / "summary.csv")
    assert summary.loc[0, "num_goals"] == 2 and summary.loc[0, "success"] == 1.0
    meta = json.loads((world / "a" / "run.json").read_text())
    assert meta["agent"] == "oracle" and len(meta["episodes_sha256"]) == 64
    assert meta["privileged"] is True  # the oracle takes the task's ground truth
    board = sgolam("leaderboard", str(world / "a"), str(world / "b"), "--format", "markdown")
    assert board.returncode == 0 and board.stdout.count("| oracle (privileged) |") == 2 and "2-ON" in board.stdout
    assert "\n(privileged): a privileged agent reads the task's ground truth" in board.stdout


def test_bad_inputs_exit_2_with_one_line(world, tmp_path):
    r = sgolam("eval", str(tmp_path / "missing.json"), "--agent", "oracle")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "file not found" in r.stderr
    r = sgolam("eval", str(world / "eps.json"), "--agent", "nobody", "--root", str(world / "scenes"),
               "--out", str(tmp_path / "x"))
    assert r.returncode == 2 and "unknown agent 'nobody'" in r.stderr
    r = sgolam("eval", str(world / "eps.json"), "--agent", "oracle", "--root", str(tmp_path))
    assert r.returncode == 2 and "not found" in r.stderr and "Traceback" not in r.stderr
