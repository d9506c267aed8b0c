"""Each part generator: shapes inside the piece's frame, heights off the band's edges, thin legs
under overhanging tops, what blocks (the band footprint) and what does not."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely import affinity
from shapely.geometry import Polygon

from sgolam_cli.world.houses.furniture_parts import ABOVE_BAND, KINDS, MAIN_MATERIAL, WALL_MOUNT, Frame, parts_of
from sgolam_cli.world.layout import BAND, PART_MATERIALS, Furniture

HEIGHTS = {  # a height inside each kind's range (for hung pieces: the part's own height)
    "bed": 0.55, "wardrobe": 1.9, "nightstand": 0.5, "desk": 0.75, "shelf": 1.8, "sofa": 0.85,
    "tv_stand": 0.5, "cabinet": 1.0, "counter": 0.9, "fridge": 1.8, "vanity": 0.85, "bathtub": 0.55,
    "toilet": 0.42, "washer": 0.85, "workbench": 0.9, "armchair": 0.85, "coffee_table": 0.45,
    "island": 0.9, "dining_table": 0.75, "table": 0.74, "chair": 0.9, "footstool": 0.22,
    "floor_cushion": 0.12, "toy": 0.15, "rug": 0.008, "plant": 1.3, "piano": 1.2,
    "wall_cabinet": 0.7, "wall_shelf": 0.4, "picture": 0.5,
}
SIZES = {"chair": (0.46, 0.46), "footstool": (0.5, 0.4), "toy": (0.3, 0.2), "picture": (0.8, 0.025),
         "plant": (0.6, 0.5), "floor_cushion": (0.6, 0.6), "tv_stand": (1.5, 0.45), "piano": (1.5, 0.6),
         "wall_cabinet": (1.0, 0.35), "wall_shelf": (1.0, 0.25), "nightstand": (0.45, 0.45), "toilet": (0.4, 0.7)}


def frame(kind: str, angle: float = 0.4) -> Frame:
    length, depth = SIZES.get(kind, (1.6, 0.8))
    along = np.array([math.cos(angle), math.sin(angle)])
    return Frame(np.array([3.0, 2.0]), along, np.array([-along[1], along[0]]), length, depth)


def made(kind: str, seed: int = 0, angle: float = 0.4):
    f = frame(kind, angle)
    parts = parts_of(kind, f, HEIGHTS[kind], np.random.default_rng(seed))
    return f, parts, Furniture(kind, f.outline(), max(p.z_top for p in parts), (0.5, 0.5, 0.5), parts)


def local(f: Frame, part) -> np.ndarray:
    """A part's corners in the frame's (along, front) coordinates."""
    xy = np.asarray(part.footprint) - f.center
    return np.stack([xy @ f.along, xy @ f.front], axis=1)


def test_every_kind_has_a_generator():
    assert set(KINDS) == set(HEIGHTS)


@pytest.mark.parametrize("kind", sorted(HEIGHTS))
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_parts_lie_in_the_frame_off_the_band_edges(kind, seed):
    f, parts, _ = made(kind, seed)
    outline = f.polygon().buffer(1e-9)
    assert parts[0].material == MAIN_MATERIAL[kind]  # the body comes first: the piece's colour
    for p in parts:
        assert outline.contains(Polygon(p.footprint)) and Polygon(p.footprint).is_valid
        assert p.material in PART_MATERIALS
        assert 0.0 <= p.z_bottom < p.z_top <= 2.45
        assert not 1.45 <= p.z_bottom < ABOVE_BAND[0]  # nothing starts at the band's top edge
        assert not 0.01 < p.z_top < 0.03  # nor ends at its bottom edge


@pytest.mark.parametrize("kind", ["table", "desk", "dining_table", "coffee_table", "workbench", "footstool"])
def test_tables_have_thin_legs_under_an_overhanging_top(kind):
    f, parts, piece = made(kind)
    top = next(p for p in parts if p.name == "top")
    legs = [p for p in parts if p.name == "leg"]
    assert len(legs) == 4
    for leg in legs:
        uv = local(f, leg)
        assert np.ptp(uv, axis=0).max() <= 0.06 + 1e-9  # thin
        assert Polygon(leg.footprint).distance(Polygon(top.footprint).exterior) >= 0.03 - 1e-9  # overhang
        assert leg.z_bottom == 0 and leg.z_top == pytest.approx(top.z_bottom)
    assert top.z_top == pytest.approx(HEIGHTS[kind])
    # The top is inside the band, so what blocks is its whole rectangle: no gap between the legs.
    assert piece.band_footprint().equals(Polygon(top.footprint))


def test_chairs_have_legs_a_seat_and_a_back_away_from_their_table():
    for seed in range(4):
        f, parts, piece = made("chair", seed)
        names = [p.name for p in parts]
        assert names.count("leg") == 4 and "seat" in names and "back" in names
        seat = next(p for p in parts if p.name == "seat")
        back = next(p for p in parts if p.name == "back")
        assert 0.44 <= seat.z_top <= 0.5 and back.z_bottom == pytest.approx(seat.z_top)
        assert back.z_top == pytest.approx(HEIGHTS["chair"])
        assert local(f, back)[:, 1].min() > 0.15  # on the front side (a chair's front faces off its table)
        assert piece.band_footprint().area == pytest.approx(f.polygon().area)


def test_beds_have_a_frame_a_mattress_and_a_headboard_against_the_wall():
    f, parts, piece = made("bed")
    by_name = {p.name: p for p in parts}
    assert {"frame", "mattress", "headboard"} <= set(by_name)
    assert by_name["mattress"].z_top == pytest.approx(HEIGHTS["bed"])
    assert by_name["mattress"].z_bottom == pytest.approx(by_name["frame"].z_top)
    assert local(f, by_name["headboard"])[:, 1].max() < -0.3  # at the back
    assert by_name["headboard"].z_top > by_name["mattress"].z_top
    assert piece.band_footprint().area == pytest.approx(f.polygon().area)


@pytest.mark.parametrize("kind", ["sofa", "armchair"])
def test_sofas_have_a_base_a_back_and_two_arms(kind):
    f, parts, piece = made(kind)
    names = [p.name for p in parts]
    assert names.count("arm") == 2 and "base" in names and "back" in names
    base = next(p for p in parts if p.name == "base")
    back = next(p for p in parts if p.name == "back")
    assert back.z_bottom == pytest.approx(base.z_top) and local(f, back)[:, 1].max() < 0
    assert piece.band_footprint().area == pytest.approx(f.polygon().area)


def test_open_shelves_are_two_sides_and_boards():
    f, parts, piece = made("shelf")
    sides = [p for p in parts if p.name == "side"]
    boards = sorted((p for p in parts if p.name == "board"), key=lambda p: p.z_bottom)
    assert len(sides) == 2 and len(boards) >= 3
    assert boards[0].z_bottom < 0.1 and boards[-1].z_top == pytest.approx(HEIGHTS["shelf"])
    assert all(np.ptp(local(f, s)[:, 0]) <= 0.025 + 1e-9 for s in sides)  # thin sides, open front


@pytest.mark.parametrize("kind", ["wall_cabinet", "wall_shelf"])
def test_hung_pieces_start_at_1_0_to_1_4_m_and_block(kind):
    for seed in range(6):
        _, parts, piece = made(kind, seed)
        assert WALL_MOUNT[0] <= parts[0].z_bottom <= WALL_MOUNT[1] and parts[0].blocks()
        assert all(p.z_bottom >= WALL_MOUNT[0] for p in parts)  # the floor below stays free
        assert piece.band_footprint().area == pytest.approx(Polygon(piece.footprint).area)


def test_counters_hang_their_wall_cabinet_inside_their_footprint():
    hung = [p for seed in range(8) for p in made("counter", seed)[1] if p.name == "wall_cabinet"]
    assert hung and all(1.35 <= p.z_bottom <= WALL_MOUNT[1] for p in hung)


def test_pictures_hang_above_the_band_and_block_nothing():
    for seed in range(6):
        _, parts, piece = made("picture", seed)
        assert {p.name for p in parts} == {"canvas", "frame"}
        assert min(p.z_bottom for p in parts) >= ABOVE_BAND[0] > BAND[1]
        assert piece.band_footprint().is_empty


@pytest.mark.parametrize("kind", ["footstool", "floor_cushion", "toy"])
def test_low_objects_are_under_0_28_m_and_block(kind):
    for seed in range(4):
        _, parts, piece = made(kind, seed)
        assert piece.height < 0.28 and not piece.band_footprint().is_empty


def test_rugs_are_flat_and_block_nothing():
    _, parts, piece = made("rug")
    assert piece.height < 0.01 and piece.band_footprint().is_empty


def test_plant_foliage_overhangs_its_pot():
    f, parts, piece = made("plant")
    foliage, pot = parts
    assert len(foliage.footprint) == 8 and Polygon(foliage.footprint).contains(Polygon(pot.footprint))
    assert foliage.z_bottom < pot.z_top  # sits in the pot
    assert piece.band_footprint().equals(Polygon(foliage.footprint))


def test_tv_stands_carry_a_screen():
    _, parts, piece = made("tv_stand")
    screen = next(p for p in parts if p.material == "screen")
    assert screen.z_bottom == pytest.approx(HEIGHTS["tv_stand"]) and screen.z_top > 0.9


def test_same_rng_same_parts_and_turning_the_frame_turns_them():
    assert made("dining_table", 5)[1] == made("dining_table", 5)[1]
    assert made("dining_table", 5)[1] != made("dining_table", 6)[1]
    a, b = made("sofa", 3, angle=0.0)[2], made("sofa", 3, angle=math.pi / 2)[2]
    assert a.band_footprint().area == pytest.approx(b.band_footprint().area)
    turned = affinity.rotate(a.band_footprint(), 90, origin=(3.0, 2.0))
    assert turned.symmetric_difference(b.band_footprint()).area < 1e-9
