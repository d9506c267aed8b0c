"""`sgolam eval` refuses, before any work starts, episodes the agent cannot do and runs that cannot
be stored: a start or goal off the navigable floor, a goal cut off from the start, a recorded leg
that is not our geodesic, an MJCF that does not compile, a run folder that cannot be written, a
disk too full for the run, or a resume whose episode file, agent or agent config changed."""

from __future__ import annotations

import dataclasses
import math
import shutil
import subprocess
import sys
from collections import namedtuple
from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder import folder as run_folder
from sgolam_cli.eval import evaluate
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.world.dataset.generator import SceneSampler
from sgolam_cli.world.dataset.episodes import Episode, Goal, save_episodes, yaw_rotation
from sgolam_cli.world.layout import Wall
from sgolam_cli.world.scene_store import save_scene
from tests.layouts import wide_two_rooms


@pytest.fixture(scope="module")
def scenes(tmp_path_factory) -> Path:
    """t/open: two rooms joined by a door at x = 5; t/closed: the same wall without its door."""
    root = tmp_path_factory.mktemp("scenes")
    layout = wide_two_rooms()
    save_scene(layout, root, "t/open")
    closed = dataclasses.replace(layout, walls=(Wall((5, 0), (5, 4), 0.1, ()),))
    save_scene(closed, root, "t/closed")
    return root


OPEN = SceneSampler("t/open", wide_two_rooms())


def episode(scene_id: str = "t/open", start=(1.0, 2.0), red=(9.0, 2.0), blue=(3.0, 1.0), episode_id="e-0") -> Episode:
    """An episode whose legs are t/open's geodesics (1 m where there is none: such an episode is
    refused for its placement first)."""
    goals = (Goal("cylinder_red", (*red, 0.0)), Goal("cylinder_blue", (*blue, 0.0)))
    legs = tuple(round(d, 4) if math.isfinite(d) else 1.0 for d in OPEN.legs(start, goals, ()))
    return Episode(episode_id, scene_id, (*start, 0.0), yaw_rotation(0.0), goals, (), legs, 9.0, 1)


def request(tmp_path: Path, scenes: Path, ep: Episode, **options) -> EvalRequest:
    path = tmp_path / "episodes.json"
    save_episodes([ep], path)
    return EvalRequest(path, "oracle", tmp_path / "run", scenes, **options)


def test_a_well_placed_episode_passes(tmp_path, scenes):
    assert prepare(request(tmp_path, scenes, episode())).total == 1


@pytest.mark.parametrize("ep, field, problem", [
    (episode(scene_id="t/closed"), "episodes[0].goals[0].position", "the cylinder_red goal cannot be reached from the start"),
    (episode(red=(7.5, 2.0)), "episodes[0].goals[0].position", "the cylinder_red goal is not on the navigable floor"),
    (episode(blue=(5.0, 0.5)), "episodes[0].goals[1].position", "the cylinder_blue goal is not on the navigable floor"),
    (episode(start=(12.0, 2.0)), "episodes[0].start_position", "is not on the navigable floor"),
    (episode(start=(3.0, 1.1)), "episodes[0].start_position", "is not on the navigable floor"),  # in blue
    (episode(start=(3.0, 1.235)), "episodes[0].start_position", "is not on the navigable floor"),  # 1.5 cm in
])
def test_misplaced_starts_and_goals_are_refused_before_work(tmp_path, scenes, ep, field, problem):
    req = request(tmp_path, scenes, ep)
    with pytest.raises(InputError) as e:
        prepare(req)
    assert e.value.field == field and problem in e.value.problem and "episode e-0" in e.value.problem
    assert "sgolam episodes check" in e.value.fix
    assert not req.out_dir.exists()  # nothing started


