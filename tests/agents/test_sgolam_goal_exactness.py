"""The goal localizer's fast paths give exactly the numbers of the plain computations they
replaced: the nearest colour within its radius (first colour among equals), the 8-connected
regions of at least delta pixels, a region's noisy mean, and the shape check's quantiles. Exact
means exact: each test sets a threshold at the plain computation's value, where the least
difference would flip the answer."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from sgolam_cli.agents.base import CATEGORY_RGB
from sgolam_cli.agents.sgolam.config import GoalConfig
from sgolam_cli.agents.sgolam.goals import ColourMatcher, colour_noise_moments, region_has_colour, shape_verdict


def plain_nearest(rgb: np.ndarray, colours: np.ndarray, epsilon: np.ndarray) -> np.ndarray:
    """Each pixel's nearest colour within epsilon [0, 1 RGB], the first of equals, else -1."""
    distance = ((rgb[:, :, None, :].astype(np.int64) - colours) ** 2).sum(axis=-1).astype(np.float64)
    distance[distance >= (epsilon * 255.0) ** 2] = np.inf
    nearest = np.argmin(distance, axis=-1)  # the first minimum
    return np.where(np.isfinite(distance.min(axis=-1)), nearest, -1)


def near_colours(rng: np.random.Generator, colours: np.ndarray, spread: int) -> np.ndarray:
    """A 64 x 64 image of pixels each within spread levels per channel of a random colour."""
    picked = colours[rng.integers(0, len(colours), (64, 64))]
    return np.clip(picked + rng.integers(-spread, spread + 1, picked.shape), 0, 255).astype(np.uint8)


@pytest.mark.parametrize("colours, epsilon, disjoint", [
    (np.array(CATEGORY_RGB), np.full(8, 0.1), True),  # the noisy track's case: corners, one box each
    (np.array(CATEGORY_RGB), np.linspace(0.05, 0.6, 8), False),  # boxes meet: the nearest decides
    # Two colours two levels apart and one twice: equal distances, the first colour wins.
    (np.array([(100, 100, 100), (102, 100, 100), (180, 40, 90), (180, 40, 90)]), np.full(4, 0.2), False),
])
def test_every_pixel_goes_to_its_nearest_colour_within_epsilon_the_first_of_equals(colours, epsilon, disjoint):
    rng = np.random.default_rng(3)
    matcher = ColourMatcher(colours, epsilon, 1)
    assert matcher._disjoint_boxes == disjoint  # both searches are covered
    for _ in range(5):
        rgb = near_colours(rng, colours, 40)
        expected = plain_nearest(rgb, colours, epsilon)
        found = matcher.detect(rgb)
        assert found.keys() == set(np.unique(expected[expected >= 0]))
        for k, (rows, cols) in found.items():
            assert np.array_equal(np.sort(rows * 64 + cols), np.flatnonzero(expected == k))


def test_regions_are_the_8_connected_components_of_at_least_delta_pixels():
    rng = np.random.default_rng(4)
    rgb = np.where(rng.random((96, 96, 1)) < 0.45, np.uint8(255), np.uint8(0)) * np.array([1, 0, 0], np.uint8)
    _, labels, stats, _ = cv2.connectedComponentsWithStats((rgb[:, :, 0] > 0).astype(np.uint8), connectivity=8)
    for delta in (1, 5, 30):
        expected = {tuple(np.flatnonzero(labels == k)) for k in range(1, len(stats))
                    if stats[k, cv2.CC_STAT_AREA] >= delta}
        regions = ColourMatcher(CATEGORY_RGB, 0.001, delta).detect_components(rgb).get(0, [])
        # Row-major pixels, one tuple per region: the same regions, pixel for pixel.
        assert {tuple(rows * 96 + cols) for rows, cols in regions} == expected
        assert len(regions) == len(expected)


def test_a_regions_mean_is_the_float_mean_of_its_pixels_to_the_bit():
    rng = np.random.default_rng(5)
    moments = colour_noise_moments((0, 0, 0), 0.1)
    for count in (7, 300, 5000):
        pixels = rng.integers(0, 40, (count, 3)).astype(np.uint8)
        # The plain test's own statistic as the threshold: the least rounding difference flips it.
        statistic = np.linalg.norm((pixels.mean(axis=0) - moments[:, 0]) / (moments[:, 1] / math.sqrt(count)))
        assert region_has_colour(pixels, moments, 0.0, statistic)
        assert not region_has_colour(pixels, moments, 0.0, np.nextafter(statistic, 0.0))


def test_the_quantile_shape_check_judges_on_numpys_quantiles_to_the_bit():
    rng = np.random.default_rng(6)
    q = 0.02
    for count in (40, 333, 2000):
        height, forward, left = rng.uniform(0.0, 1.0, count), rng.uniform(1.5, 2.0, count), rng.uniform(-0.2, 0.2, count)
        low = np.quantile(height, q)
        spread = math.hypot(*(np.diff(np.quantile(v, (q, 1 - q)))[0] for v in (forward, left)))

        def verdict(min_height: float, max_width: float) -> str:
            config = GoalConfig(min_height=min_height, max_height=1.0, shape_check=True, max_width=max_width,
                                min_width=0.0, min_top_height=0.0)
            return shape_verdict(config, height, forward, left, True, q)

        assert verdict(low, spread) == "goal"
        assert verdict(np.nextafter(low, 1.0), spread) == "veto"
        assert verdict(low, np.nextafter(spread, 0.0)) == "veto"
