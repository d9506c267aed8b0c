"""Matterport3D's per-floor figures and the floor draws of the matterport_scale switch."""

from __future__ import annotations

import numpy as np
import pytest

from sgolam_cli.world.houses.matterport_scale import (NAVIGABLE_PER_FLOOR, NAVIGABLE_PER_ROOM, NAVIGABLE_RANGE,
                                               ROOMS_PER_FLOOR, ROOMS_RANGE, draw_floor)


def test_per_floor_figures_follow_from_the_published_ones():
    assert NAVIGABLE_PER_FLOOR == pytest.approx(134.2, abs=0.1)
    assert ROOMS_PER_FLOOR == pytest.approx(9.07, abs=0.01)
    assert NAVIGABLE_PER_ROOM == pytest.approx(14.79, abs=0.01)


def test_draws_match_the_figures_and_stay_in_range():
    rng = np.random.default_rng(0)
    floors = [draw_floor(rng) for _ in range(4000)]
    areas = np.array([f.navigable_area for f in floors])
    rooms = np.array([f.rooms for f in floors])
    assert NAVIGABLE_RANGE[0] <= areas.min() and areas.max() <= NAVIGABLE_RANGE[1]
    assert ROOMS_RANGE[0] <= rooms.min() and rooms.max() <= ROOMS_RANGE[1]
    assert areas.mean() == pytest.approx(NAVIGABLE_PER_FLOOR, rel=0.03)
    assert rooms.mean() == pytest.approx(ROOMS_PER_FLOOR, rel=0.05)
    assert np.median(areas) < areas.mean()  # right-skewed, as homes' sizes are


def test_small_houses_cap_the_area_and_seeds_repeat():
    rng = np.random.default_rng(1)
    assert all(50.0 <= draw_floor(rng, max_navigable=70.0).navigable_area <= 70.0 for _ in range(200))
    assert draw_floor(rng, max_navigable=20.0).navigable_area == 50.0  # never below the range
    assert draw_floor(np.random.default_rng(7)) == draw_floor(np.random.default_rng(7))
