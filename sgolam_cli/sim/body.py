"""The agent's kinematic body: a disc of radius 0.1 m that moves in straight lines and stops at
the first contact, with no sliding (the MultiON motion rule).

The first contact is exact: moving a disc of radius r along a ray until it touches a polygon is
the same as moving its centre until it enters the polygon's Minkowski sum with the disc, whose
boundary is made of the polygon's edges offset by r and circles of radius r about its vertices.
So the contact distance is the smallest entry distance of the ray over every offset edge and
every vertex circle (and over circles of radius R + r about cylinders), computed in closed form
and vectorised with numpy.

Prefilter: a uniform grid whose every cell lists the edges and circles that a centre in it can
touch within ``reach``, so a move of at most ``reach`` from a point needs only that point's cell (one dict look-up,
no concatenation, once the cell was visited); longer moves test everything.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from sgolam_cli.embodiment import AGENT_RADIUS
from sgolam_cli.world.layout import Layout

STEP_DISTANCE = 0.25  # [m]
BACK_OFF = 1e-6  # [m] a blocked move stops this much before the contact, strictly free
GRID_CELL = 0.5  # [m] prefilter cell size


class _Candidates:
    """Edges and circles of one region, laid out for the closed-form tests.

    Edges: ``frames`` stacks each edge's unit direction e and right normal n as rows 2i, 2i + 1,
    ``offsets`` holds (e . a, n . a) for its start a, and ``lengths`` its length. Circles:
    ``centres``, and ``c_bias`` = |centre|^2 - radius^2.
    """

    __slots__ = ("frames", "offsets", "lengths", "centres", "c_bias")

    def __init__(self, a: np.ndarray, b: np.ndarray, centres: np.ndarray, radii: np.ndarray):
        length = np.linalg.norm(b - a, axis=1)
        e = (b - a) / length[:, None]
        n = np.column_stack([e[:, 1], -e[:, 0]])
        self.frames = np.stack([e, n], axis=1).reshape(-1, 2)
        self.offsets = np.column_stack([np.einsum("ij,ij->i", e, a), np.einsum("ij,ij->i", n, a)])
        self.lengths = length
        self.centres = centres.reshape(-1, 2)
        self.c_bias = np.einsum("ij,ij->i", self.centres, self.centres) - np.square(radii)


class KinematicBody:
    """Straight-line motion of a disc among static polygons and movable cylinders.

    Args:
        obstacles: static footprints (shapely Polygons or MultiPolygons; holes are allowed, as in
            the outer wall shell). Overlaps between them are fine.
        radius: the body's radius [m].
        reach: longest move [m] served by the grid prefilter; longer ones test every obstacle.
    """

    def __init__(self, obstacles: Iterable[Polygon | MultiPolygon], radius: float = AGENT_RADIUS,
                 reach: float = STEP_DISTANCE):
        if radius <= 0:
            raise ValueError(f"radius must be positive, got {radius}")
        self.radius, self.reach = float(radius), float(reach)
        polygons = [p for g in obstacles for p in shapely.get_parts(g) if not p.is_empty]
        starts, ends = [np.zeros((0, 2))], [np.zeros((0, 2))]
        for poly in polygons:
            for ring in [poly.exterior, *poly.interiors]:
                pts = np.asarray(ring.coords, float)
                starts.append(pts[:-1])
                ends.append(pts[1:])
        a, b = np.concatenate(starts), np.concatenate(ends)
        keep = np.linalg.norm(b - a, axis=1) > 1e-12
        self._a, self._b = a[keep], b[keep]
        self._verts = np.unique(self._a, axis=0)
        self._union = shapely.union_all(polygons) if polygons else Polygon()
        shapely.prepare(self._union)
        self._cylinders = np.zeros((0, 3))
        pts = np.concatenate([self._a, self._b, np.zeros((1, 2))])
        self._origin = pts.min(axis=0) - 1.0
        self._build_cells()

    # --- the prefilter grid ---

    def _cell_of(self, x: float, y: float) -> tuple[int, int]:
        return (math.floor((x - self._origin[0]) / GRID_CELL),
                math.floor((y - self._origin[1]) / GRID_CELL))

    def _cell_span(self, lo: np.ndarray, hi: np.ndarray) -> list[tuple[int, int]]:
        """Cells from which a move of at most reach can touch the box [lo, hi].

        The box must already be grown by the body's radius (the region where its centre touches).
        """
        grow = self.reach
        i0, j0 = self._cell_of(lo[0] - grow, lo[1] - grow)
        i1, j1 = self._cell_of(hi[0] + grow, hi[1] + grow)
        return [(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]

    def _build_cells(self) -> None:
        """Indexes edges and vertex circles by the cells that can reach them."""
        r = self.radius
        self._edge_cells: dict[tuple[int, int], list[int]] = {}
        for k, (a, b) in enumerate(zip(self._a, self._b)):
            for cell in self._cell_span(np.minimum(a, b) - r, np.maximum(a, b) + r):
                self._edge_cells.setdefault(cell, []).append(k)
        self._vertex_cells: dict[tuple[int, int], list[int]] = {}
        for k, v in enumerate(self._verts):
            for cell in self._cell_span(v - r, v + r):
                self._vertex_cells.setdefault(cell, []).append(k)
        self._cylinder_cells: dict[tuple[int, int], list[int]] = {}
        self._cells: dict[tuple[int, int], _Candidates] = {}  # laid out when first visited
        self._everything = self._candidates(range(len(self._a)), range(len(self._verts)),
                                            range(len(self._cylinders)))
        self._nothing = self._candidates([], [], [])

    def _candidates(self, edges: Iterable[int], vertices: Iterable[int],
                    cylinders: Iterable[int]) -> _Candidates:
        edges, vertices, cylinders = list(edges), list(vertices), list(cylinders)
        cyl = self._cylinders[cylinders].reshape(-1, 3)
        centres = np.concatenate([self._verts[vertices].reshape(-1, 2), cyl[:, :2]])
        radii = np.concatenate([np.full(len(vertices), self.radius), cyl[:, 2] + self.radius])
        return _Candidates(self._a[edges].reshape(-1, 2), self._b[edges].reshape(-1, 2),
                           centres, radii)

    def _cell_candidates(self, cell: tuple[int, int]) -> _Candidates:
        """A cell's candidates, laid out on its first visit: an episode visits a few of a
        house's thousand cells, and laying them all out took most of a scene's body start."""
        found = self._cells.get(cell)
        if found is None:
            lists = [index.get(cell, []) for index in (self._edge_cells, self._vertex_cells,
                                                       self._cylinder_cells)]
            found = self._cells[cell] = self._candidates(*lists) if any(lists) else self._nothing
        return found

    def set_cylinders(self, cylinders: Sequence[tuple[float, float, float]]) -> None:
        """Sets the movable round obstacles: (x, y, radius) [m] each; replaces the previous ones."""
        self._cylinders = np.asarray(cylinders, float).reshape(-1, 3)
        stale = set(self._cylinder_cells)
        self._cylinder_cells = {}
        for k, (x, y, rad) in enumerate(self._cylinders):
            grow = rad + self.radius
            for cell in self._cell_span(np.array([x - grow, y - grow]),
                                        np.array([x + grow, y + grow])):
                self._cylinder_cells.setdefault(cell, []).append(k)
        for cell in stale | set(self._cylinder_cells):
            self._cells.pop(cell, None)  # laid out again, with the new cylinders, when visited
        self._everything = self._candidates(range(len(self._a)), range(len(self._verts)),
                                            range(len(self._cylinders)))

    # --- queries ---

    def clearance(self, pos: tuple[float, float]) -> float:
        """Distance [m] from pos to the nearest obstacle (0 inside one)."""
        x, y = float(pos[0]), float(pos[1])
        if shapely.intersects_xy(self._union, x, y):
            return 0.0
        p = np.array([x, y])
        best = math.inf
        if len(self._a):
            d = self._b - self._a
            s = np.clip(np.einsum("ij,ij->i", p - self._a, d) / np.einsum("ij,ij->i", d, d), 0, 1)
            best = float(np.min(np.linalg.norm(p - self._a - s[:, None] * d, axis=1)))
        if len(self._cylinders):
            gaps = np.hypot(*(self._cylinders[:, :2] - p).T) - self._cylinders[:, 2]
            best = min(best, float(gaps.min()))
        return max(best, 0.0)

    def is_free(self, pos: tuple[float, float]) -> bool:
        """True if the body fits at pos: every obstacle is at least radius away."""
        return self.clearance(pos) >= self.radius

    def contact_distance(self, pos: tuple[float, float], yaw: float, distance: float) -> float:
        """How far [m] the body can move from pos along yaw before touching an obstacle.

        Returns a value in [0, distance], or math.inf if nothing is touched within distance.
        A body already touching (or overlapping) an obstacle gets 0 if it moves towards it.
        """
        px, py = float(pos[0]), float(pos[1])
        ux, uy = math.cos(yaw), math.sin(yaw)
        if distance <= self.reach:
            cand = self._cell_candidates(self._cell_of(px, py))
        else:
            cand = self._everything
        pu = np.array([[px, ux], [py, uy]])
        t = min(self._edges_entry(cand, pu), self._circles_entry(cand, pu, px * ux + py * uy,
                                                                  px * px + py * py))
        return t if t <= distance else math.inf

    def move_forward(self, pos: tuple[float, float], yaw: float, distance: float = STEP_DISTANCE,
                     ) -> tuple[tuple[float, float], float, bool]:
        """Moves along the heading; a blocked move stops just before the first contact.

        Args:
            pos: start position [m]; should be free (see is_free).
            yaw: heading [rad], counter-clockwise from +x.
            distance: how far to try to move [m].

        Returns:
            (new position [m], distance actually moved [m], whether the move was blocked).
        """
        t = self.contact_distance(pos, yaw, distance)
        collided = t <= distance
        moved = max(0.0, t - BACK_OFF) if collided else float(distance)
        new = (float(pos[0]) + moved * math.cos(yaw), float(pos[1]) + moved * math.sin(yaw))
        return new, moved, collided

    # --- closed-form entry distances ---

    def _edges_entry(self, cand: _Candidates, pu: np.ndarray) -> float:
        """First t >= 0 at which p + t u comes within r of an edge through its long side.

        In the edge's frame (s along it, h across), the side band is |h| <= r, 0 <= s <= length.
        The centre reaches the nearer offset line h = +-r at t = (+-r - h0) / uh when it moves
        towards it; from inside the band that t is negative and the contact is now (t = 0).
        Ends of the band are the vertex circles' business.
        """
        if not len(cand.lengths):
            return math.inf
        x = cand.frames @ pu  # rows (e . p, e . u), (n . p, n . u) per edge
        s0 = x[0::2, 0] - cand.offsets[:, 0]
        h0 = x[1::2, 0] - cand.offsets[:, 1]
        us, uh = x[0::2, 1], x[1::2, 1]
        side = np.copysign(self.radius, h0)
        towards = side * uh < 0
        t = np.maximum((side - h0) / np.where(towards, uh, 1.0), 0.0)
        s = s0 + t * us
        hit = towards & (s >= 0) & (s <= cand.lengths)
        return float(np.where(hit, t, math.inf).min())

    @staticmethod
    def _circles_entry(cand: _Candidates, pu: np.ndarray, pdotu: float, pdotp: float) -> float:
        """First t >= 0 at which p + t u enters a circle (0 if inside and moving closer)."""
        if not len(cand.c_bias):
            return math.inf
        x = cand.centres @ pu  # (centre . p, centre . u)
        b = pdotu - x[:, 1]  # (p - centre) . u, negative when moving closer
        c = pdotp - 2 * x[:, 0] + cand.c_bias  # |p - centre|^2 - radius^2
        disc = b * b - c
        hit = (b < 0) & (disc > 0)
        t = np.maximum(-b - np.sqrt(np.where(hit, disc, 0.0)), 0.0)
        return float(np.where(hit, t, math.inf).min())


def layout_body(layout: Layout, radius: float = AGENT_RADIUS) -> KinematicBody:
    """The body among a layout's static obstacles: the outer wall shell, interior walls, furniture."""
    return KinematicBody([layout.outer_shell(), *layout.obstacles()], radius)
