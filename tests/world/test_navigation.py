"""Geodesics against distances worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import box

from sgolam_cli.world.nav.navigation import Disc, NavigationMap

R = 0.1


def tangent(p, c, r):
    """Length of the tangent from point p to a circle (c, r)."""
    return math.sqrt(math.dist(p, c) ** 2 - r * r)


def test_straight_corridor_is_euclidean():
    nav = NavigationMap(box(0, 0, 10, 1))
    assert nav.geodesic((0.5, 0.5), (9.5, 0.5)) == pytest.approx(9.0, rel=1e-9)


def test_around_one_box():
    # A 2 m thick partition from the floor edge to y = 8: the path wraps its two top corners,
    # each rounded by the agent radius.
    nav = NavigationMap(box(0, 0, 10, 10).difference(box(4, 0, 6, 8)))
    a, b = (2.0, 2.0), (8.0, 2.0)
    c = (4.0, 8.0)
    t = tangent(a, c, R)
    # Turn from the tangent direction to horizontal around the corner circle.
    direction = math.atan2(c[1] - a[1], c[0] - a[0]) - math.asin(R / math.dist(a, c))
    exact = 2 * (t + R * direction) + 2.0
    assert nav.geodesic(a, b) == pytest.approx(exact, rel=5e-4)


def test_through_a_door(two_room_layout):
    nav = NavigationMap(two_room_layout.free_floor())
    # The door spans y 1.5..2.5 of the wall x 4.95..5.05. From a, low in the left room, to b, high
    # in the right one, the straight line hits the upper wall; the taut path wraps the upper
    # jamb's right corner c, rounded by the agent radius (c on the path's left).
    a, b, c = (2.5, 0.5), (6.0, 3.5), (5.05, 2.5)
    heading_in = math.atan2(c[1] - a[1], c[0] - a[0]) - math.asin(R / math.dist(a, c))
    heading_out = math.atan2(c[1] - b[1], c[0] - b[0]) + math.asin(R / math.dist(b, c)) + math.pi
    exact = tangent(a, c, R) + R * (heading_out - heading_in) + tangent(b, c, R)
    assert nav.geodesic(a, b) == pytest.approx(exact, rel=5e-4)
    assert nav.geodesic(a, b) > math.dist(a, b)


def test_disc_blocks_and_is_wrapped():
    nav = NavigationMap(box(0, 0, 10, 4))
    disc = Disc(5.0, 2.0, 0.15)
    rad = 0.15 + R
    a, b = (1.0, 2.0), (9.0, 2.0)
    t = tangent(a, (5, 2), rad)
    exact = 2 * t + rad * 2 * math.asin(rad / 4.0)
    assert nav.geodesic(a, b, (disc,)) == pytest.approx(exact, rel=1e-3)
    assert nav.geodesic(a, b) == pytest.approx(8.0)


def test_unreachable_is_infinite():
    nav = NavigationMap(box(0, 0, 10, 4).difference(box(4.9, 0, 5.1, 4)))
    assert nav.geodesic((1, 2), (9, 2)) == math.inf
    assert nav.geodesic((1, 2), (5.0, 2)) == math.inf  # inside the wall


def test_cylinders_closing_a_gap_make_it_unreachable():
    free = box(0, 0, 10, 4).difference(box(4.9, 0, 5.1, 3.4))  # a 0.6 m gap at the top
    nav = NavigationMap(free)
    assert math.isfinite(nav.geodesic((1, 2), (9, 2)))
    assert nav.geodesic((1, 2), (9, 2), (Disc(5.0, 3.7, 0.15),)) == math.inf


def test_path_is_collision_free_and_matches_length(two_room_layout):
    nav = NavigationMap(two_room_layout.free_floor())
    length, pts = nav.shortest_path((1, 1), (9, 3.5))
    assert length == pytest.approx(np.hypot(*np.diff(pts, axis=0).T).sum())
    free = two_room_layout.free_floor()
    for p, q in zip(pts, pts[1:]):
        for t in np.linspace(0, 1, 20):
            x = p + t * (q - p)
            assert free.exterior.distance(box(*x, *x)) >= R - 2e-3 or free.contains(box(*x, *x))


def test_goal_distance_field_agrees_with_point_queries(two_room_layout):
    nav = NavigationMap(two_room_layout.free_floor())
    discs = (Disc(3.0, 2.0, 0.15),)
    field = nav.distance_field((9.0, 2.0), discs)
    rng = np.random.default_rng(0)
    for p in nav.sample_points(rng, 20):
        assert field(p) == pytest.approx(nav.geodesic(p, (9.0, 2.0), discs), rel=1e-9, abs=1e-9)


def test_sampled_points_are_navigable(two_room_layout):
    nav = NavigationMap(two_room_layout.free_floor())
    pts = nav.sample_points(np.random.default_rng(1), 500)
    assert len(pts) == 500 and nav.is_navigable(pts).all()
    assert nav.area == pytest.approx(two_room_layout.free_floor().buffer(-R).area, rel=1e-3)


def test_segments_through_corners_are_blocked_and_grazing_ones_are_not():
    # With no inflation the region is the square room minus the box (4, 4)-(6, 6) exactly.
    nav = NavigationMap(box(0, 0, 10, 10).difference(box(4, 4, 6, 6)), agent_radius=0.0)
    a = np.array([[2.0, 2.0], [4.0, 2.0], [3.0, 4.0], [2.0, 3.0]])
    b = np.array([[8.0, 8.0], [4.0, 8.0], [7.0, 4.0], [8.0, 5.0]])
    # corner to corner through the box; along its left side; along its bottom; straight through
    assert nav.covers_segments(a, b).tolist() == [False, True, True, False]
