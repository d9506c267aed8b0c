"""Regression: the shipped agents on the shipped minival episodes give the golden metrics, in both
worlds (the realistic one of episodes/minival.json and the clean one of episodes/clean/).

The golden files (tests/golden/<world>/minival-<agent>.csv) are the episodes.csv of serial runs; here
sgolam runs on two workers and the oracle on one, so a pass also shows that results do not
depend on the number of workers; and `sgolam show` must draw an episode's picture again byte for
byte from the stored actions (for sgolam, with the agent's map rebuilt alongside). A change that moves any number fails with the episodes and
columns that moved. When a change of behaviour is intended, rewrite the files with
``SGOLAM_UPDATE_GOLDEN=1 pytest tests/test_golden_runs.py`` and commit them with the reason.

``tests/golden/drawn_with.json`` names what drew the frames when the files were last written or
checked (the mujoco and PyOpenGL versions and the GL renderer, from run.json): the agents' actions
follow from the pixels, so a failure says whether this run drew with something else.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sgolam_cli.eval.runfolder.folder import PIXEL_VERSIONS, drawn_by

REPO = Path(__file__).resolve().parents[1]
GOLDEN = REPO / "tests" / "golden"
DRAWN_WITH = GOLDEN / "drawn_with.json"
WORLDS = {  # world: (episode file, scenes folder)
    "realistic": ("episodes/minival.json", "scenes"),
    "clean": ("episodes/clean/minival.json", "scenes/clean"),
}


def differences(got: pd.DataFrame, want: pd.DataFrame) -> list[str]:
    """Every (episode, column) whose value moved: exact for counts and names, 1e-6 for floats."""
    if list(got.columns) != list(want.columns) or list(got["episode_id"]) != list(want["episode_id"]):
        return [f"columns or episodes differ: {list(got.columns)} {list(got['episode_id'])}"]
    moved = []
    for column in want.columns:
        a, b = got[column].to_numpy(), want[column].to_numpy()
        if want[column].dtype.kind == "f":
            same = np.isclose(a.astype(float), b, rtol=0.0, atol=1e-6)
        else:
            same = a == b
        moved += [f"{got['episode_id'][i]}.{column}: {b[i]} -> {a[i]}" for i in np.flatnonzero(~same)]
    return moved


@pytest.mark.parametrize("world", WORLDS)
@pytest.mark.parametrize("agent, workers", [("sgolam", "2"), ("oracle", "1")])
def test_minival_metrics_equal_the_golden_values(tmp_path, world, agent, workers):
    out = tmp_path / agent
    update = bool(os.environ.get("SGOLAM_UPDATE_GOLDEN"))
    workers = "1" if update else workers  # golden files come from serial runs
    episodes, root = WORLDS[world]
    done = sgolam("eval", episodes, "--root", root, "--agent", agent, "--workers", workers, "--out", str(out),
                  "--topdown")
    assert done.returncode == 0, done.stderr
    golden = GOLDEN / world / f"minival-{agent}.csv"
    if update:
        golden.parent.mkdir(exist_ok=True)
        shutil.copyfile(out / "episodes.csv", golden)
        DRAWN_WITH.write_text(json.dumps(drawn_with(out), indent=1) + "\n")
        pytest.skip(f"rewrote {golden}")
    moved = differences(*(pd.read_csv(f, keep_default_na=False) for f in (out / "episodes.csv", golden)))  # a success's failure is ""
    assert not moved, (f"{agent} on minival moved from {golden.name} (written with {json.loads(DRAWN_WITH.read_text())}; "
                       f"this run drew with {drawn_with(out)}):\n" + "\n".join(moved))
    # `sgolam show` replays an episode to the same picture, the agent's map beside the house included
    shown = sgolam("show", str(out), "minival-0002", "--out", str(tmp_path / "shown"))
    assert shown.returncode == 0, shown.stderr + shown.stdout
    picture = "topdown/minival-0002.png"
    assert (tmp_path / "shown" / picture).read_bytes() == (out / picture).read_bytes()


def drawn_with(run: Path) -> dict[str, str]:
    """What drew a run's frames, as its run.json records it (``run_folder.drawn_by``)."""
    return drawn_by(json.loads((run / "run.json").read_text()))


def test_the_golden_files_name_what_drew_them():
    assert set(json.loads(DRAWN_WITH.read_text())) == {*PIXEL_VERSIONS, "GL renderer"}


def sgolam(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=900)


LEARNED_EPISODE = "0"  # minival-0000: both end on a wrong FOUND, nomap at step 113 after 5 collisions, projneural at 60


@pytest.mark.parametrize("agent", ["nomap", "projneural"])
def test_the_shipped_learned_weights_give_the_golden_minival_episode(tmp_path, agent):
    """One minival episode of each learned agent, from its shipped weights (a numpy forward
    pass): episodes.csv byte for byte. New weights change it: rewrite it with them."""
    out = tmp_path / agent
    done = sgolam("eval", "episodes/minival.json", "--agent", agent, "--episodes", LEARNED_EPISODE,
                  "--workers", "1", "--out", str(out))
    assert done.returncode == 0, done.stderr
    golden = GOLDEN / "realistic" / f"minival-{agent}.csv"
    if os.environ.get("SGOLAM_UPDATE_GOLDEN"):
        shutil.copyfile(out / "episodes.csv", golden)
        pytest.skip(f"rewrote {golden}")
    assert (out / "episodes.csv").read_bytes() == golden.read_bytes()
