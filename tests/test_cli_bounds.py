"""Every count option has a range (eval/bounds.py), and a count outside it is bad input (one line,
exit 2) before anything is allocated or started: an episode range is checked against the file
before it is expanded, and no count asks for more memory or processes than the machine has."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval import bounds
from sgolam_cli.eval.compare import compare_runs
from sgolam_cli.eval.selection import Selection
from sgolam_cli.world.dataset.episodes import load_episodes
from tests.eval.helpers import sgolam_main as sgolam

REPO = Path(__file__).resolve().parents[1]
MINIVAL = REPO / "episodes" / "minival.json"


def eval_args(tmp_path: Path, *extra: str) -> list[str]:
    return ["eval", str(MINIVAL), "--agent", "oracle", "--root", str(REPO / "scenes"), "--out", str(tmp_path / "run"),
            *extra]


many_cores = bounds.LOCAL_WORKERS_PER_CORE * (os.cpu_count() or 1) + 1


@pytest.mark.parametrize("args, said", [
    (["--episodes", "0-100000000000"], "--episodes: index 100000000000 is past the end"),
    (["--episodes", "2,1-99999999999999999"], "past the end"),
    (["--episodes", "0-" + "9" * 5000], "is not an index or a range"),
    (["--limit", str(bounds.MAX_LIMIT + 1)], f"--limit: {bounds.MAX_LIMIT + 1} is outside 1-{bounds.MAX_LIMIT}"),
    (["--workers", str(many_cores)], f"--workers: {many_cores} is outside 1-{many_cores - 1} here"),
    (["--workers", "100000", "--backend", "ray"], "--workers: 100000 is outside 1-1024 with --backend ray"),
])
def test_eval_counts_outside_their_range_are_refused_before_work(tmp_path, monkeypatch, capsys, args, said):
    if "ray" in args:
        pytest.importorskip("ray")
    code, err = sgolam(monkeypatch, capsys, *eval_args(tmp_path, *args))
    assert code == 2 and err.count("\n") == 1 and said in err, err
    assert not (tmp_path / "run").exists()


def test_a_range_is_checked_against_the_file_before_it_is_expanded():
    episodes = load_episodes(MINIVAL).episodes
    huge = Selection.from_options("0-100000000000", None, None, None)
    assert huge.ranges == ((0, 100_000_000_000),)  # nothing expanded
    with pytest.raises(InputError, match="past the end"):
        huge.apply(episodes, MINIVAL)
    assert [i for i, _ in Selection.from_options("1-2,0", None, None, None).apply(episodes, MINIVAL)] == [0, 1, 2]


@pytest.mark.parametrize("args, said", [
    (["compare", "a", "b", "--resamples", "1000000000"], "Invalid value for '--resamples'"),
    (["bench", "--steps", "1000000000"], "Invalid value for '--steps'"),
    (["bench", "--rounds", "1000"], "Invalid value for '--rounds'"),
    (["bench", "--workers", "1", "--limit", "10000000"], "Invalid value for '--limit'"),
])
def test_other_counts_are_refused_as_usage_errors(monkeypatch, capsys, args, said):
    code, err = sgolam(monkeypatch, capsys, *args)
    assert code == 2 and err.count("\n") == 1 and said in err, err


def test_compare_bounds_its_resamples_itself():
    with pytest.raises(InputError, match="--resamples: 1000000000 is outside 1-1000000"):
        compare_runs(Path("a"), Path("b"), resamples=10**9)


def test_a_scene_too_large_to_draw_is_refused_before_its_picture_is_allocated(tmp_path, monkeypatch, capsys):
    """A layout of a 2 km square (a file of a few hundred bytes) at 40 px/m would be 6,400 Mpx."""
    from sgolam_cli.world.layout import Layout, Room, rectangle
    from sgolam_cli.world.scene_store import save_scene

    square = Layout(id="huge", boundary=rectangle(0, 0, 2000, 2000), rooms=(Room("hallway", rectangle(0, 0, 2000, 2000)),))
    save_scene(square, tmp_path / "scenes", "t/huge")
    code, err = sgolam(monkeypatch, capsys, "scenes", "show", "t/huge", "--root", str(tmp_path / "scenes"),
                       "--out", str(tmp_path / "huge.png"))
    assert code == 2 and err.count("\n") == 1, err
    assert "t/huge: a picture of its 2000 x 2000 m at 40 px/m would be" in err and "over 64 Mpx" in err
    assert "or draw it at 3.9 px/m or less)" in err
    assert not (tmp_path / "huge.png").exists()
