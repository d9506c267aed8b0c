"""The reward's distance grid against the exact geodesics, on rooms small enough to check by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import box

from sgolam_cli.world.nav.distance_grid import FloorRaster
from sgolam_cli.world.nav.navigation import Disc, NavigationMap


def test_an_empty_room_gives_the_straight_line():
    nav = NavigationMap(box(0, 0, 6, 4))
    grid = FloorRaster(nav).distance_grid((1.0, 1.0))
    rng = np.random.default_rng(0)
    points = nav.sample_points(rng, 200)
    straight = np.hypot(points[:, 0] - 1.0, points[:, 1] - 1.0)
    assert np.abs(grid.at(points) - straight).max() < 0.02
    assert grid((1.0, 1.0)) == pytest.approx(0.0, abs=0.01)  # the tip of the cone, between nodes


def test_around_a_wall_it_errs_long_by_under_one_percent():
    nav = NavigationMap(box(0, 0, 10, 10).difference(box(4, 0, 6, 8)))
    target = (8.0, 2.0)
    grid, exact = FloorRaster(nav).distance_grid(target), nav.distance_field(target)
    points = np.array([(2.0, 2.0), (1.0, 6.0), (3.5, 0.5), (5.0, 9.5), (9.5, 9.5)])
    want = np.array([exact(p) for p in points])
    got = grid.at(points)
    assert np.all(got > want - 0.01) and np.all(got < want * 1.01)


def test_cylinders_are_obstacles_and_unreachable_is_inf():
    # A corridor closed by a cylinder: the far end cannot be reached, as for the exact query.
    nav = NavigationMap(box(0, 0, 10, 0.6))
    plug = (Disc(5.0, 0.3, 0.15),)
    grid = FloorRaster(nav).distance_grid((1.0, 0.3), plug)
    assert math.isinf(grid((9.0, 0.3))) and math.isinf(nav.geodesic((1.0, 0.3), (9.0, 0.3), plug))
    assert grid((3.0, 0.3)) == pytest.approx(2.0, abs=0.02)
    assert math.isnan(grid((5.0, 0.3)))  # inside the cylinder's disc: no node around it


def test_off_the_region_is_nan_for_the_exact_query():
    nav = NavigationMap(box(0, 0, 4, 4))
    grid = FloorRaster(nav).distance_grid((2.0, 2.0))
    assert math.isnan(grid((-3.0, 2.0))) and math.isnan(grid((2.0, 40.0)))
    assert not math.isnan(grid((0.1, 0.1)))  # on the region's corner: its one node inside


def test_a_target_off_the_region_is_out_of_reach_everywhere():
    nav = NavigationMap(box(0, 0, 4, 4).difference(box(1, 1, 3, 3)))
    grid = FloorRaster(nav).distance_grid((2.0, 2.0))
    assert math.isinf(grid((0.5, 0.5))) and math.isinf(nav.geodesic((0.5, 0.5), (2.0, 2.0)))
