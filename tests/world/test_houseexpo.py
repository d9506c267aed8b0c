"""The HouseExpo importer: the real sample, synthetic plans, and bad files."""

from __future__ import annotations

import itertools
import json
import re
from pathlib import Path

import pytest
from shapely.geometry import LineString, Point, Polygon

from sgolam_cli.errors import InputError
from sgolam_cli.world.houses.generate import generate_house
from sgolam_cli.world.houses.houseexpo import import_houseexpo
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.style import CLEAN, REALISTIC

SAMPLE = Path(__file__).resolve().parents[2] / "data/houseexpo/house_expo_room_0000.json"

# Two rooms split by a 0.1 m slit wall from the bottom up to y = 3; the gap above is the door.
TWO_ROOMS = {
    "id": "synthetic_two_rooms", "room_num": 2, "bbox": {"min": [0, 0], "max": [8, 4]},
    "verts": [[0, 0], [4, 0], [4, 3], [4.1, 3], [4.1, 0], [8, 0], [8, 4], [0, 4]],
    # Boxes overlap each other across the wall and poke out of the contour, as in HouseExpo.
    "room_category": {"Kitchen": [[-0.1, -0.1, 4.3, 4.1]], "Living_Room": [[3.9, -0.1, 8.1, 4.1]]},
}


def write(tmp_path: Path, plan: object, name: str = "plan.json") -> Path:
    path = tmp_path / name
    path.write_text(plan if isinstance(plan, str) else json.dumps(plan))
    return path


@pytest.fixture(scope="module")
def sample() -> Layout:
    return import_houseexpo(SAMPLE, "houseexpo_0000", None)


def test_sample_floor_keeps_its_area_and_shape(sample):
    raw = Polygon(json.loads(SAMPLE.read_text())["verts"])
    assert sample.floor().is_valid
    assert abs(sample.floor().area - raw.area) / raw.area < 0.002
    assert sample.floor().exterior.hausdorff_distance(raw.exterior) <= 0.0101  # 1 cm at most
    assert len(sample.boundary) < len(raw.exterior.coords) - 1  # the 1 cm staircase is gone
    assert 55 < sample.free_floor().area < 60
    assert sample.walls == () and "0004d52d1aeeb8ae6de39d6bd993e992" in sample.source


def test_sample_rooms_are_plausible_and_disjoint(sample):
    assert sorted(r.type for r in sample.rooms) == ["bedroom", "other", "storage"]
    polygons = [Polygon(r.polygon) for r in sample.rooms]
    assert all(p.is_valid and p.area > 10 for p in polygons)
    assert all(sample.floor().buffer(1e-6).contains(p) for p in polygons)
    for a, b in itertools.combinations(polygons, 2):
        assert a.intersection(b).area < 1e-6
    assert sum(p.area for p in polygons) > 0.95 * sample.floor().area


def test_sample_slits_stay_walls(sample):
    eroded = sample.free_floor().buffer(-0.1)
    assert isinstance(eroded, Polygon)  # one connected floor for the agent
    assert all(eroded.intersects(Polygon(r.polygon)) for r in sample.rooms)
    # Inside three slit walls: not floor, and at least the agent radius from the eroded floor.
    for x, y in [(1.5, 2.58), (2.875, 4.4), (6.0, 3.12)]:
        assert not sample.floor().contains(Point(x, y))
        assert eroded.distance(Point(x, y)) >= 0.1
    # Straight through the horizontal slit is blocked; the rooms on both sides are floor.
    assert eroded.contains(Point(1.5, 2.0)) and eroded.contains(Point(1.5, 3.2))
    assert not eroded.contains(LineString([(1.5, 2.0), (1.5, 3.2)]))
    # The 0.74 m door in the vertical slit stays passable.
    assert eroded.contains(Point(2.875, 3.34))


