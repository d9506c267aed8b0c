"""The MultiON rules on a hand-made house, without rendering."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT
from sgolam_cli.task.multion import MultiONTask, TaskConfig, wrap_angle
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import Episode, Goal, yaw_rotation
from tests.layouts import wide_two_rooms


def episode(start=(1.0, 2.0), yaw=0.0, goals=((3.0, 2.0), (8.0, 0.5)), legs=(2.0, 5.5)) -> Episode:
    names = ("cylinder_red", "cylinder_blue", "cylinder_green")
    gs = tuple(Goal(n, (x, y, 0.0)) for n, (x, y) in zip(names, goals))
    distractors = (Goal("cylinder_white", (1.0, 3.5, 0.0)),)
    return Episode("e-0", "minival/two_rooms", (*start, 0.0), yaw_rotation(yaw), gs, distractors, legs, 7.0, 1)


@pytest.fixture(scope="module")
def scene() -> LoadedScene:
    return LoadedScene("minival/two_rooms", wide_two_rooms())


def test_gps_and_compass_are_in_the_start_frame(scene):
    task = MultiONTask(scene)
    obs = task.reset(episode(yaw=math.pi / 2))  # facing +y
    assert obs["gps"].tolist() == [0.0, 0.0] and obs["compass"] == 0.0
    obs, _ = task.step(MOVE_FORWARD)  # moves to (1, 2.25): 0.25 forward in the start frame
    assert obs["gps"] == pytest.approx([0.25, 0.0], abs=1e-6)
    task.step(TURN_RIGHT)
    task.step(TURN_RIGHT)
    task.step(TURN_RIGHT)  # now facing +x, i.e. to the right of the start heading
    obs, _ = task.step(MOVE_FORWARD)
    assert obs["compass"] == pytest.approx(-math.pi / 2)
    assert obs["gps"] == pytest.approx([0.25, -0.25], abs=1e-6)
    assert obs["multiobjectgoal"] == 0  # red


def test_found_in_range_advances_then_wrong_found_ends(scene):
    task = MultiONTask(scene)
    task.reset(episode())
    obs, done = task.step(FOUND)  # 2 m from the red cylinder: too far
    assert done and obs is None and task.record.end_reason == "wrong_found"
    task.reset(episode())
    for _ in range(3):
        task.step(MOVE_FORWARD)  # to x = 1.75: 1.25 m from red
    obs, done = task.step(FOUND)
    assert not done and obs["multiobjectgoal"] == 2  # blue
    assert task.record.found_at == [pytest.approx(0.75)]
    m = task.record.metrics
    assert m.progress == 0.5 and m.success == 0.0


def test_blocked_move_stops_at_the_last_free_point_and_counts(scene):
    task = MultiONTask(scene)
    task.reset(episode(start=(4.5, 3.5), yaw=0.0, goals=((2.0, 1.0), (8.0, 0.5)), legs=(3.0, 6.0)))
    task.step(MOVE_FORWARD)  # the wall face is at x = 4.95: the body stops at 4.85
    obs, _ = task.step(MOVE_FORWARD)
    assert task.position[0] == pytest.approx(4.85, abs=1e-5)
    assert obs["collided"] and task.record.collisions >= 1
    assert task.record.path_length == pytest.approx(0.35, abs=1e-5)


def test_success_and_metrics_after_all_goals(scene):
    task = MultiONTask(scene)
    task.reset(episode(goals=((2.0, 2.0), (2.0, 3.0)), legs=(1.0, 1.0)))  # both within 1.5 m
    assert task.step(FOUND)[1] is False
    obs, done = task.step(FOUND)
    assert done and task.record.end_reason == "success"
    m = task.record.metrics
    assert (m.success, m.progress, m.spl, m.ppl) == (1.0, 1.0, 1.0, 1.0)


def test_step_limit_and_invalid_actions(scene):
    task = MultiONTask(scene, TaskConfig(max_steps=5))
    task.reset(episode())
    with pytest.raises(ValueError, match="invalid action 7"):
        task.step(7)
    for _ in range(4):
        assert task.step(TURN_LEFT)[1] is False
    assert task.step(TURN_LEFT)[1] is True and task.record.end_reason == "max_steps"
    with pytest.raises(RuntimeError, match="episode is over"):
        task.step(TURN_LEFT)


def test_goal_distance_ignores_the_goal_cylinder(scene):
    task = MultiONTask(scene)
    task.reset(episode())
    assert task.goal_distance() == pytest.approx(2.0, abs=1e-6)


def test_wrap_angle_range():
    for a in np.linspace(-10, 10, 101):
        w = wrap_angle(a)
        assert -math.pi < w <= math.pi and math.isclose(math.cos(w), math.cos(a), abs_tol=1e-9)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
