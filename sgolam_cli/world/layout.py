"""The room layout: a house as 2D polygons in metres, the source of every scene.

A layout's ``boundary`` is the floor: the region inside the outer walls. Outer walls are implied
(a shell of ``wall_thickness`` around the boundary); ``walls`` are the interior walls, straight
segments with door openings. A piece of furniture is an extruded footprint standing on the floor
or, in the realistic style, a set of parts (each its own footprint and z range: legs, a top, a
cabinet hung on the wall). What reaches into the agent's height band (BAND) blocks it, so
navigation, collisions and rendering all derive from these fields alone.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon, Polygon, box

from sgolam_cli.embodiment import AGENT_HEIGHT
from sgolam_cli.field_reader import REQUIRED, FieldReader, Wording, field_path, is_number, is_real
from sgolam_cli.json_files import read_json
from sgolam_cli.world.style import CLEAN, SceneStyle, style_from_dict

LAYOUT_VERSION = 1
ROOM_TYPES = (
    "living_room", "kitchen", "dining_room", "bedroom", "bathroom", "office", "hallway",
    "storage", "laundry", "garage", "balcony", "other",
)
# A solid blocks the agent iff it reaches into this band [m]: the body is AGENT_HEIGHT tall and
# rolls over anything lower than 2 cm (a rug). geo_check rasterises the same band.
BAND = (0.02, AGENT_HEIGHT)
# What a part is made of: the renderer's choice of texture, the furnisher's choice of colours.
PART_MATERIALS = ("wood", "fabric", "metal", "ceramic", "plastic", "screen", "leaf", "canvas", "carpet")


@dataclass(frozen=True)
class Door:
    """An opening in a wall. center: distance from the wall's start [m]; width [m]."""

    center: float
    width: float


@dataclass(frozen=True)
class Wall:
    """An interior wall from start to end (centre line) with door openings."""

    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float = 0.1
    doors: tuple[Door, ...] = ()

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    def solid_pieces(self) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """The wall's centre-line pieces between door openings, as (start, end) point pairs."""
        length = self.length
        cuts = sorted((d.center - d.width / 2, d.center + d.width / 2) for d in self.doors)
        pieces, pos = [], 0.0
        for lo, hi in cuts + [(length, length)]:
            if lo > pos + 1e-9:
                pieces.append((pos, lo))
            pos = max(pos, hi)
        a, b = np.asarray(self.start, float), np.asarray(self.end, float)
        u = (b - a) / length
        return [(tuple(a + u * s), tuple(a + u * e)) for s, e in pieces]

    def door_gaps(self) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """Each door opening as its (start, end) points along the centre line."""
        a, b = np.asarray(self.start, float), np.asarray(self.end, float)
        u = (b - a) / self.length
        return [(tuple(a + u * (d.center - d.width / 2)), tuple(a + u * (d.center + d.width / 2)))
                for d in self.doors]


@dataclass(frozen=True)
class Room:
    type: str
    polygon: tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class Part:
    """One solid of a piece: a footprint polygon [m] extruded from z_bottom to z_top [m], what it
    is made of (one of PART_MATERIALS) and its own RGB colour, or None for the piece's."""

    name: str
    footprint: tuple[tuple[float, float], ...]
    z_bottom: float
    z_top: float
    material: str
    color: tuple[float, float, float] | None = None

    def blocks(self) -> bool:
        return self.z_top > BAND[0] and self.z_bottom < BAND[1]


@dataclass(frozen=True)
class Furniture:
    """A piece of furniture: its outline polygon [m], height (its top) [m], RGB colour in [0, 1].

    Without parts it is the outline extruded from the floor to its height; with parts it is
    exactly its parts, each inside the outline.
    """

    type: str
    footprint: tuple[tuple[float, float], ...]
    height: float
    color: tuple[float, float, float]
    parts: tuple[Part, ...] = ()

    def band_footprint(self) -> Polygon | MultiPolygon:
        """What blocks the agent: the union of the solids that reach into BAND (empty if none)."""
        if not self.parts:
            return Polygon(self.footprint) if self.height > BAND[0] else Polygon()
        return shapely.union_all([Polygon(p.footprint) for p in self.parts if p.blocks()])


