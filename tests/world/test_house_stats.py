"""House statistics (HM3D's definitions) on layouts whose values are known in closed form."""

from __future__ import annotations

import math

import pytest

from sgolam_cli.world.nav.house_stats import house_stats, summarize
from sgolam_cli.world.layout import Furniture, Layout, Room, rectangle

SIDE_REACH = math.sqrt(0.5**2 - 0.1**2)  # a side 0.1 m from the navigable floor is in reach this high


def empty_room() -> Layout:
    return Layout("empty", rectangle(0, 0, 10, 5), rooms=(Room("living_room", rectangle(0, 0, 10, 5)),))


def test_an_empty_room_is_convex_and_barely_cluttered():
    stats = house_stats(empty_room())
    navigable = 9.8 * 4.8 - (4 - math.pi) * 0.1**2
    assert stats.navigable_area == pytest.approx(navigable, rel=1e-3)
    assert stats.rooms == 1 and stats.navigable_per_room == pytest.approx(stats.navigable_area)
    assert stats.navigation_complexity == pytest.approx(1.0)
    assert stats.mean_geodesic_ratio == pytest.approx(1.0)
    # Floor (all within reach) and the four walls up to SIDE_REACH; the corners reach a bit less.
    assert stats.clutter == pytest.approx((50 + 30 * SIDE_REACH) / navigable, rel=2e-3)


def test_a_low_table_adds_its_sides_and_the_rim_of_its_top():
    table = Furniture("coffee_table", rectangle(4.5, 2, 5.5, 3), 0.3, (0.5, 0.4, 0.3))
    base, stats = house_stats(empty_room()), house_stats(
        Layout("table", rectangle(0, 0, 10, 5), rooms=empty_room().rooms, furniture=(table,)))
    # Its sides are in reach to their full 0.3 m; its top where within sqrt(0.5^2 - 0.3^2) = 0.4 m
    # of the navigable floor, which keeps 0.1 m off: a 0.3 m rim, 1 - 0.4^2 m^2. Its footprint
    # and the floor beside it are no longer floor or navigable.
    surfaces = base.clutter * base.navigable_area - 1.0 + 4 * 0.3 + (1 - 0.4**2)
    assert stats.clutter * stats.navigable_area == pytest.approx(surfaces, abs=0.05)
    assert stats.navigation_complexity > 1.0


def test_summary_is_mean_median_min_max():
    a, b = house_stats(empty_room()), house_stats(Layout("small", rectangle(0, 0, 4, 4)))
    summary = summarize([a, b, a])
    assert summary["navigable_area"] == pytest.approx(
        ((2 * a.navigable_area + b.navigable_area) / 3, a.navigable_area, b.navigable_area, a.navigable_area))
