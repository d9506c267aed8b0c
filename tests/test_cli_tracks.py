"""`--track` end to end: eval records the track, refuses another track's episode file (exit 2,
one line), reruns of a noisy track are byte-identical whatever the workers, the leaderboard
groups by track and compare refuses two tracks unless asked, naming the rule that differs."""

from __future__ import annotations

import json

import pytest

from sgolam_cli.world.dataset.episodes import load_episodes, save_episodes
from tests.test_cli_eval import sgolam, world  # noqa: F401  (world: the fixture, a house and its episodes)


@pytest.fixture(scope="module")
def eps2022(world):
    """The world's episodes, as a file made for the multion2022 track."""
    path = world / "eps2022.json"
    save_episodes(list(load_episodes(world / "eps.json").episodes), path, track="multion2022")
    return path


def run(world, name: str, track: str, *extra: str):
    return sgolam("eval", str(world / "eps.json"), "--agent", "oracle", "--root", str(world / "scenes"),
                  "--track", track, "--out", str(world / name), *extra)


def test_another_tracks_episode_file_is_refused_with_exit_2(world, eps2022):
    r = sgolam("eval", str(eps2022), "--agent", "oracle", "--root", str(world / "scenes"),
               "--track", "multion2021", "--out", str(world / "refused"))
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0, r.stderr
    assert "made for track 'multion2022'" in r.stderr and "--track multion2022" in r.stderr
    assert not (world / "refused").exists()
    r = run(world, "unknown", "multion1999")
    assert r.returncode == 2 and "unknown track 'multion1999'" in r.stderr


def test_noisy_runs_are_identical_and_compare_names_the_rule(world):
    for name, track, workers in (("quiet", "multion2021", "1"), ("noisy1", "multion2021-noisy", "1"),
                                 ("noisy2", "multion2021-noisy", "2")):
        r = run(world, name, track, "--workers", workers)
        assert r.returncode == 0, r.stderr
    for table in ("episodes.csv", "summary.csv"):
        assert (world / "noisy1" / table).read_bytes() == (world / "noisy2" / table).read_bytes()
    assert (world / "quiet" / "episodes.csv").read_bytes() != (world / "noisy1" / "episodes.csv").read_bytes()
    meta = json.loads((world / "noisy1" / "run.json").read_text())
    assert meta["track"]["name"] == "multion2021-noisy" and meta["track"]["noise"]["actuation_multiplier"] == 0.5
    r = sgolam("compare", str(world / "quiet"), str(world / "noisy1"))
    assert r.returncode == 2 and "different tracks" in r.stderr and "noise:" in r.stderr
    r = sgolam("compare", str(world / "quiet"), str(world / "noisy1"), "--across-tracks")
    assert r.returncode in (0, 1) and "note: the tracks differ: name: 'multion2021' -> 'multion2021-noisy'" in r.stdout
    board = sgolam("leaderboard", str(world / "noisy1"), str(world / "quiet"))
    assert board.returncode == 0 and "Track" in board.stdout
    lines = [line for line in board.stdout.splitlines() if "oracle" in line]
    assert "multion2021 " in lines[0] and "multion2021-noisy" in lines[1]  # grouped by track
    assert sgolam("verify", str(world / "noisy2")).returncode == 0  # replays on the run's own track