@dataclass(frozen=True)
class Layout:
    id: str
    boundary: tuple[tuple[float, float], ...]
    rooms: tuple[Room, ...] = ()
    walls: tuple[Wall, ...] = ()
    furniture: tuple[Furniture, ...] = ()
    wall_height: float = 2.5
    wall_thickness: float = 0.1
    source: str = ""
    style: SceneStyle = CLEAN  # how the scene was made (world/style.py); the MJCF writer reads it
    # Derived geometry; init=False so dataclasses.replace() starts a fresh cache.
    _cache: dict = field(default_factory=dict, init=False, compare=False, repr=False, hash=False)

    # --- geometry derived from the fields (cached: a layout is immutable) ---

    def floor(self) -> Polygon:
        """The region inside the outer walls."""
        if "floor" not in self._cache:
            self._cache["floor"] = Polygon(self.boundary)
        return self._cache["floor"]

    def wall_footprints(self) -> list[Polygon]:
        """Interior wall pieces (doors cut out) as rectangles."""
        return [LineString(p).buffer(w.thickness / 2, cap_style="flat")
                for w in self.walls for p in w.solid_pieces()]

    def outer_shell(self) -> Polygon | MultiPolygon:
        """The outer walls: a band of wall_thickness around the floor."""
        floor = self.floor()
        outer = floor.buffer(self.wall_thickness, join_style="mitre", mitre_limit=10.0)
        return outer.difference(floor)

    def obstacles(self) -> list[Polygon | MultiPolygon]:
        """Every static footprint inside the floor that blocks the agent: walls, and furniture
        as far as it reaches into the agent's height band."""
        furniture = [f.band_footprint() for f in self.furniture]
        return self.wall_footprints() + [f for f in furniture if not f.is_empty]

    def free_floor(self) -> Polygon | MultiPolygon:
        """Floor minus static obstacles (not yet inflated by the agent radius)."""
        if "free" not in self._cache:
            self._cache["free"] = self.floor().difference(shapely.union_all(self.obstacles()))
        return self._cache["free"]

    def bounds(self) -> tuple[float, float, float, float]:
        return self.floor().buffer(self.wall_thickness).bounds

    # --- JSON ---

    def to_dict(self) -> dict[str, Any]:
        r = lambda pts: [[round(float(x), 4), round(float(y), 4)] for x, y in pts]  # noqa: E731
        return {
            "version": LAYOUT_VERSION,
            "id": self.id,
            "source": self.source,
            "style": self.style.to_dict(),
            "wall_height": self.wall_height,
            "wall_thickness": self.wall_thickness,
            "boundary": r(self.boundary),
            "rooms": [{"type": rm.type, "polygon": r(rm.polygon)} for rm in self.rooms],
            "walls": [{"start": r([w.start])[0], "end": r([w.end])[0], "thickness": w.thickness,
                       "doors": [{"center": round(d.center, 4), "width": round(d.width, 4)}
                                 for d in w.doors]} for w in self.walls],
            "furniture": [_furniture_dict(f, r) for f in self.furniture],
        }

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n")

    @classmethod
    def from_dict(cls, data: Any, source: str = "<layout>") -> Layout:
        return _LayoutParser(source).layout(data)

    @classmethod
    def load(cls, path: str | Path) -> Layout:
        return cls.from_dict(read_json(path, fix="regenerate the scene"), source=str(path))


def _furniture_dict(piece: Furniture, r: Callable[[Any], list]) -> dict[str, Any]:
    """A piece as layout.json holds it; "parts" only when it has some (so older files stay as they were)."""
    doc = {"type": piece.type, "footprint": r(piece.footprint), "height": round(piece.height, 4),
           "color": [round(c, 4) for c in piece.color]}
    if piece.parts:
        doc["parts"] = [{"name": p.name, "material": p.material, "footprint": r(p.footprint),
                         "z_bottom": round(p.z_bottom, 4), "z_top": round(p.z_top, 4),
                         **({} if p.color is None else {"color": [round(c, 4) for c in p.color]})}
                        for p in piece.parts]
    return doc


