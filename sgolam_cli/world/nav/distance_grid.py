"""Geodesic distance to one target on a fine grid, for the many queries of a shaping reward.

An exact query (``NavigationMap.distance_field``) tests visibility against the region and costs
1-3 ms; a reward asks one at every step. Here the distance is filled once on a grid of
``GRID_SPACING`` by fast marching (scikit-fmm, second order) and a query interpolates the grid
nodes around the point (bilinear, over the nodes that lie in the region), in microseconds.

The grid's nodes are those whose centre lies in the navigable region: the static region once
per scene (:class:`FloorRaster`), less each episode's cylinders (the disc of the cylinder's
radius plus the agent radius) per target. The march starts from the exact Euclidean distance
on a small disc about the target that lies in free space, so the values grow from the target
without the error of a point source.

Fast marching overestimates a little (its paths follow the grid and round the corners): the
error against the exact query, measured by ``benchmarks/distance_grid_error.py`` on the shipped
scenes, is in docs/guide.md. A query where no grid node around the point is in the region
(a gap narrower than the grid, a point off the region) gives NaN, for the caller to ask the
exact query; a point the target cannot be reached from gives inf, as the exact query does.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
import skfmm

from sgolam_cli.world.nav.navigation import Disc, NavigationMap

GRID_SPACING = 0.025  # [m]: a tenth of a step; a grid fills in 66 ms (median) in the shipped houses
SOURCE_RADIUS = 0.3  # [m]: the largest disc about the target given exact distances to start from


class FloorRaster:
    """Which nodes of a regular grid lie in a navigation map's region (built once per scene).

    Node (j, i) is at ``origin + spacing * (i, j)``; the grid has a ring of outside nodes all round.
    """

    def __init__(self, nav: NavigationMap, spacing: float = GRID_SPACING):
        self.nav, self.spacing = nav, spacing
        x0, y0, x1, y1 = nav.region.bounds if not nav.region.is_empty else (0.0, 0.0, 0.0, 0.0)
        self.origin = (x0 - spacing, y0 - spacing)
        self.xs = self.origin[0] + spacing * np.arange(math.ceil((x1 - x0) / spacing) + 3)
        self.ys = self.origin[1] + spacing * np.arange(math.ceil((y1 - y0) / spacing) + 3)
        self.inside = shapely.intersects_xy(nav.region, self.xs[None, :], self.ys[:, None])  # boundary included

    def free_of(self, discs: tuple[Disc, ...]) -> np.ndarray:
        """The region's nodes that no cylinder's inflated disc covers."""
        free = self.inside.copy()
        for d in discs:
            reach = d.radius + self.nav.agent_radius
            cols = self._span(self.xs, d.x, reach)
            rows = self._span(self.ys, d.y, reach)
            dx, dy = self.xs[cols] - d.x, self.ys[rows] - d.y
            free[rows, cols] &= np.hypot(dx[None, :], dy[:, None]) >= reach
        return free

    @staticmethod
    def _span(axis: np.ndarray, centre: float, reach: float) -> slice:
        return slice(int(np.searchsorted(axis, centre - reach)), int(np.searchsorted(axis, centre + reach, "right")))

    def distance_grid(self, target, discs: tuple[Disc, ...] = ()) -> DistanceGrid:
        """The geodesic distance to target, around the cylinders discs, at every node."""
        free = self.free_of(discs)
        values = np.where(free, np.inf, np.nan)  # inf: not reached from the target
        target = self.nav.snap(target, discs)
        if target is not None and free.any():
            rho = np.hypot(self.xs[None, :] - target[0], self.ys[:, None] - target[1])
            clearance = rho[~free].min() - self.spacing  # to the nearest outside node, less a cell
            # The start disc lies in free space, and holds at least the node nearest the target.
            radius = max(min(SOURCE_RADIUS, 0.9 * clearance), 1.01 * rho[free].min())
            marched = skfmm.distance(np.ma.MaskedArray(rho - radius, ~free), dx=self.spacing, order=2)
            reached = ~np.ma.getmaskarray(marched)
            values[reached] = np.ma.getdata(marched)[reached] + radius
        return DistanceGrid(self.origin, self.spacing, values.astype(np.float32))


class DistanceGrid:
    """Distances at the nodes of a grid (NaN off the region, inf where the target is out of
    reach), interpolated between them."""

    def __init__(self, origin: tuple[float, float], spacing: float, values: np.ndarray):
        self.origin, self.spacing, self.values = origin, spacing, values

    def __call__(self, p) -> float:
        """The distance at a point [m]: bilinear over the four nodes around it, those off the
        region left out; NaN where none of them is in the region."""
        u, v = (p[0] - self.origin[0]) / self.spacing, (p[1] - self.origin[1]) / self.spacing
        i, j = math.floor(u), math.floor(v)
        rows, cols = self.values.shape
        if not (0 <= i < cols - 1 and 0 <= j < rows - 1):
            return math.nan
        fu, fv = u - i, v - j
        total = weighted = 0.0
        for value, weight in ((self.values[j, i], (1 - fu) * (1 - fv)), (self.values[j, i + 1], fu * (1 - fv)),
                              (self.values[j + 1, i], (1 - fu) * fv), (self.values[j + 1, i + 1], fu * fv)):
            if weight > 0 and not math.isnan(value):
                total += weight
                weighted += weight * float(value)
        return weighted / total if total > 0 else math.nan

    def at(self, points) -> np.ndarray:
        """Distances at points (N, 2) [m], each as :meth:`__call__` gives it."""
        return np.array([self(p) for p in np.asarray(points, float).reshape(-1, 2)])
