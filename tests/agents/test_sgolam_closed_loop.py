"""The SGoLAM agent in a toy two-room world rendered by a ray caster: it must find both goals."""

from __future__ import annotations

import dataclasses
import math

import pytest
from sgolam_toyworld import ToyEpisode, ToyWorld

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TaskInfo
from sgolam_cli.agents.sgolam import SGoLAMAgent, load_config
from sgolam_cli.agents.sgolam.mapping import OCCUPIED

RED, BLUE, CYAN, MAGENTA = 0, 2, 3, 4  # our ids; MultiON's of cyan and magenta are 7 and 5


def two_rooms() -> ToyWorld:
    """6 x 5 m: a wall at x = 3 with a 1 m door; red in the far room, blue in the start room."""
    world = ToyWorld.room(6, 5)
    world.wall(3.0, 0, 3.1, 5)
    world.opening(3.0, 2.0, 3.1, 3.0)
    world.wall(4.2, 3.4, 5.0, 4.2, height=0.75)  # a table in the far room
    world.cylinder(RED, 5.0, 1.0)
    world.cylinder(BLUE, 1.0, 4.0)
    return world


class Watched:
    """Wraps the agent and notes, at each FOUND, which goals it had localized."""

    def __init__(self, agent: SGoLAMAgent):
        self.agent, self.localized_at_found = agent, []

    def reset(self, task: TaskInfo) -> None:
        self.agent.reset(task)

    def act(self, observations: dict) -> int:
        action = self.agent.act(observations)
        if action == FOUND:
            self.localized_at_found.append({c for c in (RED, BLUE) if self.agent.goals.goal_map.localized(c)})
        return action


def variant(**sections) -> object:
    """The paper's configuration for the toy world, whose goals are the exact primaries (not
    Habitat's shaded pixels that the paper's prototypes describe)."""
    sections = {"goals": {}, **sections}
    sections["goals"] = {"colour_prototypes": (), **sections["goals"]}
    config = load_config("paper")
    return dataclasses.replace(config, **{name: dataclasses.replace(getattr(config, name), **values)
                                          for name, values in sections.items()})


@pytest.mark.parametrize("config", [
    variant(),
    variant(planner={"planner": "astar"}),
    variant(mapping={"occupancy_update": "logodds", "row_stride": 2}, policy={"frontier_rule": "nearest"}),
    variant(policy={"frontier_rule": "utility"}, planner={"downsample": 1}),
    variant(policy={"line_of_sight_waypoint": True}),
], ids=["paper", "astar", "logodds-nearest", "utility-fine-grid", "line-of-sight"])
def test_agent_finds_both_goals_in_order(config):
    task = TaskInfo(goals=(RED, BLUE), image_size=(128, 128), max_steps=400, seed=5)
    watched = Watched(SGoLAMAgent(config))
    episode = ToyEpisode(two_rooms(), task, start=(1.5, 1.0, math.pi)).run(watched)
    assert not episode.wrong_found
    assert episode.found == 2, f"found {episode.found} in {episode.steps} steps"
    for _, distance in episode.found_at:
        assert distance <= 1.0  # FOUND at 0.7 m from the estimate, the estimate within ~0.3 m
    # Blue was seen during the start-up sweep and cached, so the second leg needs no search.
    assert BLUE in watched.localized_at_found[0]
    first_found, second_found = episode.found_at[0][0], episode.found_at[1][0]
    assert second_found - first_found < 60
    assert episode.path_length < 20.0


def test_agent_seeks_the_colour_multions_id_names():
    """Cyan and magenta, whose MultiON ids (7, 5) are other colours' ids of ours (white, yellow)."""
    world = ToyWorld.room(6, 5)
    world.wall(3.0, 0, 3.1, 5)
    world.opening(3.0, 2.0, 3.1, 3.0)
    world.cylinder(CYAN, 5.0, 1.0)
    world.cylinder(MAGENTA, 1.0, 4.0)
    task = TaskInfo(goals=(CYAN, MAGENTA), image_size=(128, 128), max_steps=400, seed=5)
    episode = ToyEpisode(world, task, start=(1.5, 1.0, math.pi)).run(SGoLAMAgent(variant()))
    assert not episode.wrong_found and episode.found == 2, f"found {episode.found} in {episode.steps} steps"


