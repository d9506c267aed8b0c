"""Goal localization under the noisy track's sensor noise: the median-filtered colour match with
the per-region noisy-mean test (RGB noise) and the depth-outlier trimming and quantile shape
check (depth noise), each switched on only by the noise TaskInfo reports."""

from __future__ import annotations

import numpy as np
import pytest

from sgolam_cli.agents.base import CATEGORY_RGB
from sgolam_cli.agents.sgolam.config import GoalConfig
from sgolam_cli.agents.sgolam.goals import (GoalLocalizer, colour_noise_moments, depth_inliers, noisy_channel_moments,
                                            noisy_match_radius, region_has_colour, shape_verdict)
from sgolam_cli.agents.sgolam.camera import Pose
from sgolam_cli.task.noise_depth import RedwoodDepthNoise
from sgolam_cli.task.noise_rgb import GaussianRGBNoise
from sgolam_cli.task.tracks import get_track
from tests.agents.test_sgolam_goals import CAMERA, FRAME, scene

NOISE = get_track("multion2021-noisy").rules.noise
RED, BLACK, WHITE = 0, 6, 7
GOAL_ROWS = (118, 78)  # rows 118-196 at 2 m: 1.0 m tall, standing on the floor


def shaped(rgb_noise: float = 0.0, depth_noise: float = 0.0) -> GoalLocalizer:
    config = GoalConfig(min_height=0.0, max_height=1.1, shape_check=True, max_width=0.45, min_width=0.1,
                        min_top_height=0.9, estimate="cluster")
    return GoalLocalizer(config, CAMERA, FRAME, CATEGORY_RGB, rgb_noise, depth_noise)


def noisy_rgb(rgb: np.ndarray, seed: int = 0) -> np.ndarray:
    return GaussianRGBNoise(NOISE.rgb_intensity).apply(rgb, np.random.default_rng(seed))


