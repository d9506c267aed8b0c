"""Furniture clutter: colours, placement rules, clear doors and an always-connected floor, in
the clean style and in the realistic one (parts, confounders)."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point, Polygon, box

from sgolam_cli.world.houses.furnish import furnish, furniture_color, is_muted, passages
from sgolam_cli.world.houses.furniture_parts import KINDS
from sgolam_cli.world.houses.generate import generate_house
from sgolam_cli.world.layout import BAND, Door, Layout, Room, Wall, rectangle
from sgolam_cli.world.mjcf.builder import LAMP_RGB
from sgolam_cli.world.scene_store import save_scene
from sgolam_cli.world.style import REALISTIC

GOALS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 1, 1], [1, 0, 1], [1, 1, 0], [0, 0, 0],
                  [1, 1, 1]], float)


def corridor_house() -> Layout:
    """Two 5 x 5 m rooms below a 1.2 m corridor; the rooms open onto it and onto each other."""
    return Layout(
        id="corridor_house",
        boundary=rectangle(0, 0, 10, 6.2),
        rooms=(Room("bedroom", rectangle(0, 0, 5, 5)), Room("living_room", rectangle(5, 0, 10, 5)),
               Room("hallway", rectangle(0, 5, 10, 6.2))),
        walls=(Wall((5, 0), (5, 5), 0.1, (Door(1.0, 0.9),)),
               Wall((0, 5), (10, 5), 0.1, (Door(2.0, 0.9), Door(8.0, 0.9)))),
    )


def slit_plan() -> Layout:
    """A HouseExpo-like plan: one contour, a 0.1 m slit wall from the bottom up to y = 3, so
    the rooms meet through a 1 m gap between the slit's tip and the top wall."""
    boundary = ((0, 0), (4, 0), (4, 3), (4.1, 3), (4.1, 0), (8, 0), (8, 4), (0, 4))
    return Layout(id="slit", boundary=boundary,
                  rooms=(Room("kitchen", rectangle(0, 0, 4, 4)),
                         Room("office", rectangle(4.1, 0, 8, 4))))


@pytest.fixture(scope="module")
def houses() -> list[Layout]:
    return [generate_house(seed, f"house_{seed}") for seed in (11, 12, 13, 14, 15)]


def test_colours_are_lit_and_never_a_goal_colour():
    rng = np.random.default_rng(0)
    colours = np.array([furniture_color(rng) for _ in range(2000)])
    assert colours.min() >= 0.08 and colours.max() <= 0.92
    assert np.ptp(colours, axis=1).max() <= 0.6
    distance = np.linalg.norm(colours[:, None, :] - GOALS[None, :, :], axis=2)
    assert distance.min() >= 0.35
    assert len(np.unique(colours.round(2), axis=0)) > 1000  # varied, not a small palette


@pytest.mark.parametrize("rgb", [(1, 0, 0), (0.9, 0.1, 0.1), (0.95, 0.95, 0.95), (0.05, 0.05, 0.05),
                                 (0.1, 0.9, 0.9), (0.85, 0.85, 0.85), (0.1, 0.8, 0.2)])
def test_goal_like_colours_are_refused(rgb):
    assert not is_muted(rgb)


def test_wood_and_grey_are_accepted():
    assert is_muted((0.55, 0.4, 0.25)) and is_muted((0.5, 0.5, 0.5))


def test_pieces_stand_inside_off_walls_and_apart(houses):
    for house in houses:
        walls = shapely.union_all(house.wall_footprints())
        pieces = [Polygon(f.footprint) for f in house.furniture]
        for f, piece in zip(house.furniture, pieces):
            assert piece.is_valid and house.floor().contains(piece)
            assert piece.intersection(walls).area == 0
            assert 0.3 <= f.height <= 2.0
        for a, b in itertools.combinations(pieces, 2):
            assert a.distance(b) >= 0.049


def test_generated_houses_are_cluttered_but_not_full(houses):
    for house in houses:
        covered = sum(Polygon(f.footprint).area for f in house.furniture) / house.floor().area
        assert 0.04 <= covered <= 0.35
        kinds = {f.type for f in house.furniture}
        assert {"bed", "sofa"} <= kinds
    edges = [np.subtract(f.footprint[1], f.footprint[0]) for h in houses for f in h.furniture]
    turned = [e for e in edges if min(abs(e)) > 1e-6]
    assert 0 < len(turned) < len(edges) / 2  # mostly square to the walls, some turned


