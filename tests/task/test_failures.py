"""Why an episode failed: each reason on a hand-built episode in a hand-made house (scripted
actions through the real task and goal tracker, without rendering: what was in view is given as
stored), and the pure pieces (the precedence, the stuck and new-ground tests) on their own."""

from __future__ import annotations

import math

import pytest

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT
from sgolam_cli.eval.runner import run_episode
from sgolam_cli.task.failures import (STUCK_COLLISIONS, STUCK_WINDOW, failure_reason, is_stuck,
                                      reached_new_ground)
from sgolam_cli.task.multion import EpisodeRecord, MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import Episode, Goal, yaw_rotation
from tests.layouts import wide_two_rooms

GOAL = (4.0, 3.0)  # in the first room of the two-room house (0..5 x 0..4 m)
STEPS = 200


def episode(start: tuple[float, float], yaw: float = math.pi / 2) -> Episode:
    leg = math.dist(start, GOAL)  # nothing stands between them
    return Episode("e-0", "minival/two_rooms", (*start, 0.0), yaw_rotation(yaw), (Goal("cylinder_red", (*GOAL, 0.0)),),
                   (), (leg,), leg, 1)


class Script:
    """Plays a fixed list of actions, then turns left for ever."""

    def __init__(self, actions: list[int]):
        self.actions = actions

    def reset(self, task_info) -> None:
        self.step = 0

    def act(self, observations) -> int:
        self.step += 1
        return self.actions[self.step - 1] if self.step <= len(self.actions) else TURN_LEFT


def shuttle(forward: int = 8) -> list[int]:
    """Forward, about turn, back, about turn: over the same 2 m of floor again and again."""
    return ([MOVE_FORWARD] * forward + [TURN_LEFT] * 6) * 2


@pytest.fixture(scope="module")
def scene() -> LoadedScene:
    return LoadedScene("minival/two_rooms", wide_two_rooms())


def run(scene, start, actions, yaw=math.pi / 2, seen=None) -> EpisodeRecord:
    task = MultiONTask(scene, TaskConfig(max_steps=STEPS))
    return run_episode(task, Script(actions), episode(start, yaw), stored_seen=[seen])


def test_a_found_far_away_is_wrong_found_with_its_geodesic_distance(scene):
    record = run(scene, (1.0, 1.0), [FOUND])
    assert failure_reason(record) == "wrong_found"
    assert record.wrong_found_distance == pytest.approx(math.dist((1.0, 1.0), GOAL), abs=1e-6)


def test_within_reach_without_found_is_approached_no_found(scene):
    record = run(scene, (3.0, 1.0), shuttle() * 8)  # up to (3, 3), 1 m from the goal
    assert record.first_near_steps == [4]  # (3, 2): 1.41 m from the goal's centre
    assert failure_reason(record) == "approached_no_found"


def test_turning_on_the_spot_is_stuck(scene):
    record = run(scene, (1.0, 1.0), [])
    assert failure_reason(record) == "stuck"


def test_walking_into_a_wall_is_stuck_by_its_collisions(scene):
    record = run(scene, (1.0, 1.0), [MOVE_FORWARD] * STEPS, yaw=-math.pi / 2)  # the wall at y = 0
    assert record.collisions > STUCK_COLLISIONS
    assert failure_reason(record) == "stuck"


def test_seen_but_never_within_reach_is_seen_not_approached(scene):
    record = run(scene, (1.0, 1.0), shuttle() * 8, seen=10)
    assert record.first_seen_steps == [10] and record.first_near_steps == [None]
    assert failure_reason(record) == "seen_not_approached"


def test_going_over_old_ground_unseen_is_never_seen(scene):
    record = run(scene, (1.0, 1.0), shuttle() * 8)
    assert failure_reason(record) == "never_seen"


def test_reaching_new_ground_at_the_end_unseen_is_exploring(scene):
    # shuttle to step 168, face +x at (1, 1) and walk to (3, 1): new floor, 2.2 m from the goal
    actions = (shuttle() * 8)[:168] + [TURN_LEFT] * 9 + [MOVE_FORWARD] * 8
    record = run(scene, (1.0, 1.0), actions)
    assert record.trajectory[177][:2] == pytest.approx((1.0, 1.0)) and record.trajectory[185][:2] == pytest.approx(
        (3.0, 1.0))
    assert failure_reason(record) == "exploring"


def test_a_success_has_no_reason_and_an_error_is_one():
    record = EpisodeRecord.empty(episode((1.0, 1.0)))
    record.end_reason = "success"
    assert failure_reason(record) == ""
    record.end_reason = "error"
    assert failure_reason(record) == "error"
    record.end_reason = ""
    with pytest.raises(ValueError, match="has not ended"):
        failure_reason(record)


def test_precedence_near_before_stuck_before_seen():
    record = EpisodeRecord.empty(episode((1.0, 1.0)))
    record.end_reason, record.steps = "max_steps", STUCK_WINDOW
    record.trajectory = [(1.0, 1.0, 0.0)] * (STUCK_WINDOW + 2)  # not moving: stuck
    record.first_seen_steps = [3]
    assert failure_reason(record) == "stuck"
    record.first_near_steps = [5]
    assert failure_reason(record) == "approached_no_found"


def test_stuck_needs_a_whole_window_and_counts_collisions_in_it_only():
    still = [(0.0, 0.0)] * (STUCK_WINDOW + 1)
    assert is_stuck(still, [], STUCK_WINDOW)
    assert not is_stuck(still[:-1], [], STUCK_WINDOW - 1)  # a shorter episode is never stuck
    walk = [(0.1 * i, 0.0) for i in range(2 * STUCK_WINDOW + 1)]  # 10 m in the window
    assert not is_stuck(walk, list(range(1, STUCK_WINDOW + 1)), 2 * STUCK_WINDOW)  # before the window
    in_window = list(range(2 * STUCK_WINDOW - STUCK_COLLISIONS + 1, 2 * STUCK_WINDOW + 1))
    assert is_stuck(walk, in_window, 2 * STUCK_WINDOW)
    assert not is_stuck(walk, in_window[1:], 2 * STUCK_WINDOW)


def test_new_ground_is_a_square_first_entered_in_the_last_window():
    back_and_forth = [(0.1 * (i % 20), 0.0) for i in range(3 * STUCK_WINDOW)]
    assert not reached_new_ground(back_and_forth)
    assert reached_new_ground([*back_and_forth, (5.0, 5.0)])
