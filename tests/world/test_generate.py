"""The procedural house generator: determinism, Matterport3D scale, walls, doors, reachability;
the clean style unchanged, the matterport_scale switch's floors, narrow doors and angled walls."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point, Polygon

from sgolam_cli.world.dataset.generator import episode_seed
from sgolam_cli.world.houses.generate import generate_house
from sgolam_cli.world.layout import ROOM_TYPES, Layout
from sgolam_cli.world.houses.matterport_scale import NAVIGABLE_RANGE, ROOMS_RANGE
from sgolam_cli.world.nav.navigation import navigable_region
from sgolam_cli.world.style import CLEAN, REALISTIC, style_named

SEEDS = range(20)
REALISTIC_SEEDS = range(8)
SCENES = Path(__file__).resolve().parents[2] / "scenes" / "clean"  # the clean world is what the old generator made


@pytest.fixture(scope="module")
def houses() -> dict[int, Layout]:
    return {seed: generate_house(seed, f"house_{seed:04d}") for seed in SEEDS}


@pytest.fixture(scope="module")
def realistic() -> dict[int, Layout]:
    return {seed: generate_house(seed, f"house_{seed:04d}", style=REALISTIC) for seed in REALISTIC_SEEDS}


def test_same_seed_same_bytes_and_different_seeds_differ(tmp_path, houses):
    generate_house(7, "house_0007").save(tmp_path / "a.json")
    generate_house(7, "house_0007").save(tmp_path / "b.json")
    houses[8].save(tmp_path / "c.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert (tmp_path / "a.json").read_bytes() != (tmp_path / "c.json").read_bytes()
    boundaries = {houses[s].boundary for s in SEEDS}
    assert len(boundaries) == len(SEEDS)


def test_saved_house_loads_back_unchanged(tmp_path, houses):
    houses[3].save(tmp_path / "layout.json")
    loaded = Layout.load(tmp_path / "layout.json")
    assert loaded.to_dict() == houses[3].to_dict()


def test_scale_matches_matterport_houses(houses):
    areas = [h.free_floor().area for h in houses.values()]
    counts = [len(h.rooms) for h in houses.values()]
    assert all(50 <= a <= 300 for a in areas), areas
    assert all(4 <= n <= 12 for n in counts), counts
    assert max(areas) - min(areas) > 60  # small flats and big houses, not one size
    assert len(set(counts)) >= 4


def test_footprints_vary_and_rooms_partition_the_floor(houses):
    corners = [len(h.boundary) for h in houses.values()]
    assert min(corners) == 4 and max(corners) >= 6  # rectangles and L/T/U shapes
    for house in houses.values():
        rooms = [Polygon(r.polygon) for r in house.rooms]
        assert all(r.type in ROOM_TYPES for r in house.rooms)
        assert math.isclose(sum(r.area for r in rooms), house.floor().area, rel_tol=1e-9)
        assert shapely.union_all(rooms).symmetric_difference(house.floor()).area < 1e-6
        assert all(r.area >= 3.0 for r in rooms)
    types = {r.type for h in houses.values() for r in h.rooms}
    assert {"living_room", "kitchen", "bedroom", "bathroom", "hallway"} <= types


def test_walls_are_thin_axis_aligned_and_inside(houses):
    for house in houses.values():
        floor = house.floor()
        assert house.walls
        for wall in house.walls:
            assert wall.thickness == 0.1
            (x0, y0), (x1, y1) = wall.start, wall.end
            assert x0 == x1 or y0 == y1
            assert floor.buffer(1e-6).contains(LineString([wall.start, wall.end]))


def test_doors_are_0_8_to_1_2_m_and_on_their_wall(houses):
    widths = []
    for house in houses.values():
        for wall in house.walls:
            for door in wall.doors:
                widths.append(door.width)
                assert door.width / 2 <= door.center <= wall.length - door.width / 2
            gaps = sorted((d.center - d.width / 2, d.center + d.width / 2) for d in wall.doors)
            assert all(a[1] < b[0] for a, b in zip(gaps, gaps[1:]))  # doors never overlap
    assert widths and all(0.8 <= w <= 1.2 for w in widths)
    assert np.ptp(widths) > 0.2


def _door_graph_components(house: Layout) -> int:
    """Rooms joined by doors: the number of groups (a door joins the rooms on its two sides)."""
    rooms = [Polygon(r.polygon) for r in house.rooms]
    parent = list(range(len(rooms)))

    def root(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    for wall in house.walls:
        a, b = np.asarray(wall.start), np.asarray(wall.end)
        normal = np.array([-(b - a)[1], (b - a)[0]]) / wall.length
        for lo, hi in wall.door_gaps():
            mid = (np.asarray(lo) + np.asarray(hi)) / 2
            sides = [next(i for i, r in enumerate(rooms) if r.contains(Point(mid + side)))
                     for side in (normal * 0.2, normal * -0.2)]
            assert sides[0] != sides[1]
            parent[root(sides[0])] = root(sides[1])
    return len({root(i) for i in range(len(rooms))})


def test_doors_connect_every_room(houses):
    for house in houses.values():
        assert _door_graph_components(house) == 1
        doors = sum(len(w.doors) for w in house.walls)
        assert len(house.rooms) - 1 <= doors <= len(house.rooms) + 2  # a tree plus a few extra


def test_agent_can_reach_every_room(houses):
    for seed, house in houses.items():
        eroded = house.free_floor().buffer(-0.1)
        assert isinstance(eroded, Polygon), seed
        assert all(eroded.intersects(Polygon(r.polygon)) for r in house.rooms), seed


def test_houses_are_furnished_and_can_be_left_empty(houses):
    assert all(len(h.furniture) >= len(h.rooms) for h in houses.values())
    empty = generate_house(5, "house_0005", furnished=False)
    assert not empty.furniture and empty.boundary == houses[5].boundary
    assert empty.walls == houses[5].walls


def test_one_house_takes_well_under_a_second():
    start = time.perf_counter()
    for seed in range(100, 105):
        generate_house(seed, "timed")
    assert (time.perf_counter() - start) / 5 < 0.8


# --- styles ---

@pytest.mark.parametrize("split, index, seed, max_footprint", [
    ("val", 0, 200, 320.0), ("val", 7, 200, 320.0), ("minival", 1, 100, 95.0)])
def test_clean_houses_are_the_shipped_ones(split, index, seed, max_footprint):
    """As `make data` runs `sgolam scenes generate`: house i of a split gets episode_seed(seed, i)."""
    shipped = json.loads((SCENES / split / f"house_{index:04d}" / "layout.json").read_text())
    made = generate_house(episode_seed(seed, index), f"house_{index:04d}", max_footprint=max_footprint)
    assert made.style == CLEAN
    assert {k: v for k, v in made.to_dict().items() if k != "style"} == \
        {k: v for k, v in shipped.items() if k != "style"}


def test_the_layout_carries_its_style(realistic):
    assert all(h.style == REALISTIC for h in realistic.values())
    no_scale = style_named("realistic-no-matterport_scale")
    plain = generate_house(3, "house_0003", style=no_scale, furnished=False)
    assert plain.style == no_scale  # the generator's own switch off: clean geometry
    clean = generate_house(3, "house_0003", furnished=False)
    assert (plain.boundary, plain.rooms, plain.walls) == (clean.boundary, clean.rooms, clean.walls)


def test_the_furnisher_gets_the_styled_layout(monkeypatch):
    import sgolam_cli.world.houses.generate as generate

    seen = []
    monkeypatch.setattr(generate, "furnish", lambda layout, rng: seen.append(layout.style) or [])
    generate_house(2, "house_0002", style=REALISTIC)
    assert seen == [REALISTIC]


def test_realistic_same_seed_same_bytes(tmp_path, realistic):
    generate_house(5, "house_0005", style=REALISTIC).save(tmp_path / "a.json")
    realistic[5].save(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()


def test_matterport_floors_hit_the_drawn_ranges(realistic):
    areas = [navigable_region(h.free_floor()).area for h in realistic.values()]
    rooms = [len(h.rooms) for h in realistic.values()]
    assert all(NAVIGABLE_RANGE[0] <= a <= NAVIGABLE_RANGE[1] for a in areas), areas
    assert all(ROOMS_RANGE[0] <= n <= ROOMS_RANGE[1] for n in rooms), rooms
    assert max(areas) - min(areas) > 60 and len(set(rooms)) >= 4


def test_realistic_houses_keep_every_rule(realistic):
    for seed, house in realistic.items():
        rooms = [Polygon(r.polygon) for r in house.rooms]
        assert house.floor().is_valid and all(r.is_valid for r in rooms), seed
        assert math.isclose(sum(r.area for r in rooms), house.floor().area, rel_tol=1e-9), seed
        assert all(house.floor().buffer(1e-6).contains(LineString([w.start, w.end])) for w in house.walls)
        assert _door_graph_components(house) == 1, seed
        eroded = house.free_floor().buffer(-0.1)
        assert isinstance(eroded, Polygon), seed
        assert all(eroded.intersects(r) for r in rooms), seed


def test_realistic_houses_have_angled_walls_and_narrow_doors(realistic):
    def angled(house: Layout) -> bool:
        ring = house.boundary + house.boundary[:1]
        return any(a[0] != b[0] and a[1] != b[1] for a, b in zip(ring, ring[1:]))

    assert sum(angled(h) for h in realistic.values()) >= len(REALISTIC_SEEDS) // 2
    widths = [d.width for h in realistic.values() for w in h.walls for d in w.doors]
    assert all(0.6 <= w <= 0.9 for w in widths) and min(widths) <= 0.7