def test_the_cli_says_it_on_one_line_with_exit_2(tmp_path, scenes):
    req = request(tmp_path, scenes, episode(scene_id="t/closed"))
    done = subprocess.run([sys.executable, "-m", "sgolam_cli.cli", "eval", str(req.episodes), "--agent", "oracle",
                           "--root", str(scenes), "--out", str(req.out_dir)], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and done.stderr.startswith(f"error: {req.episodes}: episodes[0].goals[0]")


@pytest.mark.parametrize("leg, factor", [(0, 0.0001), (1, 1.5), (1, 1.006)])
def test_a_recorded_leg_that_is_not_our_geodesic_is_refused_before_work(tmp_path, scenes, leg, factor):
    good = episode()
    legs = list(good.geodesic_distances)
    legs[leg] = round(legs[leg] * factor, 4)  # SPL would be 0 or inflated by it
    req = request(tmp_path, scenes, dataclasses.replace(good, geodesic_distances=tuple(legs)))
    with pytest.raises(InputError) as e:
        prepare(req)
    assert e.value.field == f"episodes[0].info.geodesic_distances[{leg}]"
    assert f"recorded {legs[leg]:.4f} m, ours {good.geodesic_distances[leg]:.4f} m" in e.value.problem
    assert not req.out_dir.exists()


def test_legs_within_the_rounding_of_the_file_pass(tmp_path, scenes):
    good = episode()
    legs = (good.geodesic_distances[0] * 1.004, good.geodesic_distances[1] * 0.996)
    assert prepare(request(tmp_path, scenes, dataclasses.replace(good, geodesic_distances=legs))).total == 1


def test_many_legs_are_checked_on_processes_and_the_first_in_file_order_is_named(tmp_path, scenes, monkeypatch):
    monkeypatch.setattr(evaluate, "SERIAL_LEGS", 0)  # two scenes, two processes
    eps = [episode(scene_id=scene, episode_id=f"e-{i}") for i, scene in enumerate(["t/open"] * 3 + ["t/other"] * 3)]
    eps[5] = dataclasses.replace(eps[5], geodesic_distances=(1.0, 1.0))
    eps[4] = dataclasses.replace(eps[4], geodesic_distances=(eps[4].geodesic_distances[0], 99.0))
    shutil.copytree(scenes / "t" / "open", tmp_path / "scenes" / "t" / "other")
    shutil.copytree(scenes / "t" / "open", tmp_path / "scenes" / "t" / "open")
    path = tmp_path / "episodes.json"
    save_episodes(eps, path)
    with pytest.raises(InputError) as e:
        prepare(EvalRequest(path, "oracle", tmp_path / "run", tmp_path / "scenes", workers=2))
    assert e.value.field == "episodes[4].info.geodesic_distances[1]" and "(episode e-4, scene t/other)" in e.value.problem


def test_an_mjcf_that_does_not_compile_is_refused(tmp_path, scenes):
    broken = tmp_path / "scenes"
    shutil.copytree(scenes / "t" / "open", broken / "t" / "open")
    (broken / "t" / "open" / "scene.xml").write_text("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>")
    with pytest.raises(InputError, match="MJCF does not compile") as e:
        prepare(request(tmp_path, broken, episode()))
    assert e.value.source.endswith("scene.xml") and "regenerate the scene t/open" in e.value.fix


def test_a_run_folder_that_cannot_be_made_is_refused(tmp_path, scenes):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    req = dataclasses.replace(request(tmp_path, scenes, episode()), out_dir=blocker / "run")
    with pytest.raises(InputError, match="cannot write the run folder"):
        prepare(req)


@pytest.mark.parametrize("pictures, refused", [({}, False), ({"video": True}, True)])
def test_a_disk_too_full_for_the_run_is_refused(tmp_path, scenes, monkeypatch, pictures, refused):
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(run_folder.shutil, "disk_usage", lambda path: usage(10**9, 10**9 - 20_000_000, 20_000_000))
    req = request(tmp_path, scenes, episode(), **pictures)  # 20 MB: room for rows, not for a video
    if not refused:
        assert prepare(req).total == 1
        return
    with pytest.raises(InputError, match="only 20 MB free on its disk; 1 episode\\(s\\) with pictures need about 24 MB"):
        prepare(req)
    assert not (req.out_dir / "run.json").exists()


def test_resuming_needs_room_only_for_the_episodes_left(tmp_path, scenes, monkeypatch):
    req = request(tmp_path, scenes, episode())
    execute(prepare(req))  # the one episode finishes
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(run_folder.shutil, "disk_usage", lambda path: usage(10**9, 10**9 - 20_000_000, 20_000_000))
    resumed = prepare(dataclasses.replace(req, resume=True, video=True))  # nothing left to film
    assert resumed.total == 1 and resumed.todo == []


def test_a_refused_run_leaves_no_empty_folder(tmp_path, scenes, monkeypatch):
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(run_folder.shutil, "disk_usage", lambda path: usage(10**9, 10**9, 1_000))
    req = request(tmp_path, scenes, episode())
    with pytest.raises(InputError, match="only 0 MB free"):
        prepare(req)
    assert not req.out_dir.exists()


def test_resuming_a_run_whose_inputs_changed_says_what_changed(tmp_path, scenes):
    req = request(tmp_path, scenes, episode())
    execute(prepare(req))
    config = tmp_path / "oracle.toml"
    config.write_text("found_distance = 1.2\n")
    moved = tmp_path / "moved.json"
    save_episodes([episode(start=(1.0, 3.0))], moved)
    for change, what in [({"episodes": moved}, "episode file"), ({"agent": "random"}, "agent"),
                         ({"agent_config": config}, "agent config")]:
        with pytest.raises(InputError, match=f"cannot resume: {what} \\(.*\\) changed since the run started"):
            prepare(dataclasses.replace(req, resume=True, **change))
    assert prepare(dataclasses.replace(req, resume=True)).todo == []  # the same inputs resume
