"""What blocks the agent is what reaches into its 1.5 m band: hung cabinets, overhanging tops and
rugs in the layout's obstacles, in geodesics, and in the compiled scene that geo_check reads."""

from __future__ import annotations

import dataclasses
import importlib.util
import math
from pathlib import Path

import cv2
import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon, box

from sgolam_cli.world.houses.furnish import furnish
from sgolam_cli.world.houses.generate import generate_house
from sgolam_cli.world.mjcf.builder import write_scene
from sgolam_cli.world.nav.navigation import NavigationMap
from sgolam_cli.world.style import REALISTIC
from tests.world.overhangs import hung_cabinet, table_on_legs

GEO_CHECK = Path("/work/shared/tools/geo_check.py")


def over_two_corners(start: tuple[float, float], corner: tuple[float, float], width: float) -> float:
    """The shortest path from start over an obstacle's two top corners, corner and corner + (width,
    0), rounded by the agent radius, to start's mirror image behind it."""
    d = math.dist(start, corner)
    turn = math.atan2(corner[1] - start[1], corner[0] - start[0]) + math.asin(0.1 / d)
    return 2 * (math.sqrt(d * d - 0.01) + 0.1 * turn) + width


@pytest.mark.parametrize("bottom, blocks", [(1.2, True), (1.0, True), (1.62, False), (2.0, False)])
def test_a_hung_cabinet_blocks_only_inside_the_band(bottom, blocks):
    layout = hung_cabinet(bottom)
    assert bool(layout.obstacles()) == blocks
    distance = NavigationMap(layout.free_floor()).geodesic((1, 0.5), (5, 0.5))
    assert distance == pytest.approx(over_two_corners((1, 0.5), (2.8, 1.4), 0.4) if blocks else 4.0, rel=1e-3)


def test_a_table_top_blocks_between_its_legs_and_a_rug_does_not():
    layout = table_on_legs()
    (table,) = layout.obstacles()
    assert table.equals(box(2.5, 0.5, 3.5, 1.5))  # the top's rectangle, legs and all
    nav = NavigationMap(layout.free_floor())
    assert not nav.is_navigable([(3.0, 1.0)])[0]  # under the top, between the legs
    assert nav.is_navigable([(4.75, 1.0)])[0]  # on the rug
    assert nav.geodesic((1, 1), (5, 1)) == pytest.approx(over_two_corners((1, 1), (2.5, 1.5), 1.0), rel=1e-3)


def load_geo_check():
    pytest.importorskip("skfmm")
    spec = importlib.util.spec_from_file_location("geo_check", GEO_CHECK)
    geo_check = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(geo_check)
    return geo_check


def independent_free_space_mismatch(layout, folder: Path) -> tuple[int, int]:
    """Cells where geo_check's free space (from scene.xml) and the layout's free floor disagree,
    away from obstacle edges (its 1 cm raster), and the free cells counted."""
    scene = load_geo_check().Scene(str(write_scene(layout, folder)))
    _, labels = cv2.connectedComponents((~scene.static.astype(bool)).astype(np.uint8), connectivity=4)
    x, y = scene.X.ravel(), scene.Y.ravel()
    free = shapely.contains_xy(layout.free_floor(), x, y).reshape(scene.shape)
    inside = np.setdiff1d(labels[free], [0])  # 0: occupied
    reached = np.isin(labels, inside)  # geo_check's free cells in the house
    obstacles = shapely.union_all([layout.outer_shell(), *layout.obstacles()])
    near_edge = (shapely.distance(obstacles.boundary, shapely.points(x, y)) <= 0.015).reshape(scene.shape)
    return int(((reached != free) & ~near_edge).sum()), int(free.sum())


@pytest.mark.parametrize("layout", [hung_cabinet(1.2), hung_cabinet(1.62), table_on_legs()], ids=lambda lay: lay.id)
def test_geo_check_sees_the_band_footprints(layout, tmp_path):
    assert independent_free_space_mismatch(layout, tmp_path / layout.id)[0] == 0


def test_geo_check_sees_a_realistic_house_as_the_layout_does(tmp_path):
    plan = dataclasses.replace(generate_house(12, "house_12", furnished=False), style=REALISTIC)
    layout = dataclasses.replace(plan, furniture=tuple(furnish(plan, np.random.default_rng(12))))
    kinds = {f.type for f in layout.furniture}
    assert {"wall_cabinet", "picture", "table"} <= kinds  # hung, above the band, on legs
    mismatch, free = independent_free_space_mismatch(layout, tmp_path / "house")
    assert free > 50 / 0.01 ** 2 and mismatch == 0


def test_band_footprints_are_not_outlines_where_parts_leave_room():
    """A plant blocks its foliage's octagon, not its frame; a picture blocks nothing."""
    plan = dataclasses.replace(generate_house(13, "house_13", furnished=False), style=REALISTIC)
    pieces = furnish(plan, np.random.default_rng(13))
    plants = [f for f in pieces if f.type == "plant"]
    pictures = [f for f in pieces if f.type == "picture"]
    assert plants and pictures
    for plant in plants:
        assert plant.band_footprint().area < 0.9 * Polygon(plant.footprint).area
    assert all(p.band_footprint().is_empty for p in pictures)
