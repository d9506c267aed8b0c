"""The planner's grid: the occupancy map inflated, coarsened and turned into cell costs.

The challenge entry planned on its full map with obstacles dilated by one cell. Here a planning
cell is a downsample x downsample block of map cells, and it is blocked when its centre lies
within obstacle_inflation of an occupied map cell (the cell taken as its square): at downsample 1
and 0.1 m that is exactly the entry's one-cell dilation of 10 cm cells, and at downsample 2 it
keeps the same clearance instead of adding the coarsening to it. (Dilating first and then
blocking a coarse cell when any of its map cells is blocked adds up to a planning cell of extra
margin on each side of a door: 0.8 m doors closed in the real houses.) A planning cell is known
when any of its map cells was observed. Costs: blocked inf, known free 1, unknown unknown_cost (the entry
treated unknown as free: 1), plus, optionally (not in the entry), a soft inflation: a cell whose
clearance is under inflation_cost_radius costs up to inflation_cost more, falling linearly to
nothing at that radius (in planning-cell steps), so paths keep to the middle of passages but can
still squeeze through one that only the hard inflation leaves open. A third mask, tight, marks
the cells within sight_clearance (for straight-line shortcuts that must not graze a wall). Only
the window the mapper touched is recomputed each step, and the
cells whose cost changed are reported, which is what D* Lite needs. The cost map also converts
between planning cells, map cells and start-frame points.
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
        self.frame = frame
        self.factor = config.downsample
        self.size = frame.size // self.factor
        self.cell_size = frame.cell_size * self.factor
        self.cost = np.full((self.size, self.size), config.unknown_cost)
        self.blocked = np.zeros((self.size, self.size), bool)
        self.known = np.zeros((self.size, self.size), bool)
        # Cells with less than sight_clearance: straight-line shortcuts may not cross them.
        self.tight = np.zeros((self.size, self.size), bool)
        # Clearance levels: the hard one, then one per planning cell out to the soft radius.
        hard = config.obstacle_inflation
        soft = config.inflation_cost_radius if config.inflation_cost > 0 else 0.0
        step = self.cell_size
        levels = max(int(math.ceil((soft - hard) / step - 1e-9)), 0)
        radii = [hard + k * step for k in range(levels)] + ([soft] if levels else [])
        radii = [hard] + radii[1:]
        sight = max(config.sight_clearance, hard)
        self._reach = int(math.ceil(max(radii + [sight]) / frame.cell_size)) + 1
        # Map-cell offsets from a block's first cell whose squares come within a radius of the
        # block's centre; a dilation anchored at the first cell then answers for the block.
        offsets = np.arange(-self._reach, self.factor + self._reach) - (self.factor - 1) / 2
        gaps = np.maximum(np.abs(offsets) - 0.5, 0.0)
        distance = np.hypot(gaps[:, None], gaps[None, :]) * frame.cell_size
        kernels = [(distance <= radius + 1e-6).astype(np.uint8) for radius in radii]
        # The radii grow, so the kernels nest: a level's dilation is the one inside it and that of
        # its ring alone, which has far fewer cells than its disc.
        self._rings = kernels[:1] + [outer & ~inner for inner, outer in zip(kernels, kernels[1:])]
        # The sight mask reuses a level's dilation when its radius is one of them.
        self._sight_level = next((k for k, radius in enumerate(radii) if abs(radius - sight) < 1e-6), len(radii))
        self._sight_kernels = [] if self._sight_level < len(radii) else [(distance <= sight + 1e-6).astype(np.uint8)]
        self._kernel_shares: dict[tuple[int, tuple[int, int]], list] = {}  # by (ring, sample start)
        # Extra cost of a cell first reached at level k (k = 1 is just outside the hard radius).
        self._extra = [config.inflation_cost * (1.0 - (k - 1) / levels) for k in range(1, len(radii))]

    def map_cell(self, row: int, col: int) -> tuple[float, float]:
        """Returns the fractional map cell at the centre of a planning cell."""
        centre = (self.factor - 1) / 2
        return row * self.factor + centre, col * self.factor + centre

    def to_cell(self, x: float, y: float) -> tuple[float, float]:
        """Returns the fractional planning cell of a start-frame point [m]."""
        row, col = self.frame.to_cell(x, y)
        factor = self.factor
        return (float(row) + 0.5) / factor - 0.5, (float(col) + 0.5) / factor - 0.5

    def to_world(self, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns start-frame (x, y) [m] of planning cell centres."""
        return self.frame.to_world(*self.map_cell(rows, cols))

    def planning_box(self, box: tuple[int, int, int, int], margin: int) -> tuple[int, int, int, int]:
        """Returns the planning cells r0, r1, c0, c1 (half-open) that cover a box of map cells,
        grown by margin planning cells and clipped to the grid."""
        factor, size = self.factor, self.size
        r0, r1, c0, c1 = box
        return (max(r0 // factor - margin, 0), min(-(-r1 // factor) + margin, size),
                max(c0 // factor - margin, 0), min(-(-c1 // factor) + margin, size))

    def disc(self, cell: tuple[int, int], shape: tuple[int, int], radius: float) -> np.ndarray:
        """Returns a mask of shape (planning cells) that is True within radius [m] of cell."""
        return disc_mask(cell, shape, radius / self.cell_size)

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
        phases = _occupied_phases(occupancy.evidence[er0:er1, ec0:ec1], factor)
        start, shape = (fr0 - er0, fc0 - ec0), (r1 - r0, c1 - c0)
        near = [sampled_dilate(phases, self._shares(0, start), np.zeros(shape, np.uint8))]
        for ring in range(1, len(self._rings)):
            near.append(sampled_dilate(phases, self._shares(ring, start), near[-1].copy()))
        blocked = near[0].astype(bool)
        known = block_any(occupancy.seen[fr0:fr1, fc0:fc1], factor)
        cost = np.where(known, 1.0, self.config.unknown_cost)
        if len(near) > 1:
            extra = np.zeros(cost.shape)
            for level in range(len(near) - 1, 0, -1):  # outermost first, inner levels overwrite
                extra[near[level].astype(bool)] = self._extra[level - 1]
            cost += extra
        cost[blocked] = np.inf
        window = (slice(r0, r1), slice(c0, c1))
        changed_rows, changed_cols = np.nonzero(cost != self.cost[window])
        self.blocked[window] = blocked
        self.known[window] = known
        if self._sight_level < len(near):
            self.tight[window] = near[self._sight_level].astype(bool)
        else:
            sight = sampled_dilate(phases, self._shares(self._sight_level, start), np.zeros(shape, np.uint8))
            self.tight[window] = sight.astype(bool)
        self.cost[window] = cost
        return changed_rows + r0, changed_cols + c0

    def _shares(self, kernel: int, start: tuple[int, int]) -> list:
        """Returns kernel_shares of a level's ring (the sight kernel after them), kept: the
        sample start is the same except at the map's edge."""
        key = (kernel, start)
        if key not in self._kernel_shares:
            kernels = self._rings + self._sight_kernels
            self._kernel_shares[key] = kernel_shares(kernels[kernel], self._reach, start, self.factor)
        return self._kernel_shares[key]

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


def _occupied_phases(evidence: np.ndarray, step: int) -> dict[tuple[int, int], np.ndarray]:
    """Returns the step x step polyphase parts of where evidence is positive, as uint8 0 / 1:
    {(p, q): evidence[p::step, q::step] > 0}."""
    return {(p, q): (evidence[p::step, q::step] > 0).view(np.uint8) for p in range(step) for q in range(step)}


def kernel_shares(kernel: np.ndarray, anchor: int, start: tuple[int, int],
                  step: int) -> list[tuple[tuple[int, int], np.ndarray, tuple[int, int]]]:
    """Returns how cv2.dilate(image, kernel, anchor=(anchor, anchor)) sampled at rows start[0] +
    step * a and cols start[1] + step * b splits over the image's _occupied_phases: [((p, q), the
    kernel's share for that phase, its cv2 anchor)], phases with no share left out.

    Each kernel cell reads one phase of the image at a whole offset from the sample, so the
    sampled dilation is the max over the phases of a dilation of each by its share of the
    kernel: a step^2-th of the work of dilating every cell.
    """
    shares = []
    for p in range(step):
        for q in range(step):
            # Cell (i, j) reads image row start + step * a + i - anchor: phase p when that is
            # p mod step, at the phase's row a + (start + i - anchor - p) / step.
            rows = np.arange(kernel.shape[0]) + start[0] - anchor - p
            cols = np.arange(kernel.shape[1]) + start[1] - anchor - q
            share = kernel[np.ix_(rows % step == 0, cols % step == 0)]
            if not share.any():
                continue
            row_offsets, col_offsets = rows[rows % step == 0] // step, cols[cols % step == 0] // step
            # cv2 needs its anchor inside the kernel: pad the share to hold offset 0.
            low_row, low_col = min(row_offsets[0], 0), min(col_offsets[0], 0)
            padded = np.zeros((max(row_offsets[-1], 0) - low_row + 1, max(col_offsets[-1], 0) - low_col + 1), np.uint8)
            padded[row_offsets[0] - low_row:row_offsets[-1] - low_row + 1,
                   col_offsets[0] - low_col:col_offsets[-1] - low_col + 1] = share
            shares.append(((p, q), padded, (-int(low_col), -int(low_row))))
    return shares


def sampled_dilate(phases: dict[tuple[int, int], np.ndarray],
                   shares: list[tuple[tuple[int, int], np.ndarray, tuple[int, int]]],
                   out: np.ndarray) -> np.ndarray:
    """Returns out (uint8, the shape of the samples) raised to the sampled dilation of an image
    given by its _occupied_phases, the kernel given by its kernel_shares. Cells beyond the image are
    ignored, as by cv2.dilate."""
    shape = out.shape
    for phase, share, anchor in shares:
        part = phases[phase]
        if part.size:
            np.maximum(out, cv2.dilate(part, share, anchor=anchor)[:shape[0], :shape[1]], out=out)
    return out


def disc_mask(cell: tuple[int, int], shape: tuple[int, int], reach: float) -> np.ndarray:
    """Returns a mask of shape that is True within reach [cells] of cell."""
    rows, cols = np.ogrid[:shape[0], :shape[1]]
    return (rows - cell[0]) ** 2 + (cols - cell[1]) ** 2 <= reach ** 2


def block_any(cells: np.ndarray, factor: int) -> np.ndarray:
    """Returns, per factor x factor block of a bool array (sides multiples of factor), whether any
    of its cells is set."""
    blocks = np.zeros((cells.shape[0] // factor, cells.shape[1] // factor), bool)
    for p in range(factor):
        for q in range(factor):
            blocks |= cells[p::factor, q::factor]
    return blocks
