"""`--track` end to end: eval records the track, refuses another track's episode file (exit 2,
one line), reruns of a noisy track are byte-identical whatever the workers, the leaderboard
groups by track and compare refuses two tracks unless asked, naming the rule that differs."""

from __future__ import annotations

import json

import pytest

from sgolam_cli.world.episode_generator import SceneSampler, generate_episodes
from sgolam_cli.world.episodes import save_episodes
from sgolam_cli.world.scene_store import save_scene
from tests.layouts import wide_two_rooms
from tests.test_cli_eval import sgolam


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    root = tmp_path_factory.mktemp("tracks")
    layout = wide_two_rooms()
    save_scene(layout, root / "scenes", "minival/two_rooms")
    episodes = generate_episodes([SceneSampler("minival/two_rooms", layout)], 2, 3, seed=2, prefix="m")
    save_episodes(episodes, root / "eps.json")
    save_episodes(episodes, root / "eps2022.json", track="multion2022")
    return root


def run(world, name: str, track: str, *extra: str):
    return sgolam("eval", str(world / "eps.json"), "--agent", "oracle", "--root", str(world / "scenes"),
                  "--track", track, "--out", str(world / name), *extra)


def test_another_tracks_episode_file_is_refused_with_exit_2(world):
    r = sgolam("eval", str(world / "eps2022.json"), "--agent", "oracle", "--root", str(world / "scenes"),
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
