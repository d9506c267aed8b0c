"""Challenge tracks: the registry, the rules a track changes in the task (view points, actuation
noise exact against the walls with GPS and compass on the true pose, reruns identical), 5-ON
metrics by hand, and the refusal of another track's episode file."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.task.metrics import episode_metrics
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.spec import FOUND, MOVE_FORWARD, TURN_LEFT, NoiseSpec, TaskConfig
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS, check_track_episodes, get_track, rule_differences
from sgolam_cli.world.dataset.episodes import EpisodeSet, load_episodes
from tests.layouts import wide_two_rooms
from tests.task.test_multion import episode

ACTUATION_ONLY = TaskConfig(noise=NoiseSpec(actuation_multiplier=0.5))


@pytest.fixture(scope="module")
def scene() -> LoadedScene:
    return LoadedScene("minival/two_rooms", wide_two_rooms())


def test_the_default_track_is_todays_rules_and_every_track_is_recorded_whole():
    assert DEFAULT_TRACK == "multion2021" and TRACKS[DEFAULT_TRACK].rules == TaskConfig()
    assert get_track("multion2022").rules.success_distance == 1.0 and get_track("multion2022").goals == 5
    noisy = get_track("multion2021-noisy").describe()
    assert noisy["noise"] == {"rgb_intensity": 0.1, "depth_multiplier": 1.0, "actuation_multiplier": 0.5}
    assert {"name", "version", "goals", "distractors", "success_distance", "success_to", "max_steps"} <= set(noisy)
    with pytest.raises(InputError, match="unknown track 'multion2030'"):
        get_track("multion2030")


def test_rule_differences_name_each_rule():
    base, noisy = TRACKS["multion2021"].describe(), TRACKS["multion2021-noisy"].describe()
    assert rule_differences(base, noisy) == ["name: 'multion2021' -> 'multion2021-noisy'",
                                             f"noise: {base['noise']!r} -> {noisy['noise']!r}"]


def test_an_episode_file_of_another_track_is_refused():
    ep = episode()  # 2 goals, 1 distractor
    mine = EpisodeSet("eps.json", (ep,), "0", track="multion2022")
    with pytest.raises(InputError, match="made for track 'multion2022'.*success_distance: 1.0 -> 1.5") as e:
        check_track_episodes(TRACKS["multion2021"], mine)
    assert e.value.field == "track" and "--track multion2022" in e.value.fix
    with pytest.raises(InputError, match="1 distractors; track multion2022 has 1 to 5 goals and 3"):
        check_track_episodes(TRACKS["multion2022"], mine)
    check_track_episodes(TRACKS["multion2021"], EpisodeSet("old.json", (ep,), "0"))  # names none: runs anywhere


def test_a_file_made_for_multion2021_runs_with_the_goal_list_and_back():
    """The goal sensor changes what agents are told, not the episodes."""
    ep = replace(episode(), distractors=())
    for made_for, runs_on in (("multion2021", "multion2021-goal-list"), ("multion2021-goal-list", "multion2021")):
        check_track_episodes(TRACKS[runs_on], EpisodeSet("eps.json", (ep,), "0", track=made_for))
    with pytest.raises(InputError, match="made for track 'multion2021-goal-list'"):
        check_track_episodes(TRACKS["multion2021-noisy"], EpisodeSet("eps.json", (ep,), "0", track="multion2021-goal-list"))


@pytest.mark.parametrize("path, track", [("5_ON/val.json", "multion2022"),
                                         ("2023_cylinders/val.json", "multion2023-cylinders")])
def test_each_shipped_track_val_set_names_its_track_and_holds_its_counts(path, track):
    episode_set = load_episodes(Path(__file__).parents[2] / "episodes" / path)
    assert episode_set.track == track and len(episode_set.episodes) == 110
    check_track_episodes(TRACKS[track], episode_set)  # raises on another goal or distractor count
    assert {ep.num_goals for ep in episode_set.episodes} == {TRACKS[track].goals}


def test_five_on_metrics_by_hand():
    legs = (2.0, 3.0, 4.0, 5.0, 6.0)  # d_k = 20 m
    partial = episode_metrics(legs, [2.5, 6.0, 12.0], 30.0)  # 3 of 5 found, the third after 12 m
    assert partial.success == 0 and partial.progress == pytest.approx(0.6) and partial.spl == 0
    assert partial.ppl == pytest.approx(0.6 * 9.0 / 12.0)  # d_3 = 2 + 3 + 4
    whole = episode_metrics(legs, [2.0, 5.0, 9.0, 14.0, 25.0], 25.0)
    assert (whole.success, whole.progress) == (1, 1.0)
    assert whole.spl == pytest.approx(20.0 / 25.0) and whole.ppl == pytest.approx(20.0 / 25.0)


def test_view_points_count_from_the_cylinder_touching_ring(scene):
    # The goal at (3, 2) is 1.5 m from a start at (1.5, 2): 1.5 m less the cylinder's radius and the
    # body's to its view points, which a success distance halfway between reaches and the centre rule does not.
    ring = episode().goals[0].radius + scene.nav.agent_radius
    rules = TaskConfig(success_distance=1.5 - ring / 2)
    for success_to, found in (("centre", False), ("view_points", True)):
        task = MultiONTask(scene, replace(rules, success_to=success_to))
        task.reset(episode(start=(1.5, 2.0)))
        assert task.found_distance() == pytest.approx(1.5 - (ring if found else 0.0), abs=1e-6)
        task.step(FOUND)
        assert task.goal_index == (1 if found else 0)


def walk(task: MultiONTask, actions) -> list[dict]:
    observations = [task.reset(episode())]
    for a in actions:
        obs, done = task.step(a)
        observations.append(obs)
    return observations


def test_actuation_noise_moves_the_true_pose_that_gps_and_compass_report(scene):
    task = MultiONTask(scene, ACTUATION_ONLY)
    observations = walk(task, [MOVE_FORWARD] * 6 + [TURN_LEFT] * 3 + [MOVE_FORWARD] * 6)
    ep = task.episode
    x, y = task.position - np.asarray(ep.start_position[:2])
    c, s = math.cos(ep.start_yaw), math.sin(ep.start_yaw)
    assert observations[-1]["gps"] == pytest.approx([c * x + s * y, -s * x + c * y], abs=1e-5)
    assert observations[-1]["compass"] == pytest.approx(task.yaw - ep.start_yaw)
    assert task.drift != 0.0  # the heading is not the commanded one
    path = np.array(task.record.trajectory)[:, :2]
    assert task.record.path_length == pytest.approx(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    assert task.record.path_length != pytest.approx(12 * 0.25)  # the steps' lengths are noisy


def test_a_noisy_move_stops_at_the_wall(scene):
    task = MultiONTask(scene, ACTUATION_ONLY)
    walk(task, [MOVE_FORWARD] * 60)  # far into the wall ahead
    assert task.record.collisions > 0
    assert scene.body.is_free(task.position)


def test_noisy_runs_repeat_exactly(scene):
    runs = []
    for _ in range(2):
        task = MultiONTask(scene, ACTUATION_ONLY)
        walk(task, [MOVE_FORWARD, TURN_LEFT, MOVE_FORWARD, MOVE_FORWARD] * 5)
        runs.append(task.record.trajectory)
    assert runs[0] == runs[1]
    quiet = MultiONTask(scene)
    walk(quiet, [MOVE_FORWARD, TURN_LEFT, MOVE_FORWARD, MOVE_FORWARD] * 5)
    assert quiet.record.trajectory != runs[0]


def test_the_gym_env_takes_the_track(tmp_path):
    from pathlib import Path

    from sgolam_cli.task.gym_env import MultiONEnv
    from sgolam_cli.world.dataset.episodes import load_episodes, save_episodes

    root = Path(__file__).resolve().parents[2]
    minival, scenes = root / "episodes" / "minival.json", root / "scenes"
    env = MultiONEnv(minival, scenes, track="multion2021-noisy", max_steps=50)
    assert env.task_config == replace(TRACKS["multion2021-noisy"].rules, max_steps=50)
    made_for_2022 = tmp_path / "eps.json"
    save_episodes(list(load_episodes(minival).episodes), made_for_2022, track="multion2022")
    with pytest.raises(InputError, match="made for track 'multion2022'"):
        MultiONEnv(made_for_2022, scenes)