def test_doors_stay_clear(houses):
    for house in houses:
        gaps = [LineString(g) for w in house.walls for g in w.door_gaps()]
        for f in house.furniture:
            assert min(Polygon(f.footprint).distance(g) for g in gaps) >= 0.7 - 1e-6


def test_floor_stays_connected_and_corridors_open():
    house = corridor_house()
    empty_wide = house.free_floor().buffer(-0.25)
    for seed in range(8):
        pieces = tuple(furnish(house, np.random.default_rng(seed)))
        furnished = Layout(id=house.id, boundary=house.boundary, rooms=house.rooms,
                           walls=house.walls, furniture=pieces)
        assert furnished.furniture
        eroded = furnished.free_floor().buffer(-0.1)
        assert isinstance(eroded, Polygon)
        assert all(eroded.intersects(Polygon(r.polygon)) for r in house.rooms)
        wide = furnished.free_floor().buffer(-0.25)  # 0.5 m passages
        assert shapely.get_num_geometries(wide) <= shapely.get_num_geometries(empty_wide)
        corridor = box(1.5, 5.05, 8.5, 6.2)  # 1.15 m wide between its doors: kept empty
        assert not any(Polygon(f.footprint).intersects(corridor) for f in furnished.furniture)


def test_same_rng_same_furniture_and_keep_out_is_honoured():
    house = corridor_house()
    first = furnish(house, np.random.default_rng(3))
    assert first == furnish(house, np.random.default_rng(3))
    assert first != furnish(house, np.random.default_rng(4))
    keep_out = box(5, 0, 10, 5)  # the whole living room
    pieces = furnish(house, np.random.default_rng(3), keep_out=keep_out)
    assert pieces and not any(Polygon(f.footprint).intersects(keep_out) for f in pieces)


def test_no_rooms_no_furniture():
    bare = Layout(id="bare", boundary=rectangle(0, 0, 6, 4))
    assert furnish(bare, np.random.default_rng(0)) == []


def test_passages_are_found_in_plans_without_door_objects():
    found = passages(slit_plan())
    assert found and all(p.length < 1.4 for p in found)
    assert min(p.distance(Point(4.05, 3.5)) for p in found) < 0.05  # across the gap
    assert passages(Layout(id="open", boundary=rectangle(0, 0, 6, 4))) == []
    pieces = furnish(slit_plan(), np.random.default_rng(1))
    gap = LineString([(4.05, 3.0), (4.05, 4.0)])
    assert pieces and all(Polygon(f.footprint).distance(gap) >= 0.7 for f in pieces)


# --- the realistic style: furniture of parts, confounders ---

def realistic(plan: Layout, seed: int, style=REALISTIC) -> Layout:
    plan = dataclasses.replace(plan, style=style, furniture=())
    return dataclasses.replace(plan, furniture=tuple(furnish(plan, np.random.default_rng(seed))))


@pytest.fixture(scope="module")
def realistic_houses() -> list[Layout]:
    return [realistic(generate_house(seed, f"house_{seed}", furnished=False), seed) for seed in (11, 12, 13)]


def test_realistic_pieces_are_made_of_parts_in_their_outline(realistic_houses):
    for house in realistic_houses:
        for f in house.furniture:
            assert f.parts and house.floor().contains(Polygon(f.footprint))
            assert f.height == pytest.approx(max(p.z_top for p in f.parts))
            outline = Polygon(f.footprint).buffer(1e-9)
            assert all(outline.contains(Polygon(p.footprint)) for p in f.parts)


def test_realistic_houses_hold_hung_low_flat_and_decorative_pieces(realistic_houses):
    kinds = {f.type for house in realistic_houses for f in house.furniture}
    assert {"wall_cabinet", "wall_shelf", "picture", "rug", "plant", "footstool", "toy", "chair"} <= kinds
    low = [f for h in realistic_houses for f in h.furniture if f.type in ("footstool", "floor_cushion", "toy")]
    assert low and all(f.height < 0.28 for f in low)


def test_parts_at_the_same_heights_keep_apart_and_doors_stay_clear(realistic_houses):
    """Pieces may overlap from above (a picture over a sofa, a rug under a table), never at one
    height; what blocks keeps clear of doors."""
    for house in realistic_houses:
        solids = [(i, Polygon(p.footprint), p.z_bottom, p.z_top)
                  for i, f in enumerate(house.furniture) for p in f.parts]
        for (i, a, a0, a1), (j, b, b0, b1) in itertools.combinations(solids, 2):
            same_layer = (a1 <= BAND[0]) == (b1 <= BAND[0]) and a0 < b1 and b0 < a1
            if i != j and same_layer:
                assert a.distance(b) >= 0.049
        gaps = [LineString(g) for w in house.walls for g in w.door_gaps()]
        for f in house.furniture:
            band = f.band_footprint()
            assert band.is_empty or min(band.distance(g) for g in gaps) >= 0.7 - 1e-6