def test_agent_reaches_a_goal_hidden_behind_the_wall():
    world = ToyWorld.room(6, 5)
    world.wall(3.0, 0, 3.1, 5)
    world.opening(3.0, 4.0, 3.1, 4.9)  # a door in the far corner
    world.cylinder(RED, 4.5, 0.8)
    task = TaskInfo(goals=(RED,), image_size=(96, 96), max_steps=400, seed=1)
    episode = ToyEpisode(world, task, start=(1.0, 0.8, 0.0)).run(SGoLAMAgent(variant(goals={"min_component": 20})))
    assert episode.found == 1 and not episode.wrong_found
    assert episode.path_length >= 6.0  # it went around, through the door


def test_without_caching_the_second_goal_is_searched_anew():
    task = TaskInfo(goals=(RED, BLUE), image_size=(128, 128), max_steps=400, seed=5)
    watched = Watched(SGoLAMAgent(variant(goals={"cache_all_colours": False})))
    episode = ToyEpisode(two_rooms(), task, start=(1.5, 1.0, math.pi)).run(watched)
    assert episode.found == 2 and not episode.wrong_found
    assert watched.localized_at_found[0] == {RED}  # blue was seen early but not kept


def test_the_default_agent_finds_both_goals_in_order():
    task = TaskInfo(goals=(RED, BLUE), image_size=(128, 128), max_steps=400, seed=5)
    watched = Watched(SGoLAMAgent(load_config("default")))  # the toy world's exact primaries match too
    episode = ToyEpisode(two_rooms(), task, start=(1.5, 1.0, math.pi)).run(watched)
    assert not episode.wrong_found
    assert episode.found == 2, f"found {episode.found} in {episode.steps} steps"
    for _, distance in episode.found_at:
        assert distance <= 1.5  # FOUND at 1.3 m from the estimate, with the goal in sight
    assert BLUE in watched.localized_at_found[0]
    assert episode.path_length < 15.0


def cluttered_door_room(height: float) -> ToyWorld:
    """6 x 5 m split at x = 3 by a wall with two doors: the near one (y 0.4-1.6) is shut to the
    body (0.1 m radius) by a low block of the given height [m] across it, leaving 5 cm gaps at
    its jambs; the far door (y 3.5-4.5) is open. Red stands beyond, level with the near door."""
    world = ToyWorld.room(6, 5)
    world.wall(3.0, 0, 3.1, 5)
    world.opening(3.0, 0.4, 3.1, 1.6)
    world.opening(3.0, 3.5, 3.1, 4.5)
    world.wall(2.9, 0.45, 3.2, 1.55, height=height)
    world.cylinder(RED, 5.0, 1.0)
    return world


@pytest.mark.parametrize("height", [0.2, 0.06], ids=["toy", "sill"])
def test_the_default_agent_gets_past_clutter_lower_than_the_entrys_band(height):
    """A toy 0.2 m tall, under the entry's 0.28 m band, is mapped (the band starts at 0.12 m); a
    sill of 6 cm, under the floor band (0.1 m), which no depth frame tells from the floor, is
    mapped where it stopped the body. Either way the agent goes round by the far door instead
    of driving into the near one for the rest of the episode."""
    task = TaskInfo(goals=(RED,), image_size=(128, 128), max_steps=500, seed=3)
    episode = ToyEpisode(cluttered_door_room(height), task, start=(1.0, 1.0, 0.0)).run(SGoLAMAgent(load_config("default")))
    assert not episode.wrong_found
    assert episode.found == 1, f"found {episode.found} in {episode.steps} steps"


def test_a_single_graze_marks_nothing_and_a_repeated_bump_marks_the_cell_ahead():
    """A door jamb grazed once must not close the door on the map; a bump that repeats where it
    happened is an obstacle the map misses, marked just ahead of the body."""
    task = TaskInfo(goals=(RED,), image_size=(64, 64), max_steps=50, seed=0)
    episode = ToyEpisode(ToyWorld.room(6, 5), task, start=(3.0, 2.5, 0.0))
    agent = SGoLAMAgent(load_config("default"))
    agent.reset(task)
    observations = episode.observe()
    ahead = task.agent_radius + agent.occupancy.frame.cell_size / 2
    cell = tuple(int(v) for v in agent.occupancy.frame.to_index(ahead, 0.0))  # the start's frame
    marked = []
    for _ in range(3):
        agent.act(observations)
        agent.applied(MOVE_FORWARD)  # the body did not move: the next step reads a collision
        observations = {**observations, "collided": True}
        marked.append(agent.occupancy.states()[cell] == OCCUPIED)
    agent.act(observations)
    marked.append(agent.occupancy.states()[cell] == OCCUPIED)
    assert marked == [False, False, True, True]