# How a layout words its faults (the same wording since before the reader was shared).
LAYOUT_WORDING = Wording(wrong_type="expected {want}, got {got}", not_a_number="{number!s:.40} is outside [{lo}, {hi}]")


class _LayoutParser(FieldReader):
    """Validates a layout document, naming the field of every problem."""

    def __init__(self, source: str):
        super().__init__(source, LAYOUT_WORDING)

    def bounded(self, obj: dict, key: str, fld: str, lo: float, hi: float, default: Any = REQUIRED) -> float:
        """obj[key]: a number within [lo, hi] (default where it is not there)."""
        return self.number(self.get(obj, key, fld, (int, float), default), field_path(fld, key), lo, hi)

    def point(self, value: Any, fld: str) -> tuple[float, float]:
        if not isinstance(value, list) or len(value) != 2 or not all(map(is_real, value)):
            raise self.fail(fld, f"expected a point [x, y] in metres, got {value!r}")
        if not all(is_number(v, -1e4, 1e4) for v in value):
            raise self.fail(fld, f"coordinates {value!r:.80} are not finite metres within 10 km")
        return float(value[0]), float(value[1])

    def polygon(self, value: Any, fld: str) -> tuple[tuple[float, float], ...]:
        if not isinstance(value, list) or len(value) < 3:
            raise self.fail(fld, "expected a polygon: a list of at least 3 points [x, y]")
        pts = tuple(self.point(p, f"{fld}[{i}]") for i, p in enumerate(value))
        poly = Polygon(pts)
        if not poly.is_valid or poly.area <= 1e-6:
            reason = shapely.is_valid_reason(poly) if not poly.is_valid else "zero area"
            raise self.fail(fld, f"not a simple polygon ({reason})",
                            fix="list the outline once, without crossing edges")
        return pts

    def layout(self, data: Any) -> Layout:
        if not isinstance(data, dict):
            raise self.fail("", "expected a JSON object (a layout)")
        version = self.get(data, "version", "", int, LAYOUT_VERSION)
        if version != LAYOUT_VERSION:
            raise self.fail("version", f"unsupported layout version {version}",
                            fix=f"this tool reads version {LAYOUT_VERSION}")
        layout_id = self.get(data, "id", "", str)
        boundary = self.polygon(self.get(data, "boundary", "", list), "boundary")
        floor = Polygon(boundary)
        thickness = self.bounded(data, "wall_thickness", "", 0.01, 1.0, 0.1)
        rooms = []
        for i, r in enumerate(self.get(data, "rooms", "", list, [])):
            fld = f"rooms[{i}]"
            if not isinstance(r, dict):
                raise self.fail(fld, "expected an object with type and polygon")
            rtype = self.one_of(r, "type", fld, ROOM_TYPES, "room type")
            rooms.append(Room(rtype, self.polygon(self.get(r, "polygon", fld, list), f"{fld}.polygon")))
        walls = []
        for i, w in enumerate(self.get(data, "walls", "", list, [])):
            fld = f"walls[{i}]"
            if not isinstance(w, dict):
                raise self.fail(fld, "expected an object with start, end, thickness, doors")
            start = self.point(self.get(w, "start", fld, list), f"{fld}.start")
            end = self.point(self.get(w, "end", fld, list), f"{fld}.end")
            length = math.dist(start, end)
            if length < 0.05:
                raise self.fail(fld, f"wall is {length:.3f} m long", fix="walls must be at least 5 cm")
            doors = []
            for j, d in enumerate(self.get(w, "doors", fld, list, [])):
                dfld = f"{fld}.doors[{j}]"
                if not isinstance(d, dict):
                    raise self.fail(dfld, "expected an object with center and width")
                width = self.bounded(d, "width", dfld, 0.3, 5.0)
                center = self.bounded(d, "center", dfld, width / 2, length - width / 2)
                doors.append(Door(center, width))
            walls.append(Wall(start, end, self.bounded(w, "thickness", fld, 0.01, 1.0, 0.1), tuple(doors)))
        wall_height = self.bounded(data, "wall_height", "", 1.6, 10.0, 2.5)
        furniture = [self.furniture(f, f"furniture[{i}]", floor, wall_height)
                     for i, f in enumerate(self.get(data, "furniture", "", list, []))]
        return Layout(
            id=layout_id, boundary=boundary, rooms=tuple(rooms), walls=tuple(walls),
            furniture=tuple(furniture), wall_height=wall_height,
            wall_thickness=thickness, source=self.get(data, "source", "", str, ""),
            style=style_from_dict(data["style"], self.source) if "style" in data else CLEAN,
        )

    def color(self, obj: dict, fld: str) -> tuple[float, float, float]:
        color = self.get(obj, "color", fld, list)
        if len(color) != 3 or not all(is_number(c, 0, 1) for c in color):
            raise self.fail(f"{fld}.color", f"expected [r, g, b] in [0, 1], got {color!r}")
        return tuple(float(c) for c in color)

    def furniture(self, f: Any, fld: str, floor: Polygon, wall_height: float) -> Furniture:
        if not isinstance(f, dict):
            raise self.fail(fld, "expected an object with type, footprint, height, color")
        footprint = self.polygon(self.get(f, "footprint", fld, list), f"{fld}.footprint")
        if not floor.buffer(1e-6).contains(Polygon(footprint)):
            raise self.fail(f"{fld}.footprint", "furniture reaches outside the boundary",
                            fix="move it inside the floor")
        height = self.bounded(f, "height", fld, 0.001, 3.0)
        piece = Furniture(self.get(f, "type", fld, str), footprint, height, self.color(f, fld))
        if "parts" not in f:
            return piece
        parts = self.get(f, "parts", fld, list)
        if not parts:
            raise self.fail(f"{fld}.parts", "expected a non-empty list of parts",
                            fix="leave out 'parts' for a piece that is its footprint extruded to its height")
        outline = Polygon(footprint).buffer(1e-3)  # JSON rounds coordinates to 0.1 mm
        parts = tuple(self.part(p, f"{fld}.parts[{j}]", outline, wall_height) for j, p in enumerate(parts))
        top = max(p.z_top for p in parts)
        if abs(top - height) > 1e-3:
            raise self.fail(f"{fld}.height", f"{height} is not the top of its highest part ({top})",
                            fix="set height to the largest z_top of the parts")
        return Furniture(piece.type, footprint, height, piece.color, parts)

    def part(self, p: Any, fld: str, outline: Polygon, wall_height: float) -> Part:
        if not isinstance(p, dict):
            raise self.fail(fld, "expected an object with name, material, footprint, z_bottom, z_top")
        material = self.one_of(p, "material", fld, PART_MATERIALS, "material")
        footprint = self.polygon(self.get(p, "footprint", fld, list), f"{fld}.footprint")
        if not outline.contains(Polygon(footprint)):
            raise self.fail(f"{fld}.footprint", "the part reaches outside its piece's footprint",
                            fix="make the piece's footprint the outline of all its parts")
        z_bottom = self.bounded(p, "z_bottom", fld, 0.0, wall_height)
        z_top = self.bounded(p, "z_top", fld, 0.0, wall_height)
        if z_top < z_bottom + 1e-3:
            raise self.fail(f"{fld}.z_top", f"{z_top} is not above z_bottom {z_bottom}")
        return Part(self.get(p, "name", fld, str), footprint, z_bottom, z_top, material,
                    self.color(p, fld) if "color" in p else None)


def polygonal_part(geometry: shapely.Geometry) -> MultiPolygon:
    """The polygons of a geometry, dropping the stray lines and points an intersection can add."""
    return MultiPolygon([g for g in shapely.get_parts(geometry) if isinstance(g, Polygon)])


def rectangle(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    """An axis-aligned rectangle as a counter-clockwise polygon."""
    return tuple(tuple(p) for p in box(x0, y0, x1, y1).exterior.coords[:-1])
