"""Goal localization: colour thresholds, the delta component filter, the M x M x 8 goal map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sgolam_cli.agents.base import CATEGORY_RGB, TaskInfo
from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import GoalConfig
from sgolam_cli.agents.sgolam.goals import ColourMatcher, GoalLocalizer, GoalMap
from sgolam_cli.agents.sgolam.mapping import MapFrame

CAMERA = PinholeCamera.from_task(TaskInfo(goals=(0,)))
FRAME = MapFrame(0.1, 550)
RED, BLUE, BLACK = 0, 2, 6
WALL = (120, 118, 110)


def scene(blobs: list[tuple[int, int, int, int, int, tuple[int, int, int]]], distance: float = 2.0):
    """Returns (rgb, depth): a grey wall 8 m away and blobs (row, col, height, width, depth) of colours."""
    rgb = np.full((256, 256, 3), WALL, np.uint8)
    depth = np.full((256, 256), 8.0, np.float32)
    for row, col, height, width, z, colour in blobs:
        rgb[row:row + height, col:col + width] = colour
        depth[row:row + height, col:col + width] = z
    return rgb, depth


def localizer(**overrides) -> GoalLocalizer:
    return GoalLocalizer(GoalConfig(**overrides), CAMERA, FRAME, CATEGORY_RGB)


def test_a_red_blob_at_2m_ahead_lands_at_x_2():
    goals = localizer()
    rgb, depth = scene([(100, 118, 40, 20, 2.0, (255, 0, 0))])
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    cells = np.argwhere(goals.goal_map.grid[..., RED])
    assert set(cells[:, 1]) == {FRAME.origin + 20}  # x = 2.0 m
    assert np.abs(cells[:, 0] - FRAME.origin).max() <= 1  # |y| <= 10 cm: 20 px at 155 px/m * 2 m
    x, y = goals.goal_map.estimate(RED)
    assert x == pytest.approx(2.0) and y == pytest.approx(0.0, abs=0.05)
    assert not goals.goal_map.localized(BLUE)


def test_pose_moves_the_goal_into_the_start_frame():
    goals = localizer()
    rgb, depth = scene([(100, 118, 40, 20, 3.0, (255, 0, 0))])
    goals.observe(rgb, depth, Pose(1.0, -1.0, math.pi), current_goal=RED)
    x, y = goals.goal_map.estimate(RED)
    assert x == pytest.approx(-2.0) and y == pytest.approx(-1.0, abs=0.05)


def test_components_under_delta_are_dropped_even_if_their_sum_is_above():
    matcher = ColourMatcher(CATEGORY_RGB, epsilon=0.001, min_component=50)
    rgb, _ = scene([(10, 10, 7, 7, 2.0, (255, 0, 0)),    # 49 px: dropped
                    (50, 50, 6, 6, 2.0, (255, 0, 0)),    # 36 px: dropped (85 in all)
                    (100, 100, 8, 8, 2.0, (0, 0, 255))])  # 64 px: kept
    found = matcher.detect(rgb)
    assert set(found) == {BLUE}
    assert len(found[BLUE][0]) == 64


def test_diagonal_pixels_are_one_component():
    matcher = ColourMatcher(CATEGORY_RGB, epsilon=0.001, min_component=50)
    rgb = np.full((256, 256, 3), WALL, np.uint8)
    for i in range(60):  # a 1-pixel diagonal line: 8-connected, 60 px
        rgb[100 + i, 50 + i] = (0, 255, 0)
    assert len(matcher.detect(rgb)[1][0]) == 60


def test_epsilon_is_a_distance_on_unit_rgb():
    rgb, _ = scene([(100, 100, 10, 10, 2.0, (250, 0, 0))])  # 5 levels = 0.0196 from red
    assert ColourMatcher(CATEGORY_RGB, 0.001, 50).detect(rgb) == {}
    assert ColourMatcher(CATEGORY_RGB, 0.019, 50).detect(rgb) == {}
    assert set(ColourMatcher(CATEGORY_RGB, 0.02, 50).detect(rgb)) == {RED}


def test_large_epsilon_picks_the_nearest_colour():
    rgb, _ = scene([(100, 100, 10, 10, 2.0, (200, 60, 60))])  # closer to red than to anything else
    found = ColourMatcher(CATEGORY_RGB, 0.5, 50).detect(rgb)
    assert set(found) == {RED}


def test_lit_walls_never_match_but_black_and_white_do():
    rgb, _ = scene([(0, 0, 20, 20, 2.0, (0, 0, 0)), (50, 50, 20, 20, 2.0, (255, 255, 255)),
                    (100, 100, 20, 20, 2.0, (254, 254, 254)), (150, 150, 20, 20, 2.0, (1, 0, 0))])
    assert set(ColourMatcher(CATEGORY_RGB, 0.001, 50).detect(rgb)) == {BLACK, 7}


def test_every_colour_is_cached_or_only_the_current_goal():
    rgb, depth = scene([(100, 40, 40, 20, 2.0, (255, 0, 0)), (100, 180, 40, 20, 3.0, (0, 0, 255))])
    cached = localizer(cache_all_colours=True)
    cached.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert cached.goal_map.localized(RED) and cached.goal_map.localized(BLUE)
    only = localizer(cache_all_colours=False)
    only.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert only.goal_map.localized(RED) and not only.goal_map.localized(BLUE)


def test_pixels_without_depth_are_not_mapped():
    goals = localizer()
    rgb, depth = scene([(100, 118, 40, 20, CAMERA.max_depth, (255, 0, 0))])  # a red blob past 10 m
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert not goals.goal_map.localized(RED)


def test_estimate_is_the_mean_of_distinct_cells():
    goal_map = GoalMap(FRAME, 8)
    goal_map.add(RED, np.array([1.0, 1.0, 1.0, 3.0]), np.array([0.0, 0.0, 0.0, 2.0]))
    x, y = goal_map.estimate(RED)
    assert (x, y) == (pytest.approx(2.0), pytest.approx(1.0))  # two cells, not weighted by hits
    assert goal_map.grid.shape == (550, 550, 8)
    assert goal_map.estimate(BLUE) is None