def test_under_rgb_noise_goals_are_found_and_near_goal_surfaces_are_not():
    # A red and a black goal at 2 m; a near-black shadow (6 levels) and a near-white lamp-lit
    # patch (248) of a goal's shape and size; the track's noise on all of it.
    row, height = GOAL_ROWS
    rgb, depth = scene([(row, 30, height, 20, 2.0, (255, 0, 0)), (row, 200, height, 20, 2.0, (0, 0, 0)),
                        (row, 110, height, 20, 2.0, (6, 6, 6)), (row, 150, height, 20, 2.0, (248, 248, 248))])
    noisy = noisy_rgb(rgb)
    goals = shaped(rgb_noise=NOISE.rgb_intensity)
    goals.observe(noisy, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    left_of = {col: -CAMERA.right_per_depth[col] * 2.0 for col in (40, 210)}  # the goals' middle columns
    assert goals.goal_map.estimate(RED) == pytest.approx((2.0, left_of[40]), abs=0.1)
    assert goals.goal_map.estimate(BLACK) == pytest.approx((2.0, left_of[210]), abs=0.1)  # not the shadow
    assert not goals.goal_map.localized(WHITE)
    assert set(np.flatnonzero(goals.goal_map.grid.any(axis=(0, 1)))) == {RED, BLACK}
    # The exact match the noiseless track uses finds nothing in the noisy image.
    exact = shaped()
    exact.observe(noisy, depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
    assert not exact.goal_map.grid.any()


def test_a_region_has_a_colour_when_its_noisy_mean_is_the_colours():
    rng = np.random.default_rng(1)
    noise = GaussianRGBNoise(NOISE.rgb_intensity)
    black = noise.apply(np.zeros((1, 400, 3), np.uint8), rng).reshape(-1, 3)
    shadow = noise.apply(np.full((1, 400, 3), 6, np.uint8), rng).reshape(-1, 3)
    moments = colour_noise_moments((0, 0, 0), NOISE.rgb_intensity)
    assert region_has_colour(black, moments, 0.001, 4.0)
    assert not region_has_colour(shadow, moments, 0.001, 4.0)
    assert region_has_colour(shadow, moments, 0.1, 4.0)  # a wide epsilon still admits it
    mean, sd = noisy_channel_moments(0, NOISE.rgb_intensity)
    assert mean == pytest.approx(black.mean(), abs=3 * sd / np.sqrt(black.size))


def test_the_filtered_match_radius_is_sigmas_times_the_medians_sigma_or_epsilon():
    # A 5 x 5 median of N(0, 0.1): sigma sqrt(pi / 2) 0.1 / 5 = 0.0251; 4 of them 0.100.
    assert float(noisy_match_radius(0.001, 0.1, 5, 4.0)) == pytest.approx(0.1003, abs=1e-4)
    assert list(noisy_match_radius([0.001, 0.5], 0.1, 5, 4.0)) == pytest.approx([0.1003, 0.5], abs=1e-4)


def goal_points(rng: np.random.Generator, count: int = 500) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Heights, forward and left of a cylinder's front surface 2 m ahead."""
    height = rng.uniform(0.0, 1.0, count)
    left = rng.uniform(-0.15, 0.15, count)
    forward = 2.0 - np.sqrt(0.15 ** 2 - left ** 2) + 0.15
    return height, forward, left


def test_the_quantile_shape_check_keeps_a_goal_with_a_few_noisy_points():
    config = GoalConfig(min_height=0.0, max_height=1.1, shape_check=True, max_width=0.45, min_width=0.1,
                        min_top_height=0.9)
    height, forward, left = goal_points(np.random.default_rng(2))
    assert shape_verdict(config, height, forward, left, True) == "goal"
    height[:5] = -0.03  # 1 %: bottom pixels read just below the floor
    forward[5:8] = 2.6  # and edge pixels the wall behind
    assert shape_verdict(config, height, forward, left, True) == "veto"  # the extremes veto it for good
    assert shape_verdict(config, height, forward, left, True, quantile=0.02) == "goal"
    lamp = height + 1.0  # all of it above the band: still no goal
    assert shape_verdict(config, lamp, forward, left, True, quantile=0.02) == "veto"
    appliance = height * 1.12  # a dark appliance, 1 % of it above the band's 1.1 m top: the top is not relaxed
    assert np.mean(appliance > 1.1) < 0.02
    assert shape_verdict(config, appliance, forward, left, True, quantile=0.02) == "veto"
    sofa = left * 5  # 1.5 m wide
    assert shape_verdict(config, height, forward, sofa, True, quantile=0.02) == "veto"


def test_depth_inliers_drop_depths_far_from_the_median():
    z = np.array([2.0, 2.05, 2.1, 1.95, 6.0, 0.9])
    assert list(depth_inliers(z, 0.5)) == [True, True, True, True, False, False]


def test_under_depth_noise_a_goal_in_front_of_a_wall_is_mapped_and_not_vetoed():
    row, height = GOAL_ROWS
    rgb, depth = scene([(row, 117, height, 21, 2.0, (255, 0, 0))])
    depth[depth == 8.0] = 6.0
    vetoed = 0
    for seed in range(5):
        noisy_depth = RedwoodDepthNoise(NOISE.depth_multiplier).apply(depth, CAMERA.max_depth,
                                                                       np.random.default_rng(seed))
        goals = shaped(depth_noise=NOISE.depth_multiplier)
        goals.observe(rgb, noisy_depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
        assert goals.goal_map.estimate(RED) == pytest.approx((2.0, 0.0), abs=0.1)
        plain = shaped()  # the noiseless rules on the same noisy depth
        plain.observe(rgb, noisy_depth, Pose(0.0, 0.0, 0.0), current_goal=RED)
        vetoed += not plain.goal_map.localized(RED)
    assert vetoed == 5  # edge pixels that read the wall 4 m behind veto the goal every time
