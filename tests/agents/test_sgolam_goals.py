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


def test_each_colour_can_have_its_own_epsilon_and_delta():
    # The entry's rule for shaded goals: wide for magenta, strict for white, small red blobs kept.
    epsilon = [0.1, 0.1, 0.1, 0.5, 0.5, 0.1, 0.0001, 0.0001]
    delta = [10, 10, 10, 10, 10, 10, 50, 50]
    rgb, _ = scene([(0, 0, 4, 4, 2.0, (255, 0, 0)),            # 16 px of red: kept (delta 10)
                    (50, 50, 10, 10, 2.0, (180, 60, 180)),     # 0.34 from magenta: inside 0.5
                    (100, 100, 10, 10, 2.0, (60, 60, 180)),    # 0.33 from blue: outside 0.1
                    (150, 150, 5, 5, 2.0, (255, 255, 255))])   # 25 px of white: under its 50
    found = ColourMatcher(CATEGORY_RGB, epsilon, delta).detect(rgb)
    assert set(found) == {RED, 4}
    assert ColourMatcher(CATEGORY_RGB, 0.1, 10).detect(rgb).keys() == {RED, 7}
    with pytest.raises(ValueError, match="one value or 8"):
        ColourMatcher(CATEGORY_RGB, [0.1] * 7, 10)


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


def test_goal_points_outside_the_height_band_do_not_count():
    # The entry's band: 0.08 m to the 0.88 m camera. Rows 20-40 at 2 m are 1.8-2.1 m up (a lamp).
    goals = localizer()
    rgb, depth = scene([(20, 118, 20, 20, 2.0, (255, 0, 0))])
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert not goals.goal_map.localized(RED)
    rgb, depth = scene([(150, 118, 40, 20, 2.0, (255, 0, 0))])  # 0.1-0.6 m up
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert goals.goal_map.localized(RED)


def shaped(**overrides) -> GoalLocalizer:
    return localizer(**{"min_height": 0.0, "max_height": 1.1, "shape_check": True, "max_width": 0.45, **overrides})


def test_the_shape_check_vetoes_a_region_that_reaches_above_a_goal():
    # One region from 1.8 m down to the floor at 2 m (a window sill and the wall below): no goal,
    # and its cells stay vetoed when a goal-sized part of it is seen again later.
    goals = shaped()
    rgb, depth = scene([(30, 118, 200, 20, 2.0, (255, 0, 0))])
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert not goals.goal_map.localized(RED)
    rgb, depth = scene([(150, 118, 40, 20, 2.0, (255, 0, 0))])
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert not goals.goal_map.localized(RED)
    rgb, depth = scene([(150, 30, 40, 20, 2.0, (255, 0, 0))])  # elsewhere: a real goal
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert goals.goal_map.localized(RED)


def test_the_shape_check_vetoes_a_region_wider_than_a_goal():
    goals = shaped()
    rgb, depth = scene([(150, 80, 40, 100, 2.0, (0, 0, 255))])  # 100 px at 2 m: 1.3 m wide (a sofa)
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=BLUE)
    assert not goals.goal_map.localized(BLUE)
    rgb, depth = scene([(150, 118, 40, 20, 2.0, (0, 0, 255))])  # 20 px: 0.26 m, a cylinder's width
    assert localizer_maps(shaped(), rgb, depth, BLUE)
    assert not localizer_maps(shaped(max_width=0.2), rgb, depth, BLUE)


def localizer_maps(goals: GoalLocalizer, rgb: np.ndarray, depth: np.ndarray, category: int) -> bool:
    goals.observe(rgb, depth, Pose(0.0, 0.0, 0.0), current_goal=category)
    return goals.goal_map.localized(category)


def test_the_cluster_estimate_ignores_a_stray_cluster_that_pulls_the_mean_away():
    mean, cluster = GoalMap(FRAME, 8, "mean"), GoalMap(FRAME, 8, "cluster")
    goal = np.meshgrid(np.linspace(1.85, 2.15, 7), np.linspace(-0.15, 0.15, 7))
    stray = (np.array([6.0, 6.1]), np.array([4.0, 4.0]))
    for goal_map in (mean, cluster):
        goal_map.add(RED, goal[0].ravel(), goal[1].ravel())
        goal_map.add(RED, *stray)
    assert cluster.estimate(RED) == pytest.approx((2.0, 0.0), abs=0.05)
    assert mean.estimate(RED)[0] > 2.1  # the paper's mean is pulled towards the stray cells
    cluster.veto(RED, goal[0].ravel(), goal[1].ravel())
    assert cluster.estimate(RED) == pytest.approx((6.05, 4.0), abs=0.1)


def test_the_shape_check_leaves_out_legs_and_low_boxes_without_vetoing_them():
    # 4 px at 2 m is 5 cm across: a table leg. Rows 150-190 top out at 0.6 m: a cabinet, when
    # goals must reach 0.9 m. Neither is mapped, and neither vetoes the cells for later.
    leg = scene([(150, 118, 40, 4, 2.0, (255, 255, 255))])
    assert not localizer_maps(shaped(min_width=0.1), *leg, 7)
    assert localizer_maps(shaped(min_width=0.0), *leg, 7)
    low = scene([(150, 118, 40, 20, 2.0, (255, 255, 255))])
    goals = shaped(min_top_height=0.9)
    assert not localizer_maps(goals, *low, 7)
    goal = scene([(118, 118, 72, 20, 2.0, (255, 255, 255))])  # rows 118-190 at 2 m: 1.0 m down to 0.08 m
    assert localizer_maps(goals, *goal, 7)
    tall = scene([(80, 118, 110, 20, 2.0, (255, 255, 255))])  # rows 80-190: 1.5 m, above the goal's 1.1
    assert not localizer_maps(shaped(), *tall, 7)
