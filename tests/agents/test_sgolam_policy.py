"""Policy decisions: steering, waypoints, collisions, and the agent in hand-made situations."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, Agent, TaskInfo
from sgolam_cli.agents.sgolam import SGoLAMAgent, load_config
from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.policy import (choose_waypoint, collided, found_distance, heading_number,
                                             recovery_actions, steer, steer_around, visible_prefix)

TASK = TaskInfo(goals=(0, 2), seed=3)
CAMERA = PinholeCamera.from_task(TASK)
TOLERANCE = math.radians(20)


def observation(blob_bearing_deg: float | None = None, blob_distance: float = 3.0, x: float = 0.0,
                y: float = 0.0, yaw: float = 0.0, collided_flag: bool = False) -> dict:
    """Returns observations of a floor and a wall 8 m ahead, with a red cylinder-sized blob."""
    up = CAMERA.up_per_depth[:, None] * np.ones((1, CAMERA.width))
    with np.errstate(divide="ignore"):
        depth = np.minimum(np.where(up < 0, CAMERA.camera_height / -up, np.inf), 8.0)
    rgb = np.full((256, 256, 3), (150, 140, 130), np.uint8)
    if blob_bearing_deg is not None:
        column = int(round(128 - CAMERA.focal * math.tan(math.radians(blob_bearing_deg))))
        half_width = max(int(0.15 * CAMERA.focal / blob_distance), 3)
        top = int(128 - (1.0 - CAMERA.camera_height) * CAMERA.focal / blob_distance)
        bottom = int(128 + CAMERA.camera_height * CAMERA.focal / blob_distance)
        cols = slice(max(column - half_width, 0), column + half_width)
        rows = slice(max(top, 0), min(bottom, 256))
        rgb[rows, cols] = (255, 0, 0)
        depth[rows, cols] = blob_distance
    return {"rgb": rgb, "depth": depth.astype(np.float32), "gps": np.array([x, y], np.float32),
            "compass": yaw, "multiobjectgoal": 0, "collided": collided_flag}  # red


def agent_without_sweep(**policy) -> SGoLAMAgent:
    config = load_config("paper")
    policy = {"startup_turns": 0, "startup_halt": False, **policy}
    agent = SGoLAMAgent(dataclasses.replace(config, policy=dataclasses.replace(config.policy, **policy)))
    agent.reset(TASK)
    return agent


@pytest.mark.parametrize("bearing_deg, action", [(0, MOVE_FORWARD), (19, MOVE_FORWARD), (-19, MOVE_FORWARD),
                                                 (21, TURN_LEFT), (135, TURN_LEFT), (-21, TURN_RIGHT),
                                                 (-170, TURN_RIGHT)])
def test_steer_turns_toward_the_waypoint_outside_the_tolerance(bearing_deg, action):
    pose = Pose(1.0, 1.0, math.pi / 2)  # facing +y
    heading = math.pi / 2 + math.radians(bearing_deg)
    assert steer(pose, (1.0 + math.cos(heading), 1.0 + math.sin(heading)), TOLERANCE) == action


def test_waypoint_is_the_first_path_point_past_the_lookahead():
    pose = Pose(0.0, 0.0, 0.0)
    path = [(0.1, 0.0), (0.2, 0.0), (0.35, 0.0), (0.5, 0.0)]
    assert choose_waypoint(pose, path, 0.3) == ((0.35, 0.0), False)
    assert choose_waypoint(pose, path[:2], 0.3) == ((0.2, 0.0), True)
    assert choose_waypoint(pose, [], 0.3) == (None, True)


def test_visible_prefix_stops_at_the_first_cell_behind_an_obstacle():
    blocked = np.zeros((10, 10), bool)
    blocked[3:7, 5] = True  # a wall segment across row 5
    path = [(5, 3), (5, 4), (6, 5)]  # the third cell is behind the wall from (5, 2)
    assert visible_prefix((5.0, 2.0), path, blocked) == 2
    assert visible_prefix((1.0, 2.0), [(1, 3), (1, 6), (2, 8)], blocked) == 3  # above the wall
    assert visible_prefix((8.0, 2.0), [(7, 8)], blocked) == 1  # passes below its end
    assert visible_prefix((5.0, 2.0), [], blocked) == 0


def test_collisions_are_short_forward_moves_or_reported():
    before = Pose(0.0, 0.0, 0.0)
    assert collided(MOVE_FORWARD, before, Pose(0.02, 0.0, 0.0), False, 0.03)
    assert not collided(MOVE_FORWARD, before, Pose(0.25, 0.0, 0.0), False, 0.03)
    assert collided(MOVE_FORWARD, before, Pose(0.25, 0.0, 0.0), True, 0.03)
    assert not collided(TURN_LEFT, before, before, False, 0.03)
    assert not collided(None, None, before, False, 0.03)
    assert recovery_actions(TURN_RIGHT, 1, 1) == [TURN_RIGHT, MOVE_FORWARD]
    with pytest.raises(ValueError, match="side must be"):
        recovery_actions(FOUND, 1, 1)


def test_agent_follows_the_protocol():
    assert isinstance(SGoLAMAgent("paper"), Agent)
    with pytest.raises(RuntimeError, match="reset"):
        SGoLAMAgent("paper").act(observation())


def test_found_when_the_goal_estimate_is_within_the_threshold():
    agent = SGoLAMAgent("paper")
    agent.reset(TASK)
    assert agent.act(observation(blob_bearing_deg=0, blob_distance=0.6)) == FOUND


@pytest.mark.parametrize("success_distance, success_to, expected", [
    (1.5, "centre", 1.3),  # multion2021: the config's 1.3 m, as before tracks
    (1.0, "centre", 0.8),  # multion2022: 0.2 m inside its 1.0 m
    (1.0, "view_points", 1.05),  # multion2023-cylinders: 1.0 m from a ring 0.15 + 0.1 m round the centre
])
def test_the_found_distance_keeps_its_margin_inside_the_tracks_success_distance(success_distance, success_to,
                                                                                  expected):
    task = TaskInfo(goals=(0,), success_distance=success_distance, success_to=success_to)
    assert found_distance(1.3, 0.2, task) == pytest.approx(expected)
    assert found_distance(0.7, 0.2, task) == 0.7  # the paper's 0.7 m is inside all of them


def test_on_a_1m_track_the_agent_calls_found_only_within_0_8m():
    blob = observation(blob_bearing_deg=0, blob_distance=1.1)
    agents = {}
    for distance in (1.5, 1.0):
        agent = SGoLAMAgent(load_config("default"))
        agent.reset(dataclasses.replace(TASK, success_distance=distance))
        agents[distance] = agent.act(blob)
    assert agents == {1.5: FOUND, 1.0: TURN_LEFT}  # (the start-up sweep)


def test_no_found_for_a_goal_too_far_or_another_colour():
    agent = SGoLAMAgent("paper")
    agent.reset(TASK)
    assert agent.act(observation(blob_bearing_deg=0, blob_distance=2.0)) == TURN_LEFT  # the start-up sweep
    blue = observation(blob_bearing_deg=0, blob_distance=0.6)
    blue["rgb"][blue["rgb"][..., 0] == 255] = SGoLAMAgent("paper").prototypes()[2]  # Habitat's blue, (0, 1, 135)
    fresh = SGoLAMAgent("paper")
    fresh.reset(TASK)
    assert fresh.act(blue) != FOUND  # blue is goal 2, not the current one
    assert fresh.goals.goal_map.localized(2)  # but it is cached


def test_start_up_sweep_turns_left_twelve_times():
    agent = variant("paper", policy={"startup_side": "left", "startup_halt": False})
    actions = [agent.act(observation(yaw=math.radians(30) * step)) for step in range(13)]
    assert actions[:12] == [TURN_LEFT] * 12
    # Then it explores. (Which way is a tie: with no wall in view, the seen disc's rim is one
    # frontier cluster all round.)
    assert agent.debug_state()["frontier"].any()


def test_the_papers_start_up_is_the_entrys_a_halt_then_twelve_right_turns():
    agent = SGoLAMAgent("paper")
    agent.reset(TASK)
    yaws = [0, 30, 0] + [-30 * k for k in range(1, 13)]
    actions = [agent.act(observation(yaw=math.radians(yaw))) for yaw in yaws]
    assert actions[:14] == [TURN_LEFT, TURN_RIGHT] + [TURN_RIGHT] * 12
    assert agent.debug_state()["frontier"].any()  # then it explores


@pytest.mark.parametrize("hover_steps, founds", [(3, [False] * 3 + [True] * 3), (0, [False] * 6)])
def test_hover_calls_found_on_every_step_past_hover_steps(hover_steps, founds):
    agent = agent_without_sweep(hover_steps=hover_steps)
    actions = [agent.act(observation()) for _ in range(6)]
    # Steps 1 to 3 as usual, then FOUND from step 4 on (the entry: total_steps > hover_steps).
    assert [action == FOUND for action in actions] == founds


@pytest.mark.parametrize("turn_after_found, expected", [(True, TURN_LEFT), (False, FOUND)])
def test_the_step_after_a_found_is_a_left_turn_with_turn_after_found(turn_after_found, expected):
    agent = agent_without_sweep(turn_after_found=turn_after_found)
    near = observation(blob_bearing_deg=0, blob_distance=0.6)
    assert agent.act(near) == FOUND
    assert agent.act(near) == expected  # (the goal is still in reach: only the rule turns)


@pytest.mark.parametrize("yaw, action", [(-2.0, TURN_LEFT), (2.0, TURN_RIGHT), (0.0, MOVE_FORWARD)])
def test_agent_turns_toward_a_localized_goal(yaw, action):
    agent = agent_without_sweep()
    assert agent.act(observation(blob_bearing_deg=0, blob_distance=3.0)) == MOVE_FORWARD
    assert agent.debug_state()["path"].shape[0] > 5  # it planned a path to the goal
    # One step later, facing away from the goal (now out of view), it turns back toward it.
    assert agent.act(observation(x=0.25, yaw=yaw)) == action


def test_collision_recovery_turns_to_the_episode_side_then_moves_forward():
    agent = agent_without_sweep(recovery_side="episode")
    assert agent.act(observation()) == MOVE_FORWARD  # exploring toward the frontier ahead
    side = agent.act(observation())  # the same gps: the step was blocked
    assert side in (TURN_LEFT, TURN_RIGHT)
    assert agent.act(observation(yaw=math.radians(30 if side == TURN_LEFT else -30))) == MOVE_FORWARD
    # Same seed, same side: the side is drawn once per episode from the seed.
    again = agent_without_sweep(recovery_side="episode")
    again.act(observation())
    assert again.act(observation()) == side


@pytest.mark.parametrize("recovery_side, draws", [("streak", [1, 1, 2]), ("episode", [0, 0, 0])])
def test_the_recovery_side_is_drawn_again_for_each_run_of_collisions(recovery_side, draws):
    agent = agent_without_sweep(recovery_side=recovery_side)
    drawn = []
    draw = agent._random_side
    agent._random_side = lambda: drawn.append(1) or draw()
    pose, counts = Pose(0.0, 0.0, 0.0), []
    side = agent._decide(pose, 0, bumped=True)  # a run of collisions begins
    counts.append(len(drawn))
    assert agent._decide(pose, 0, bumped=False) == MOVE_FORWARD  # the recovery's forward step...
    assert agent._decide(pose, 0, bumped=True) == side  # ...blocked too: the same run, the same side
    counts.append(len(drawn))
    assert agent._decide(pose, 0, bumped=False) == MOVE_FORWARD
    agent._decide(pose, 0, bumped=False)  # a normal step
    agent._decide(pose, 0, bumped=True)  # blocked after a normal step: a new run
    counts.append(len(drawn))
    assert counts == draws


def test_a_reported_collision_triggers_recovery_even_after_moving():
    agent = agent_without_sweep()
    assert agent.act(observation()) == MOVE_FORWARD
    assert agent.act(observation(x=0.25, collided_flag=True)) in (TURN_LEFT, TURN_RIGHT)


def test_debug_state_and_timings():
    agent = agent_without_sweep()
    agent.act(observation(blob_bearing_deg=10, blob_distance=3.0))
    state = agent.debug_state()
    assert state["occupancy"].shape == (550, 550) and state["occupancy"].dtype == np.uint8
    assert state["goal_map"].shape == (550, 550, 8) and state["goal_map"][..., 0].any()
    assert state["frontier"].shape == state["planning_cost"].shape == (275, 275)
    assert state["agent_cell"].tolist() == [275, 275]
    assert state["path"].ndim == 2 and state["target"].shape == (2,)
    timings = agent.timings()
    assert set(timings) == {"mapping", "goals", "costmap", "frontier", "planner", "policy", "total"}
    assert timings["total"]["median_ms"] > 0


@pytest.mark.parametrize("line_of_sight, expected", [(False, FOUND), (True, TURN_LEFT)])
def test_found_through_a_wall_only_without_the_line_of_sight_check(line_of_sight, expected):
    config = load_config("paper")
    agent = SGoLAMAgent(dataclasses.replace(
        config, policy=dataclasses.replace(config.policy, found_requires_line_of_sight=line_of_sight)))
    agent.reset(TASK)
    # Known from earlier steps: the red goal 0.6 m ahead, and a wall at x = 0.3 m between.
    agent.goals.goal_map.add(0, np.array([0.6]), np.array([0.0]))
    for y in np.arange(-0.5, 0.51, 0.1):
        agent.occupancy.mark_occupied(0.3, float(y))
    blind = {**observation(), "depth": np.zeros((256, 256), np.float32)}  # a frame that says nothing
    assert agent.act(blind) == expected


def variant(name: str = "paper", **sections) -> SGoLAMAgent:
    config = load_config(name)
    config = dataclasses.replace(config, **{section: dataclasses.replace(getattr(config, section), **values)
                                            for section, values in sections.items()})
    agent = SGoLAMAgent(config)
    agent.reset(TASK)
    return agent


@pytest.mark.parametrize("bearing_deg, blocked, action", [
    (0, set(), MOVE_FORWARD),
    (0, {0}, TURN_LEFT),         # straight ahead was blocked here: ties go left...
    (10, {0}, TURN_LEFT),        # ...and so does the side nearer the point
    (-10, {0}, TURN_RIGHT),
    (-10, {0, 11}, TURN_LEFT),   # right (heading 11) blocked too: left is next nearest
    (0, set(range(12)), TURN_LEFT),
])
def test_steer_around_never_drives_along_a_blocked_heading(bearing_deg, blocked, action):
    pose = Pose(0.0, 0.0, 0.0)
    point = (math.cos(math.radians(bearing_deg)), math.sin(math.radians(bearing_deg)))
    assert steer_around(pose, point, TOLERANCE, math.radians(30), blocked) == action
    assert heading_number(-math.radians(30), math.radians(30)) == 11


def test_collision_memory_turns_away_from_the_blocked_heading_and_forgets_it_after_moving():
    agent = variant("paper", policy={"startup_turns": 0, "startup_halt": False, "collision_memory": True, "recovery_turns": 0,
                                     "recovery_forwards": 0})
    assert agent.act(observation()) == MOVE_FORWARD
    turn = agent.act(observation())  # the same gps: blocked
    assert turn in (TURN_LEFT, TURN_RIGHT) and agent._blocked_headings == {0}
    agent.act(observation(x=0.25, yaw=math.radians(30 if turn == TURN_LEFT else -30)))
    assert agent._blocked_headings == set()  # it moved on: the heading may be tried again


def test_escape_leaves_a_pocket_along_the_longest_clear_run():
    agent = variant("paper", policy={"startup_turns": 0, "startup_halt": False})
    # Walls all around at 0.3 m, except a corridor along +y (left of the agent).
    for angle in np.radians(np.arange(0, 360, 3)):
        if not 60 <= math.degrees(angle) <= 120:
            agent.occupancy.mark_occupied(0.3 * math.cos(angle), 0.3 * math.sin(angle))
    radius = agent._task.agent_radius
    assert agent.occupancy.clear_run(0.0, 0.0, math.pi / 2, 2.0, radius) == pytest.approx(2.0)
    assert agent.occupancy.clear_run(0.0, 0.0, 0.0, 2.0, radius) < 0.25
    actions = [agent._escape(Pose(0.0, 0.0, 0.0))] + list(agent._queue)
    assert actions[:3] == [TURN_LEFT] * 3 and set(actions[3:]) == {MOVE_FORWARD}


def test_a_look_around_every_so_many_metres_while_searching():
    agent = variant("paper", policy={"startup_turns": 0, "startup_halt": False, "sweep_interval": 0.5})
    actions = []
    x = 0.0
    for _ in range(20):
        action = agent.act(observation(x=x))
        actions.append(action)
        x += 0.25 if action == MOVE_FORWARD else 0.0
    first = actions.index(TURN_LEFT)
    assert actions[:first] == [MOVE_FORWARD] * 2  # 0.5 m travelled...
    assert actions[first:first + 12] == [TURN_LEFT] * 12  # ...then a full turn in place


def test_goal_targets_are_the_cells_that_see_the_goal_within_found_distance():
    agent = variant("default", policy={"startup_turns": 0})
    agent.goals.goal_map.add(0, np.array([1.0]), np.array([0.0]))
    for y in np.arange(-1.0, 1.01, 0.05):  # a wall at x = 0.5 m from y = -1 to 1 m
        agent.occupancy.mark_occupied(0.5, float(y))
    agent.costmap.refresh(agent.occupancy, *agent.occupancy.take_dirty())
    representative, cells = agent._goal_targets((1.0, 0.0))
    xs, ys = agent.costmap.to_world(*np.array(cells).T)
    assert (np.hypot(xs - 1.0, ys) <= 1.3).all()
    assert (xs > 0.5).all()  # none behind the wall, though many there are within 1.3 m
    assert representative in cells


@pytest.mark.parametrize("max_range, distance, localized", [(4.95, 4.0, True), (4.95, 6.0, False), (0.0, 6.0, True)])
def test_goals_are_mapped_only_inside_the_entrys_window(max_range, distance, localized):
    config = load_config("paper")
    agent = SGoLAMAgent(dataclasses.replace(config, goals=dataclasses.replace(config.goals, max_range=max_range)))
    agent.reset(TASK)
    agent.act(observation(blob_bearing_deg=0, blob_distance=distance))
    assert agent.goals.goal_map.localized(0) == localized


@pytest.mark.parametrize("match_category_colours, localized", [(True, True), (False, False)])
def test_the_primaries_match_beside_the_prototypes_only_when_asked(match_category_colours, localized):
    config = load_config("default")
    agent = SGoLAMAgent(dataclasses.replace(config, goals=dataclasses.replace(
        config.goals, match_category_colours=match_category_colours, shape_check=False)))
    agent.reset(TASK)
    assert agent.prototypes()[0] == (255, 0, 0)
    blob = observation(blob_bearing_deg=0, blob_distance=3.0)
    blob["rgb"][blob["rgb"][..., 0] == 255] = (0, 255, 0)  # the clean world's exact green: not Habitat's (0, 48, 0)
    agent.act(blob)
    assert agent.goals.goal_map.localized(1) == localized
