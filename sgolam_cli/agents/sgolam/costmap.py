"""The planner's grid: the occupancy map inflated, coarsened and turned into cell costs.

The challenge entry planned on its full map with obstacles dilated by one cell; here occupied
cells are dilated by obstacle_inflation (a disc, rounded outward by half a cell), and then
downsample x downsample blocks of map cells become one planning cell, blocked when any of its
map cells is (conservative: a path between planning-cell centres keeps at least half a planning
cell, plus the inflation, from every occupied map cell). A planning cell is known when any of its
map cells was observed. Costs: blocked inf, known free 1, unknown unknown_cost (the entry
treated unknown as free: 1). Only the window the mapper touched is recomputed each step, and the
cells whose cost changed are reported, which is what D* Lite needs.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from sgolam_cli.agents.sgolam.config import PlannerConfig
from sgolam_cli.agents.sgolam.mapping import MapFrame, OccupancyMap


class CostMap:
    """Planning-cell costs kept in step with an occupancy map.

    Args:
        config: the planner section of the configuration.
        frame: the occupancy map's frame; its size must be a multiple of config.downsample.
    """

    def __init__(self, config: PlannerConfig, frame: MapFrame):
        self.config = config
        self.factor = config.downsample
        self.size = frame.size // self.factor
        self.cell_size = frame.cell_size * self.factor
        self.cost = np.full((self.size, self.size), config.unknown_cost)
        self.blocked = np.zeros((self.size, self.size), bool)
        self.known = np.zeros((self.size, self.size), bool)
        radius = config.obstacle_inflation / frame.cell_size
        self._reach = int(math.ceil(radius))
        offsets = np.arange(-self._reach, self._reach + 1)
        disc = np.hypot(offsets[:, None], offsets[None, :]) <= radius + 0.5
        self._kernel = disc.astype(np.uint8)

    def map_cell(self, row: int, col: int) -> tuple[float, float]:
        """Returns the fractional map cell at the centre of a planning cell."""
        centre = (self.factor - 1) / 2
        return row * self.factor + centre, col * self.factor + centre

    def refresh(self, occupancy: OccupancyMap, rows: slice, cols: slice) -> tuple[np.ndarray, np.ndarray]:
        """Recomputes the planning cells over a map window; returns (rows, cols) whose cost changed.

        Args:
            occupancy: the occupancy map.
            rows, cols: the map window that may have changed.
        """
        if rows.start >= rows.stop or cols.start >= cols.stop:
            return np.zeros(0, np.intp), np.zeros(0, np.intp)
        factor, reach, size = self.factor, self._reach, occupancy.frame.size
        # Planning cells whose blocks lie within the inflation reach of the window.
        r0 = max((rows.start - reach) // factor, 0)
        r1 = min(-(-(rows.stop + reach) // factor), self.size)
        c0 = max((cols.start - reach) // factor, 0)
        c1 = min(-(-(cols.stop + reach) // factor), self.size)
        fr0, fr1, fc0, fc1 = r0 * factor, r1 * factor, c0 * factor, c1 * factor
        # Dilation needs the occupied cells up to reach beyond those blocks.
        er0, er1 = max(fr0 - reach, 0), min(fr1 + reach, size)
        ec0, ec1 = max(fc0 - reach, 0), min(fc1 + reach, size)
        occupied = (occupancy.evidence[er0:er1, ec0:ec1] > 0).astype(np.uint8)
        if reach:
            occupied = cv2.dilate(occupied, self._kernel)
        inflated = occupied[fr0 - er0:fr1 - er0, fc0 - ec0:fc1 - ec0]
        shape = (r1 - r0, factor, c1 - c0, factor)
        blocked = inflated.reshape(shape).max(axis=(1, 3)).astype(bool)
        known = occupancy.seen[fr0:fr1, fc0:fc1].reshape(shape).max(axis=(1, 3))
        cost = np.where(blocked, np.inf, np.where(known, 1.0, self.config.unknown_cost))
        window = (slice(r0, r1), slice(c0, c1))
        changed_rows, changed_cols = np.nonzero(cost != self.cost[window])
        self.blocked[window] = blocked
        self.known[window] = known
        self.cost[window] = cost
        return changed_rows + r0, changed_cols + c0

    def passable(self, row: int, col: int) -> bool:
        """Returns whether a planning cell is inside the grid and not blocked."""
        return 0 <= row < self.size and 0 <= col < self.size and not self.blocked[row, col]

    def nearest_passable(self, row: float, col: float, radius: int) -> tuple[int, int] | None:
        """Returns the unblocked planning cell nearest to a fractional planning cell, or None.

        Args:
            row, col: the point, in planning cells (fractional).
            radius: search this many planning cells around it.
        """
        r, c = int(round(row)), int(round(col))
        r0, r1 = max(r - radius, 0), min(r + radius + 1, self.size)
        c0, c1 = max(c - radius, 0), min(c + radius + 1, self.size)
        if r0 >= r1 or c0 >= c1:
            return None
        open_rows, open_cols = np.nonzero(~self.blocked[r0:r1, c0:c1])
        if open_rows.size == 0:
            return None
        best = int(np.argmin((open_rows + r0 - row) ** 2 + (open_cols + c0 - col) ** 2))
        return int(open_rows[best] + r0), int(open_cols[best] + c0)
