"""Where the realistic style's fixtures go, in plan: windows in the outer walls (``depth_holes``),
a ceiling lamp in every room, screens on walls and contact shadows around furniture
(``photo_surfaces``). Positions and sizes only; ``world.mjcf`` draws them.

Nothing here blocks the agent. Windows are cut above a sill that keeps the full wall footprint
in the agent's height band; everything else is drawn as visual-only geoms that neither collide
nor count as obstacles (``geo_check`` skips them). Rates not taken from a source are our
assumptions, listed in docs/realistic-style.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.polygon import orient

from sgolam_cli.world.layout import Layout
from sgolam_cli.world.mjcf.materials import layout_rng

WINDOW_SILL, WINDOW_TOP = 0.9, 2.1  # [m] a usual window: its sill at table height, top at 2.1 m
WINDOW_WIDTH = (0.8, 1.6)  # [m]
WINDOW_SLOT = 3.0  # [m] of outer wall per possible window
WINDOW_RATE = 0.5  # share of slots that have one
WINDOW_MARGIN = 0.4  # [m] from corners and from interior walls meeting the outer wall
SCREEN_RATES = {"living_room": 0.9, "bedroom": 0.4, "office": 0.5}
SCREEN_WIDTH = (0.8, 1.3)  # [m], 16:9
SCREEN_CENTRE_Z = 1.15  # [m]
SCREEN_MIN_WALL = 1.6  # [m] of free wall face
SHADOW_REACH = 0.08  # [m] a contact shadow reaches this far around a piece of furniture


@dataclass(frozen=True)
class Window:
    """An opening of the outer wall from start to end along the boundary (the wall's inner face);
    outward is the unit normal pointing out of the house."""

    start: tuple[float, float]
    end: tuple[float, float]
    outward: tuple[float, float]


@dataclass(frozen=True)
class WallFace:
    """A stretch of wall surface seen from a room: its end points and the unit normal into the room."""

    start: tuple[float, float]
    end: tuple[float, float]
    normal: tuple[float, float]

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    def point(self, along: float, out: float) -> tuple[float, float]:
        """The point at `along` metres from start, `out` metres in front of the face."""
        ux, uy = ((self.end[0] - self.start[0]) / self.length, (self.end[1] - self.start[1]) / self.length)
        return (self.start[0] + ux * along + self.normal[0] * out,
                self.start[1] + uy * along + self.normal[1] * out)


@dataclass(frozen=True)
class Screen:
    """A television on a wall face: centre in plan [m] (on the face), facing along normal, width [m]."""

    centre: tuple[float, float]
    normal: tuple[float, float]
    width: float


def windows(layout: Layout) -> list[Window]:
    """Windows along the boundary: one possible per WINDOW_SLOT metres of each edge, each present
    with WINDOW_RATE, kept WINDOW_MARGIN from the edge's ends and from interior walls meeting it."""
    if layout.wall_height < WINDOW_TOP + 0.2:
        return []
    rng = layout_rng(layout, "windows")
    ends = np.array([p for w in layout.walls for p in (w.start, w.end)], float).reshape(-1, 2)
    found = []
    for face in _boundary_faces(layout):
        usable = face.length - 2 * WINDOW_MARGIN
        slots = int(usable // WINDOW_SLOT) if usable >= WINDOW_SLOT else int(usable >= WINDOW_WIDTH[0])
        for k in range(slots):
            present, width = rng.random() < WINDOW_RATE, rng.uniform(*WINDOW_WIDTH)
            slot = usable / slots
            width = min(width, slot - 0.2)
            centre = WINDOW_MARGIN + slot * (k + 0.5)
            lo, hi = centre - width / 2, centre + width / 2
            if present and width >= WINDOW_WIDTH[0] and not _walls_meet(face, ends, lo, hi, layout.wall_thickness):
                outward = (-face.normal[0], -face.normal[1])
                found.append(Window(face.point(lo, 0.0), face.point(hi, 0.0), outward))
    return found


def window_cuts(layout: Layout, openings: list[Window]) -> list[Polygon]:
    """Each window's opening across the outer wall, in plan: a rectangle from just inside the
    boundary to just beyond the wall's outer face."""
    reach = layout.wall_thickness + 0.01
    cuts = []
    for w in openings:
        (ax, ay), (bx, by), (nx, ny) = w.start, w.end, w.outward
        cuts.append(Polygon([(ax - nx * 0.01, ay - ny * 0.01), (bx - nx * 0.01, by - ny * 0.01),
                             (bx + nx * reach, by + ny * reach), (ax + nx * reach, ay + ny * reach)]))
    return cuts


def lamp_positions(layout: Layout) -> list[tuple[float, float]]:
    """Where each room's ceiling lamp hangs: its centroid, or a point inside when that is outside."""
    spots = []
    for room in layout.rooms:
        poly = Polygon(room.polygon)
        point = poly.centroid if poly.contains(poly.centroid) else poly.representative_point()
        spots.append((point.x, point.y))
    return spots


def screens(layout: Layout, openings: list[Window]) -> list[Screen]:
    """A television in some living rooms, bedrooms and offices (SCREEN_RATES), centred on the
    room's longest free wall face."""
    rng = layout_rng(layout, "screens")
    faces = _interior_faces(layout) + [f for f in _boundary_faces(layout) if not _has_window(f, openings)]
    placed = []
    for room in layout.rooms:
        present, width = rng.random() < SCREEN_RATES.get(room.type, 0.0), rng.uniform(*SCREEN_WIDTH)
        poly = Polygon(room.polygon)
        mine = [f for f in faces if f.length >= SCREEN_MIN_WALL and poly.contains(Point(f.point(f.length / 2, 0.25)))]
        if present and mine:
            face = max(mine, key=lambda f: f.length)
            placed.append(Screen(face.point(face.length / 2, 0.0), face.normal, min(width, face.length - 0.4)))
    return placed


def contact_shadows(layout: Layout) -> list[Polygon]:
    """The floor darkened around and under every piece of furniture, as disjoint polygons."""
    if not layout.furniture:
        return []
    reach = [Polygon(f.footprint).buffer(SHADOW_REACH, join_style="mitre") for f in layout.furniture]
    merged = shapely.union_all(reach).intersection(layout.floor())
    return [g for g in shapely.get_parts(merged) if isinstance(g, Polygon) and g.area > 1e-6]


def _boundary_faces(layout: Layout) -> list[WallFace]:
    """The inner face of the outer wall, edge by edge, normals pointing into the house."""
    ring = np.asarray(orient(layout.floor(), 1.0).exterior.coords, float)  # counter-clockwise
    faces = []
    for a, b in zip(ring[:-1], ring[1:]):
        d = b - a
        length = float(np.hypot(*d))
        if length > 1e-9:
            faces.append(WallFace((float(a[0]), float(a[1])), (float(b[0]), float(b[1])),
                                  (-d[1] / length, d[0] / length)))  # left = inside
    return faces


def _interior_faces(layout: Layout) -> list[WallFace]:
    """Both faces of every solid piece of every interior wall."""
    faces = []
    for wall in layout.walls:
        for a, b in wall.solid_pieces():
            d = np.subtract(b, a)
            length = float(np.hypot(*d))
            if length < 1e-9:
                continue
            n = (-d[1] / length, d[0] / length)
            for side in (1.0, -1.0):
                off = (n[0] * side * wall.thickness / 2, n[1] * side * wall.thickness / 2)
                faces.append(WallFace((a[0] + off[0], a[1] + off[1]), (b[0] + off[0], b[1] + off[1]),
                                      (n[0] * side, n[1] * side)))
    return faces


def _walls_meet(face: WallFace, ends: np.ndarray, lo: float, hi: float, thickness: float) -> bool:
    """Whether an interior wall's end point lies at the face within WINDOW_MARGIN of [lo, hi]."""
    if not len(ends):
        return False
    opening = LineString([face.point(lo, 0.0), face.point(hi, 0.0)])
    return bool((shapely.distance(opening, shapely.points(ends)) < thickness + WINDOW_MARGIN).any())


def _has_window(face: WallFace, openings: list[Window]) -> bool:
    segment = LineString([face.start, face.end])
    return any(segment.distance(Point((w.start[0] + w.end[0]) / 2, (w.start[1] + w.end[1]) / 2)) < 1e-6
               for w in openings)