def test_realistic_floor_stays_connected_and_corridors_open():
    empty_wide = corridor_house().free_floor().buffer(-0.25)
    for seed in range(6):
        furnished = realistic(corridor_house(), seed)
        assert any(f.type in ("picture", "rug", "wall_shelf", "plant") for f in furnished.furniture)
        eroded = furnished.free_floor().buffer(-0.1)
        assert isinstance(eroded, Polygon)
        assert all(eroded.intersects(Polygon(r.polygon)) for r in furnished.rooms)
        wide = furnished.free_floor().buffer(-0.25)
        assert shapely.get_num_geometries(wide) <= shapely.get_num_geometries(empty_wide)


def test_same_seed_same_realistic_files(tmp_path):
    plan = generate_house(14, "house_14", furnished=False)
    for name in ("a", "b"):
        save_scene(realistic(plan, 14), tmp_path, f"val/{name}")
    for file in ("layout.json", "scene.xml"):
        assert (tmp_path / "val/a" / file).read_bytes() == (tmp_path / "val/b" / file).read_bytes()
    assert realistic(plan, 14).furniture != realistic(plan, 15).furniture


def geometry(layout: Layout) -> list:
    return [(f.type, f.footprint, f.height, [(p.footprint, p.z_bottom, p.z_top) for p in f.parts])
            for f in layout.furniture]


def test_confounders_change_colours_only(realistic_houses):
    """Colours have a stream of their own: turned off, the same house in muted colours."""
    plan = generate_house(11, "house_11", furnished=False)
    muted = realistic(plan, 11, REALISTIC.without("confounders"))
    assert geometry(muted) == geometry(realistic_houses[0])
    assert all(is_muted(c) for c in colours(muted))


def colours(layout: Layout) -> list[tuple[float, float, float]]:
    return [p.color or f.color for f in layout.furniture for p in f.parts or [f]]


def test_confounders_bring_goal_hues_black_and_white(realistic_houses):
    found = np.array([c for h in realistic_houses for c in colours(h)])
    near = np.linalg.norm(found[:, None, :] - GOALS[None], axis=2).min(axis=1) < 0.35
    assert 0.15 < near.mean() < 0.6  # confounders are common, not the rule
    dark = found.max(axis=1) < 0.15
    white = found.min(axis=1) > 0.85
    assert dark.any() and white.any()
    screens = [p for h in realistic_houses for f in h.furniture for p in f.parts if p.material == "screen"]
    assert screens and all(max(p.color or (1,)) < 0.15 for p in screens)


def test_boxes_with_confounders_are_clean_kinds():
    plan = generate_house(11, "house_11", furnished=False)
    boxes = realistic(plan, 11, REALISTIC.without("furniture_parts"))
    assert boxes.furniture and not any(f.parts for f in boxes.furniture)
    assert {f.type for f in boxes.furniture} <= set(KINDS) - {"picture", "rug", "plant", "wall_cabinet"}


def test_foliage_is_a_typical_leaf_never_the_dark_green_goal():
    """Leaves take the ColorChecker's "foliage" saturation (about 0.38), not a goal's: their darkest
    channel keeps about half the green or more, also under the lamps' warm light, so no shade of a
    leaf falls within the entry's 0.1 of Habitat's dark green goal (0, 0.1897, 0)."""
    leaves = np.array([p.color or f.color for seed in range(11, 31)
                       for f in realistic(generate_house(seed, f"house_{seed}", furnished=False), seed).furniture
                       for p in f.parts if p.material == "leaf"])
    assert len(leaves) > 20
    saturation = 1 - leaves.min(axis=1) / leaves.max(axis=1)
    assert saturation.max() <= 0.505 and 0.3 < saturation.mean() < 0.45  # 0.505: colours kept to 3 decimals
    tints = np.array([(1.0, 1.0, 1.0), LAMP_RGB])  # daylight, and the warm ceiling lamps
    light = np.linspace(0.05, 1.3, 126)[:, None, None, None] * tints[None, :, None, :]
    shaded = np.minimum(1.0, light * leaves[None, None])
    assert np.linalg.norm(shaded - (0.0, 0.1897, 0.0), axis=-1).min() >= 0.1
