"""Importer of HouseExpo floor plans (T. Li et al., "HouseExpo: A Large-scale 2D Indoor Layout
Dataset for Learning-based Algorithms on Mobile Robots", IROS 2020).

A HouseExpo plan is JSON: ``verts``, one closed contour of the whole free space in metres, in
which interior walls show as thin slits (about 0.1 m), and ``room_category``, a room type ->
list of axis-aligned boxes ``[x1, y1, x2, y2]`` that may overlap each other and exceed the
contour. The contour becomes the layout's boundary (so the slits stay walls, and ``walls`` is
empty); each box cut to the floor becomes a room, with overlaps given to one room only.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon, box
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import is_number
from sgolam_cli.json_files import read_json
from sgolam_cli.world.houses.furnish import furnish
from sgolam_cli.world.layout import Layout, Room, polygonal_part
from sgolam_cli.world.style import CLEAN, SceneStyle

SIMPLIFY = 0.01  # [m]: removes the 1 cm staircase of the contour, far below the 0.1 m slits
MIN_ROOM_AREA = 1.0  # smaller room pieces are slivers of a box beyond a wall [m^2]
SLIVER = 0.05  # half the width of the thinnest room part kept [m]
MAIN_SHARE = 0.8  # a repaired contour must keep this share of its area in one piece
# Rooms are cut pair by pair (quadratic: 100 boxes take about a second); HouseExpo's plans hold
# a few to a few dozen rooms.
MAX_BOXES = 100

# HouseExpo (SUNCG) room names onto ours; anything else is "other".
_ROOM_TYPE = {
    "living_room": "living_room", "lounge": "living_room", "family_room": "living_room",
    "kitchen": "kitchen", "dining_room": "dining_room",
    "bedroom": "bedroom", "child_room": "bedroom", "guest_room": "bedroom",
    "bathroom": "bathroom", "toilet": "bathroom", "restroom": "bathroom",
    "office": "office", "study": "office", "library": "office",
    "hallway": "hallway", "hall": "hallway", "corridor": "hallway", "lobby": "hallway",
    "entryway": "hallway", "entrance": "hallway", "stairs": "hallway",
    "storage": "storage", "wardrobe": "storage", "closet": "storage", "boiler_room": "storage",
    "laundry": "laundry", "laundry_room": "laundry",
    "garage": "garage",
    "balcony": "balcony", "terrace": "balcony", "loggia": "balcony", "patio": "balcony",
}


def import_houseexpo(path: str | Path, scene_id: str, furnish_seed: int | None = None, *,
                     style: SceneStyle = CLEAN) -> Layout:
    """Returns the layout of one HouseExpo plan, furnished if a seed is given.

    Args:
        path: the plan's JSON file.
        scene_id: the layout's id.
        furnish_seed: seed for ``furnish.furnish``; None leaves the plan empty as drawn.
        style: the scene style the layout carries, for the furnisher and the MJCF writer. A real
            plan keeps its own size and walls, so ``matterport_scale`` changes nothing here.

    Raises:
        InputError: the file is missing or not JSON, or a field is absent or malformed
            (``verts``, ``room_category``), naming the file and the field.
    """
    path = Path(path)
    data = read_json(path, fix="pass a HouseExpo .json plan")
    if not isinstance(data, dict):
        raise InputError(path, f"expected a JSON object, got {type(data).__name__}",
                         fix="pass a HouseExpo .json plan")
    floor, notes = _floor(path, data)
    if "room_category" not in data:
        notes.append("no room_category, so no rooms")
    rooms = _rooms(floor, _boxes(path, data))
    source = f"houseexpo {data.get('id', '?')} ({path.name})" + "".join(f"; {n}" for n in notes)
    layout = Layout(id=scene_id, boundary=tuple(floor.exterior.coords[:-1]), rooms=tuple(rooms),
                    source=source, style=style)
    if furnish_seed is None:
        return layout
    return replace(layout, furniture=tuple(furnish(layout, np.random.default_rng(furnish_seed))),
                   source=f"{source}; furnished with seed {furnish_seed}")


def _number(value: Any) -> float | None:
    """The value as a float, or None unless it is a finite number of metres within 10 km."""
    return float(value) if is_number(value, -1e4, 1e4) else None


def _floor(path: Path, data: dict) -> tuple[Polygon, list[str]]:
    """The cleaned free-space contour (counter-clockwise), and notes on any repair made."""
    if "verts" not in data:
        raise InputError(path, "missing field", field="verts",
                         fix="a HouseExpo plan lists its free-space contour: verts [[x, y], ...]")
    verts = data["verts"]
    if not isinstance(verts, list) or len(verts) < 3:
        raise InputError(path, "expected a contour of at least 3 points [x, y]", field="verts")
    points = []
    for i, p in enumerate(verts):
        xy = [_number(v) for v in p] if isinstance(p, list) and len(p) == 2 else [None]
        if None in xy:
            raise InputError(path, f"expected a point [x, y] of finite numbers, got {p!r}",
                             fix="coordinates are metres, within 10 km of the origin",
                             field=f"verts[{i}]")
        points.append(xy)
    notes = []
    raw = Polygon(points)
    if not raw.is_valid:
        reason = shapely.is_valid_reason(raw)
        pieces = [g for g in shapely.get_parts(shapely.make_valid(raw)) if isinstance(g, Polygon)]
        total = sum(g.area for g in pieces)
        raw = max(pieces, key=lambda g: g.area, default=Polygon())
        if raw.is_empty or raw.area < MAIN_SHARE * total:
            raise InputError(path, f"the contour crosses itself beyond repair ({reason})",
                             field="verts", fix="list the free-space outline once, uncrossed")
        notes.append(f"contour repaired ({reason}), largest of {len(pieces)} pieces kept")
    if raw.interiors:  # a layout boundary is one ring; a hole here is a repair artefact
        notes.append(f"{len(raw.interiors)} holes of the repaired contour filled")
        raw = Polygon(raw.exterior)
    if raw.area <= 0:
        raise InputError(path, "the contour encloses no area", field="verts")
    floor = raw.simplify(SIMPLIFY, preserve_topology=True)
    if not isinstance(floor, Polygon) or not floor.is_valid or floor.interiors:
        floor = raw  # simplifying must never change the topology; keep the contour as drawn
    return orient(shapely.remove_repeated_points(floor), 1.0), notes


def _boxes(path: Path, data: dict) -> list[tuple[str, Polygon]]:
    """Each room box as (our room type, box), in file order."""
    categories = data.get("room_category", {})
    if not isinstance(categories, dict):
        raise InputError(path, f"expected an object of room type -> boxes, got "
                         f"{type(categories).__name__}", field="room_category")
    boxes = []
    for name, entries in categories.items():
        room_type = _ROOM_TYPE.get(str(name).strip().lower().replace(" ", "_").replace("-", "_"),
                                   "other")
        if not isinstance(entries, list):
            raise InputError(path, "expected a list of boxes [x1, y1, x2, y2]",
                             field=f"room_category.{name}")
        for k, entry in enumerate(entries):
            is_box = isinstance(entry, list) and len(entry) == 4
            xy = [_number(v) for v in entry] if is_box else [None]
            if None in xy:
                raise InputError(path, f"expected a box [x1, y1, x2, y2] of finite numbers, got "
                                 f"{entry!r}", field=f"room_category.{name}[{k}]")
            x1, y1, x2, y2 = xy
            boxes.append((room_type, box(min(x1, x2), min(y1, y2), max(x1, x2), max(y1, y2))))
    if len(boxes) > MAX_BOXES:
        raise InputError(path, f"{len(boxes)} room boxes, more than {MAX_BOXES}", field="room_category",
                         fix=f"a house plan has at most {MAX_BOXES} rooms; split the plan")
    return boxes


def _rooms(floor: Polygon, boxes: list[tuple[str, Polygon]]) -> list[Room]:
    """Rooms as the boxes cut to the floor, each bit of floor in at most one room.

    Floor covered by several boxes goes first to a box with no floor of its own (a room drawn
    inside another), else to the room whose own floor it borders longest (why: adjacent boxes
    overlap by a wall and more, and the longer border is the room it opens into). When two
    rooms border it about equally, it is split at the middle of their boxes' overlap.
    """
    shapely.prepare(floor)
    cut = [polygonal_part(floor.intersection(b)) for _, b in boxes]
    own = [cut[k].difference(shapely.union_all([b for m, (_, b) in enumerate(boxes) if m != k]))
           for k in range(len(boxes))]
    shared = shapely.union_all([cut[a].intersection(cut[b]) for a in range(len(cut))
                                for b in range(a + 1, len(cut))])
    extra: list[list[BaseGeometry]] = [[] for _ in boxes]
    for piece in shapely.get_parts(polygonal_part(shared)):
        holders = [k for k in range(len(boxes)) if cut[k].intersection(piece).area > 1e-9]
        nested = sorted((k for k in holders if own[k].area < 1e-9), key=lambda k: boxes[k][1].area)
        border = {k: piece.boundary.intersection(own[k].buffer(1e-6)).length for k in holders}
        ranked = nested + sorted((k for k in holders if k not in nested),
                                 key=lambda k: (-border[k], boxes[k][1].area))
        shares = [(piece, ranked)]
        # (a piece can join two boxes that do not meet, through a third: they have no overlap to cut at)
        if not nested and len(ranked) > 1 and border[ranked[1]] > border[ranked[0]] / 2 \
                and boxes[ranked[0]][1].intersects(boxes[ranked[1]][1]):
            first, second = _split_between(piece, boxes[ranked[0]][1], boxes[ranked[1]][1])
            shares = [(first, ranked), (second, [ranked[1], ranked[0], *ranked[2:]])]
        for part, order in shares:
            for k in order:  # each room takes what its box covers of what is left
                take = part.intersection(cut[k])
                extra[k].append(take)
                part = part.difference(take)
    rooms = []
    for (room_type, _), mine, more in zip(boxes, own, extra):
        region = shapely.union_all([mine, *more])
        # An opening drops slivers thinner than 2 * SLIVER (a box poking past a wall).
        region = region.buffer(-SLIVER, join_style="mitre").buffer(SLIVER, join_style="mitre")
        for part in shapely.get_parts(polygonal_part(region.intersection(floor))):
            if part.area >= MIN_ROOM_AREA:
                outline = orient(Polygon(part.exterior), 1.0).simplify(0.001)
                rooms.append(Room(room_type, tuple(outline.exterior.coords[:-1])))
    return rooms


def _split_between(piece: Polygon, a: Polygon, b: Polygon) -> tuple[BaseGeometry, BaseGeometry]:
    """The piece cut at the middle line of boxes a and b's overlap: (a's side, b's side)."""
    x0, y0, x1, y1 = a.intersection(b).bounds
    far = 1e4
    if x1 - x0 <= y1 - y0:  # side by side: the overlap is a tall strip, cut it vertically
        mid = (x0 + x1) / 2
        side = box(-far, -far, mid, far) if a.centroid.x < mid else box(mid, -far, far, far)
    else:
        mid = (y0 + y1) / 2
        side = box(-far, -far, far, mid) if a.centroid.y < mid else box(-far, mid, far, far)
    return piece.intersection(side), piece.difference(side)
