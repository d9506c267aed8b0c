"""The goal sensor: on the MultiON tracks MultiON's ``multiobjectgoal`` (the current goal in
MultiON's ids) and nothing of the list or our ids; the goal-list track hands those out too; an
agent reading a key the track does not give gets a line naming the key to read."""

from __future__ import annotations

import pickle

import pytest

from sgolam_cli.categories import CATEGORIES, COLOURS
from sgolam_cli.errors import MissingObservation
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.spec import FOUND, GOAL_LIST_KEYS, OBSERVATION_KEYS, TaskConfig, gym_observation
from sgolam_cli.task.tracks import TRACKS
from sgolam_cli.world.dataset.episodes import Episode, Goal, yaw_rotation
from tests.layouts import wide_two_rooms

MULTION_IDS = {"red": 0, "green": 1, "blue": 2, "yellow": 3, "white": 4, "magenta": 5, "black": 6, "cyan": 7}
LIST_RULES = TaskConfig(goal_sensor="goal_list")


@pytest.fixture(scope="module")
def scene() -> LoadedScene:
    return LoadedScene("minival/two_rooms", wide_two_rooms())


def episode_of(*colours: str) -> Episode:
    """Goals about 0.6 m around the start, so each FOUND in turn succeeds."""
    spots = ((1.6, 2.0), (1.0, 2.6), (1.6, 1.4))
    goals = tuple(Goal(f"cylinder_{c}", (*xy, 0.0)) for c, xy in zip(colours, spots))
    return Episode("e-0", "minival/two_rooms", (1.0, 2.0, 0.0), yaw_rotation(0.0), goals, (), (0.5,) * len(goals),
                   0.5, 1)


@pytest.mark.parametrize("colour", COLOURS)
def test_the_sensor_gives_multions_id_of_each_colour_and_nothing_more(scene, colour):
    task = MultiONTask(scene)
    obs = task.reset(episode_of(colour))
    assert obs["multiobjectgoal"] == MULTION_IDS[colour]
    assert set(obs) == set(OBSERVATION_KEYS)
    assert task.task_info().goals is None


def test_the_current_goal_follows_each_found(scene):
    task = MultiONTask(scene)
    obs = task.reset(episode_of("cyan", "magenta", "yellow"))
    seen = [obs["multiobjectgoal"]]
    for _ in range(2):
        obs, _ = task.step(FOUND)
        seen.append(obs["multiobjectgoal"])
    assert seen == [7, 5, 3]


@pytest.mark.parametrize("track", [t for t in TRACKS.values() if t.rules.goal_sensor != "goal_list"],
                         ids=lambda t: t.name)
def test_no_multion_track_hands_out_the_list_or_our_ids(scene, track):
    task = MultiONTask(scene, track.rules)
    obs = task.reset(episode_of("cyan", "white"))
    assert not set(GOAL_LIST_KEYS) & set(obs) and task.task_info().goals is None


@pytest.mark.parametrize("key", GOAL_LIST_KEYS)
def test_reading_the_old_keys_says_what_to_read(scene, key):
    obs = MultiONTask(scene).reset(episode_of("cyan"))
    with pytest.raises(KeyError) as raised:
        obs[key]
    line = str(raised.value)
    assert f"no {key!r}" in line and "multiobjectgoal" in line and "cyan 7" in line and "multion2021-goal-list" in line
    assert "\n" not in line
    error = pickle.loads(pickle.dumps(raised.value))  # as a worker sends it
    assert isinstance(error, MissingObservation) and str(error) == line
    with pytest.raises(KeyError):
        obs["colour"]  # any other key: a plain KeyError


def test_the_goal_list_track_hands_out_the_list_and_our_ids(scene):
    assert TRACKS["multion2021-goal-list"].rules == LIST_RULES
    assert "every goal in visiting order" in TRACKS["multion2021-goal-list"].note
    task = MultiONTask(scene, LIST_RULES)
    obs = task.reset(episode_of("cyan", "white"))
    cyan, white = CATEGORIES.index("cylinder_cyan"), CATEGORIES.index("cylinder_white")
    assert obs["multiobjectgoal"] == 7 and obs["objectgoal"] == cyan and obs["goals"] == (cyan, white)
    assert task.task_info().goals == (cyan, white)


def test_the_gym_observation_carries_the_sensor_of_the_track(scene):
    obs = MultiONTask(scene).reset(episode_of("magenta"))
    obs.update(rgb=[[[0, 0, 0]]], depth=[[0.0]])  # no rendering here
    gym = gym_observation(obs)
    assert gym["multiobjectgoal"] == 5 and "objectgoal" not in gym
    with pytest.raises(MissingObservation):
        gym["objectgoal"]
    listed = MultiONTask(scene, LIST_RULES).reset(episode_of("magenta"))
    listed.update(rgb=[[[0, 0, 0]]], depth=[[0.0]])
    assert gym_observation(listed)["objectgoal"] == CATEGORIES.index("cylinder_magenta")