def test_sample_furnished_is_seeded_and_keeps_doors_clear(tmp_path):
    first = import_houseexpo(SAMPLE, "houseexpo_0000", furnish_seed=5)
    first.save(tmp_path / "a.json")
    import_houseexpo(SAMPLE, "houseexpo_0000", furnish_seed=5).save(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert Layout.load(tmp_path / "a.json").to_dict() == first.to_dict()
    assert first.furniture and "seed 5" in first.source
    eroded = first.free_floor().buffer(-0.1)
    assert isinstance(eroded, Polygon)
    assert all(eroded.intersects(Polygon(r.polygon)) for r in first.rooms)
    door = LineString([(2.875, 2.97), (2.875, 3.71)])
    assert all(Polygon(f.footprint).distance(door) >= 0.7 for f in first.furniture)


def test_style_is_recorded_and_the_plan_kept(monkeypatch, sample):
    import sgolam_cli.world.houses.houseexpo as houseexpo

    styled = import_houseexpo(SAMPLE, "houseexpo_0000", None, style=REALISTIC)
    assert sample.style == CLEAN and styled.style == REALISTIC
    assert (styled.boundary, styled.rooms, styled.walls) == (sample.boundary, sample.rooms, sample.walls)
    seen = []
    monkeypatch.setattr(houseexpo, "furnish", lambda layout, rng: seen.append(layout.style) or [])
    furnished = import_houseexpo(SAMPLE, "houseexpo_0000", 5, style=REALISTIC)
    assert seen == [REALISTIC] and furnished.style == REALISTIC and "seed 5" in furnished.source


def test_synthetic_two_rooms_split_at_the_slit(tmp_path):
    layout = import_houseexpo(write(tmp_path, TWO_ROOMS), "two", None)
    assert layout.id == "two"
    assert layout.floor().area == pytest.approx(32 - 0.3)
    by_type = {r.type: Polygon(r.polygon) for r in layout.rooms}
    assert set(by_type) == {"kitchen", "living_room"}
    assert by_type["kitchen"].area == pytest.approx(16, abs=0.15)
    assert by_type["living_room"].area == pytest.approx(15.6, abs=0.15)
    assert by_type["kitchen"].intersection(by_type["living_room"]).area < 1e-6
    eroded = layout.free_floor().buffer(-0.1)
    assert isinstance(eroded, Polygon)  # the gap above the slit joins them
    assert not eroded.contains(LineString([(3.5, 1.5), (4.6, 1.5)]))


def test_synthetic_furnished_plan_leaves_the_gap_free(tmp_path):
    path = write(tmp_path, TWO_ROOMS)
    gap = LineString([(4.05, 3.0), (4.05, 4.0)])
    for seed in range(5):
        layout = import_houseexpo(path, "two", seed)
        assert layout.furniture
        assert all(Polygon(f.footprint).distance(gap) >= 0.7 for f in layout.furniture)
        assert isinstance(layout.free_floor().buffer(-0.1), Polygon)


def test_room_names_map_onto_our_types(tmp_path):
    names = {"Living_Room": "living_room", "Child_Room": "bedroom", "Toilet": "bathroom",
             "lobby": "hallway", "Hall": "hallway", "Balcony": "balcony", "Garage": "garage",
             "Boiler_room": "storage", "Laundry": "laundry", "Dining Room": "dining_room",
             "Room": "other", "Aeration": "other"}
    boxes = {name: [[k, 0, k + 1, 4]] for k, name in enumerate(names)}
    plan = {"verts": [[0, 0], [len(names), 0], [len(names), 4], [0, 4]], "room_category": boxes}
    layout = import_houseexpo(write(tmp_path, plan), "names", None)
    order = sorted(layout.rooms, key=lambda r: Polygon(r.polygon).centroid.x)
    assert [r.type for r in order] == list(names.values())


def test_plan_without_rooms_imports_as_one_open_floor(tmp_path):
    layout = import_houseexpo(write(tmp_path, {"verts": TWO_ROOMS["verts"]}), "bare", None)
    assert layout.rooms == () and "no room_category" in layout.source
    assert layout.floor().area == pytest.approx(31.7)


def test_repaired_contour_says_so(tmp_path):
    # A square with a small loop crossing its top edge: make_valid keeps the square.
    verts = [[0, 0], [6, 0], [6, 4], [3.2, 4], [3.0, 4.2], [2.8, 4.0], [3.0, 3.8], [3.2, 4.2],
             [0, 4]]
    layout = import_houseexpo(write(tmp_path, {"verts": verts, "room_category": {}}), "r", None)
    assert "repaired" in layout.source
    assert layout.floor().is_valid and layout.floor().area == pytest.approx(24, abs=0.5)


@pytest.mark.parametrize("plan, fld, problem", [
    ({"room_category": {}}, "verts", "missing field"),
    ({"verts": [[0, 0], [1, 0]]}, "verts", "at least 3 points"),
    ({"verts": "0,0 1,0 1,1"}, "verts", "at least 3 points"),
    ({"verts": [[0, 0], [4, "a"], [4, 4]]}, r"verts\[1\]", "finite numbers"),
    ({"verts": [[0, 0], [4, 0, 1], [4, 4]]}, r"verts\[1\]", "finite numbers"),
    ('{"verts": [[0, 0], [4, NaN], [4, 4]]}', r"verts\[1\]", "finite numbers"),
    ({"verts": [[0, 0], [4e5, 0], [4, 4]]}, r"verts\[1\]", "finite numbers"),
    ({"verts": [[0, 0], [10**400, 0], [4, 4]]}, r"verts\[1\]", "finite numbers"),  # no float of it
    ({"verts": [[0, 0], [4, 4], [4, 0], [0, 4]]}, "verts", "crosses itself beyond repair"),
    ({"verts": [[0, 0], [1, 1], [2, 2]]}, "verts", "beyond repair|no area"),
    ({"verts": [[0, 0], [4, 0], [4, 4]], "room_category": [1]}, "room_category", "type -> boxes"),
    ({"verts": [[0, 0], [4, 0], [4, 4]], "room_category": {"Bedroom": [[0, 0, 1]]}},
     r"room_category\.Bedroom\[0\]", "box"),
    ({"verts": [[0, 0], [4, 0], [4, 4]], "room_category": {"Bedroom": [0, 0, 1, 1]}},
     r"room_category\.Bedroom\[0\]", "box"),
    ({"verts": [[0, 0], [4, 0], [4, 4]], "room_category": {"Bedroom": [[0, 0, 1, 1]] * 101}},
     "room_category", "101 room boxes, more than 100"),  # cut pair by pair: refused before the cost
])
def test_bad_files_name_the_file_and_field(tmp_path, plan, fld, problem):
    path = write(tmp_path, plan)
    with pytest.raises(InputError, match=problem) as caught:
        import_houseexpo(path, "bad", None)
    assert str(path) in str(caught.value)
    assert caught.value.field is not None
    assert re.fullmatch(fld, caught.value.field)


@pytest.mark.parametrize("content, problem",
                         [("{not json", "not valid JSON"), ("[1, 2]", "JSON object")])
def test_unreadable_files_are_input_errors(tmp_path, content, problem):
    with pytest.raises(InputError, match=problem):
        import_houseexpo(write(tmp_path, content), "bad", None)
    with pytest.raises(InputError, match="file not found"):
        import_houseexpo(tmp_path / "missing.json", "bad", None)


def test_a_piece_joining_boxes_that_do_not_meet_imports(tmp_path):
    """Floor shared by boxes a and b, which do not overlap, through others: no overlap of theirs to
    split at (it was a GEOSException, from a cut line at NaN)."""
    boxes = [[23.816, 1.418, 28.193, 4.335], [24.846, 1.022, 28.26, 5.688], [19.84, 0.827, 24.06, 2.93],
             [22.597, 0.539, 27.388, 2.556], [21.334, 2.922, 24.557, 6.898]]
    plan = {"id": "t", "verts": [[0, 0], [45, 0], [45, 45], [0, 45]], "room_category": {"bedroom": boxes}}
    layout = import_houseexpo(write(tmp_path, plan), "t", None)
    rooms = [Polygon(r.polygon) for r in layout.rooms]
    assert rooms and all(a.intersection(b).area < 1e-6 for a, b in itertools.combinations(rooms, 2))


@pytest.mark.parametrize("seed", [1, 13])
def test_generated_houses_survive_the_houseexpo_format(tmp_path, seed):
    """Any plan in the format works: a generated house written as HouseExpo (the free space as
    one contour with slit walls, rooms as padded bounding boxes) imports with the same floor."""
    house = generate_house(seed, "g", furnished=False)
    free = house.free_floor()
    assert isinstance(free, Polygon) and not free.interiors
    boxes: dict[str, list[list[float]]] = {}
    for room in house.rooms:
        x0, y0, x1, y1 = Polygon(room.polygon).bounds
        boxes.setdefault(room.type.title(), []).append([x0 - 0.05, y0 - 0.05, x1 + 0.05, y1 + 0.05])
    plan = {"id": f"g{seed}", "verts": [list(p) for p in free.exterior.coords[:-1]],
            "room_category": boxes}
    layout = import_houseexpo(write(tmp_path, plan), "g", furnish_seed=seed)
    assert layout.floor().area == pytest.approx(free.area, rel=1e-3)
    assert {r.type for r in layout.rooms} == {r.type for r in house.rooms}
    assert len(layout.rooms) >= len(house.rooms)
    polygons = [Polygon(r.polygon) for r in layout.rooms]
    for a, b in itertools.combinations(polygons, 2):
        assert a.intersection(b).area < 1e-6
    eroded = layout.free_floor().buffer(-0.1)
    assert isinstance(eroded, Polygon) and all(eroded.intersects(p) for p in polygons)
    assert layout.furniture
