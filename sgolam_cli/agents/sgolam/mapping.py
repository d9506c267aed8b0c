"""Occupancy mapping: depth back-projection, free-space carving and registration; and what the
map tells about straight lines through it (line of sight, a body's clear run along a heading).

SGoLAM's Mapping module (Kim et al. 2021): project the depth image to a top-down grid and overlay
it on a global allocentric map O of M x M cells, registered with GPS and compass. By default
(registration "exact") the egocentric grid and its rotation into the global map are fused:
every point and ray is transformed to the start frame and rasterised once, which is the same
map without resampling blur. Registration "entry_warp" keeps the challenge entry's blur: its
egocentric grids are rotated into the map bilinearly, and the map is quantised after each frame
(entry_warp.py).

Per frame, in one image column all hits lie on one ground ray (the column's bearing is fixed for
a level camera), so free space is carved per column, vectorised:
  * a point is an obstacle when its height is within [obstacle_min_height, obstacle_max_height],
    floor when below floor_max_height; other heights mark nothing by themselves;
  * the column's free range runs from the camera to its farthest return, stopped at its nearest
    obstacle point and at max_range, minus one cell so a wall's surface cell is never cleared by
    its own rays; with carve_no_return, no-return pixels (depth at max_depth) reach max_depth;
    depth 0 says nothing;
  * the free ranges of all columns form a fan (a star-shaped polygon around the camera) filled
    with cv2.fillPoly; floor points beyond a column's range (seen over an obstacle) mark their
    own cells free; cells with an obstacle point this frame are never marked free in that frame.
Each cell holds evidence: "sticky" (the challenge entry's element-wise max: occupied once,
occupied forever) or "logodds" (occupancy-grid log-odds, Moravec and Elfes 1985, clipped so a
ghost obstacle clears after a few free observations). A cell is unknown until a point or a ray
touched it, then occupied when its evidence is positive, else free.

Map frame: cell (row, col) has its centre at x = (col - M//2) * cell_size, y = (M//2 - row) *
cell_size in the start frame, so the agent starts at the centre cell facing +col (+x), and +y
(left) is up in an image of the map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import MappingConfig
from sgolam_cli.agents.sgolam.entry_warp import camera_corner, quantised, turned_grids

UNKNOWN, FREE, OCCUPIED = 0, 1, 2
_POLY_SHIFT = 4  # fillPoly fixed-point bits: vertices at 1/16 cell precision
# The entry's ray march for its vacant map: depth_march_size 0.3 over depth normalised by 10 m,
# so points at 3 %, 6 %, ..., 99 % of each pixel's depth (0 % is no point: depth 0 is invalid).
_MARCH = np.arange(1, 34, dtype=np.float32) * np.float32(0.03)
_MARCH_BIN = 0.002  # [m of depth] the march's points are placed to within a millimetre


@dataclass(frozen=True)
class MapFrame:
    """Start-frame metres <-> map cells. cell_size [m], size [cells per side]."""

    cell_size: float
    size: int

    @property
    def origin(self) -> int:
        """The row and column of the start cell."""
        return self.size // 2

    def to_cell(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns fractional (row, col) of start-frame points [m]; cell centres are integers."""
        return self.origin - np.asarray(y) / self.cell_size, self.origin + np.asarray(x) / self.cell_size

    def to_index(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns integer (row, col) of the cells holding start-frame points [m]."""
        rows, cols = self.to_cell(x, y)
        return np.rint(rows).astype(np.intp), np.rint(cols).astype(np.intp)

    def to_world(self, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns start-frame (x, y) [m] of cell centres."""
        return ((np.asarray(cols) - self.origin) * self.cell_size,
                (self.origin - np.asarray(rows)) * self.cell_size)

    def inside(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Returns where integer (row, col) lie on the map."""
        return (rows >= 0) & (rows < self.size) & (cols >= 0) & (cols < self.size)


@dataclass(frozen=True)
class _Raster:
    """Where a frame's ground points land: a grid of shape cells with the camera at fractional
    cell (row0, col0), its forward along (-sin, cos) in (row, col) per cell (cos, sin of the yaw
    in the map; cos 0, sin 1 for an egocentric raster whose rows run backward and columns
    right); clip: whether points may fall outside the grid."""

    cos: float
    sin: float
    row0: float
    col0: float
    shape: tuple[int, int]
    clip: bool


class OccupancyMap:
    """The global M x M occupancy map, updated from one depth image per step.

    Args:
        config: the mapping section of the configuration.
        camera: the depth camera.
    """

    def __init__(self, config: MappingConfig, camera: PinholeCamera):
        self.config = config
        self.camera = camera
        self.frame = MapFrame(config.cell_size, config.map_size)
        size = config.map_size
        self.evidence = np.zeros((size, size), np.float32)
        self.seen = np.zeros((size, size), bool)
        # Observed cells' bounding box [row0, row1) x [col0, col1); the start cell until an update.
        self.bbox = (self.frame.origin, self.frame.origin + 1, self.frame.origin, self.frame.origin + 1)
        self._dirty: tuple[int, int, int, int] | None = None  # cells changed since take_dirty()
        self._right = camera.right_per_depth[::config.column_stride].astype(np.float32)
        up = camera.up_per_depth[::config.row_stride]
        self._pixel_columns = np.tile(np.arange(len(self._right), dtype=np.intp), len(up))  # of flat pixels
        ground_per_depth = np.sqrt(1 + self._right.astype(np.float64) ** 2)  # ground metres per z metre
        z_limit = config.max_range / ground_per_depth
        if config.registration == "entry_warp":
            # The egocentric square bounds the points (its raster's edges clip them), not their
            # ground distance: every column reaches past its far side (the square's half side is
            # max_range to within half a cell).
            z_limit = np.full_like(ground_per_depth, config.max_range + config.cell_size)
        self._z_limit = z_limit.astype(np.float32)
        self._z_margin = (config.cell_size / ground_per_depth).astype(np.float32)
        # A level camera turns height tests into per-row depth intervals (height = h0 + up * z):
        # the per-pixel work is then a few comparisons against precomputed bounds.
        last_return = np.nextafter(np.float32(camera.max_depth), np.float32(0))
        band_low, band_high = _depth_interval(up, camera.camera_height, config.obstacle_min_height,
                                              config.obstacle_max_height)
        self._band_low = np.maximum(band_low, np.finfo(np.float32).tiny).astype(np.float32)[:, None]
        self._band_high = np.minimum(band_high, last_return).astype(np.float32)[:, None]
        self._obstacle_high = np.minimum(self._band_high, self._z_limit[None, :])
        floor_low, floor_high = _depth_interval(up, camera.camera_height, -np.inf, config.floor_max_height)
        self._floor_low = np.maximum(floor_low, np.finfo(np.float32).tiny).astype(np.float32)[:, None]
        self._floor_high = np.minimum(np.minimum(floor_high, last_return).astype(np.float32)[:, None],
                                      self._z_limit[None, :])
        # Only rows whose depth interval of either band is not empty can mark anything (below the
        # horizon for a level camera): the per-pixel tests run on those rows alone.
        marking = np.flatnonzero((self._band_low[:, 0] <= self._band_high[:, 0])
                                 | (self._floor_low[:, 0] <= self._floor_high.max(axis=1)))
        self._marking_rows = slice(marking[0], marking[-1] + 1) if marking.size else slice(0, 0)
        for name in ("_band_low", "_band_high", "_obstacle_high", "_floor_low", "_floor_high"):
            setattr(self, name, getattr(self, name)[self._marking_rows])
        # Rows whose rays start inside the band and descend: of pixels at one depth down such rows,
        # the highest keeps in the band longest, so its march points hold the others' (see
        # _band_samples).
        self._nested_rows = ((up[self._marking_rows] < 0)[:, None]
                             & (self._band_low <= np.finfo(np.float32).tiny))
        self._reach_cells = int(math.ceil(config.max_range / config.cell_size)) + 2
        if config.registration == "entry_warp":
            # The entry's egocentric grid: 2 * half cells a side, rows backward and columns to the
            # right of the camera, which sits at the corner point between the four centre cells.
            half = int(round(config.max_range / config.cell_size))
            centre = half - 0.5
            self._ego = _Raster(0.0, 1.0, centre, centre, (2 * half, 2 * half), clip=True)
            # The rotated grid's reach from the agent's cell (its corners are half * sqrt 2 away).
            self._warp_reach = int(math.ceil(half * math.sqrt(2))) + 2

    def states(self, rows: slice = slice(None), cols: slice = slice(None)) -> np.ndarray:
        """Returns UNKNOWN / FREE / OCCUPIED (uint8) for a window of the map (all by default)."""
        states = self.seen[rows, cols].astype(np.uint8)  # FREE == 1 where seen
        states[self.evidence[rows, cols] > 0] = OCCUPIED
        return states

    def window_around(self, x: float, y: float, reach_cells: int) -> tuple[slice, slice]:
        """Returns the map window of reach_cells around a start-frame point, clipped to the map."""
        row, col = self.frame.to_index(x, y)
        size = self.frame.size
        return (slice(max(int(row) - reach_cells, 0), min(int(row) + reach_cells + 1, size)),
                slice(max(int(col) - reach_cells, 0), min(int(col) + reach_cells + 1, size)))

    def occupied_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Returns where start-frame points [m] fall in an occupied cell or off the map."""
        rows, cols = self.frame.to_index(x, y)
        inside = self.frame.inside(rows, cols)
        hits = ~inside
        hits[inside] = self.evidence[rows[inside], cols[inside]] > 0
        return hits

    def in_sight(self, points: np.ndarray, target: tuple[float, float], stop_short: float) -> np.ndarray:
        """Returns, for (k, 2) start-frame points [m], whether no occupied cell lies on the
        straight line to target, sampled every half cell and stopping stop_short [m] before it
        (a goal's own cells are the last stretch)."""
        offsets = np.asarray(target, float) - points
        lengths = np.hypot(offsets[:, 0], offsets[:, 1])
        usable = np.maximum(lengths - stop_short, 0.0)
        samples = int(math.ceil(usable.max(initial=0.0) / (self.frame.cell_size / 2))) + 1
        fractions = np.linspace(0.0, 1.0, samples)[None, :] * (usable / np.maximum(lengths, 1e-9))[:, None]
        xs = points[:, :1] + offsets[:, :1] * fractions
        ys = points[:, 1:] + offsets[:, 1:] * fractions
        return ~self.occupied_at(xs, ys).any(axis=1)

    def clear_run(self, x: float, y: float, heading: float, limit: float, radius: float) -> float:
        """Returns how far [m] (up to limit) a disc body of radius [m] at (x, y) can go straight
        along heading [rad] before its centre line or either side meets an occupied cell. The
        sides are a radius less a cell out: an occupied cell is a whole cell, and the obstacle
        in it may be anywhere."""
        cell_size = self.frame.cell_size
        steps = np.arange(0.0, limit + radius, cell_size / 2)
        cos, sin = math.cos(heading), math.sin(heading)
        side = max(radius - cell_size, 0.0)
        sides = np.array([-side, 0.0, side])
        hits = self.occupied_at(x + steps[None, :] * cos - sides[:, None] * sin,
                                y + steps[None, :] * sin + sides[:, None] * cos)
        hits[:, steps < radius / 2] = False  # the body's own cell
        blocked = hits.any(axis=0)
        if not blocked.any():
            return limit
        return float(max(min(steps[int(np.argmax(blocked))] - radius, limit), 0.0))

    def integrate(self, depth: np.ndarray, pose: Pose) -> None:
        """Adds one depth image taken at pose (the changed cells are in take_dirty()).

        Args:
            depth: (H, W) z-depth [m], 0 = invalid, max_depth = no return.
            pose: the agent's pose in the start frame.
        """
        config = self.config
        depth = np.asarray(depth, np.float32)[::config.row_stride, ::config.column_stride]
        marking = depth[self._marking_rows]
        obstacle = (marking >= self._band_low) & (marking <= self._obstacle_high)
        if config.registration == "entry_warp":
            self._integrate_warped(marking, obstacle, pose)
            return
        rows, cols = self.window_around(pose.x, pose.y, self._reach_cells)
        shape = (rows.stop - rows.start, cols.stop - cols.start)
        raster = self._map_raster(pose, rows, cols, shape)
        if config.free_space == "band_samples":
            hit, _ = self._point_cells(marking, obstacle, None, raster)
            free = self._band_samples(marking, raster)
        else:
            hit, free = self._fan_free(depth, marking, obstacle, pose, rows, cols, raster)
        free &= ~hit
        self._apply(rows, cols, hit, free)

    def _map_raster(self, pose: Pose, rows: slice, cols: slice, shape: tuple[int, int]) -> _Raster:
        """Returns the placement of a frame taken at pose in the map window (rows, cols) of shape."""
        per_cell = 1.0 / self.frame.cell_size
        origin = self.frame.origin
        return _Raster(math.cos(pose.yaw), math.sin(pose.yaw), origin - pose.y * per_cell - rows.start,
                       origin + pose.x * per_cell - cols.start, shape,
                       clip=shape != (2 * self._reach_cells + 1,) * 2)  # clipped at the map's edge

    def _integrate_warped(self, marking: np.ndarray, obstacle: np.ndarray, pose: Pose) -> None:
        """Adds a frame by registration "entry_warp": the entry's egocentric grids of occupied
        and vacant cells (update_map()), registered by _register_warped()."""
        occupied, _ = self._point_cells(marking, obstacle, None, self._ego)
        vacant = self._band_samples(marking, self._ego)
        # update_map() sets ego_vacant[..., S - 1:S + 1, S - 1:S + 1] = 0.5 for an S-cell grid:
        # meant for the four centre cells, it marks the grid's last cell alone (S / 2 - 0.5 cells
        # behind and to the right of the camera).
        vacant[-1, -1] = True
        self._register_warped(vacant, occupied, pose)

    def _register_warped(self, vacant: np.ndarray, occupied: np.ndarray, pose: Pose) -> None:
        """Registers egocentric grids of vacant and occupied cells (the egocentric raster's
        shape, bool) taken at pose as the entry did: each cell of the map takes max(map, vacant,
        occupied) over unknown 0, free 0.5 and occupied 1, quantised (update_map())."""
        rows, cols, vacant_value, occupied_value = self._warped(vacant, occupied, pose)
        self._apply(rows, cols, *quantised(vacant_value, occupied_value))

    def _warped(self, vacant: np.ndarray, occupied: np.ndarray,
                pose: Pose) -> tuple[slice, slice, np.ndarray, np.ndarray]:
        """Returns the map window (rows, cols) round the agent and, in it, the turned values of
        the egocentric grids (entry_warp.turned_grids), the camera at camera_corner()."""
        rows, cols = self.window_around(pose.x, pose.y, self._warp_reach)
        corner = camera_corner(*self.frame.to_cell(pose.x, pose.y))
        return rows, cols, *turned_grids(vacant, occupied, pose.yaw, corner, rows, cols)

    def _fan_free(self, depth: np.ndarray, marking: np.ndarray, obstacle: np.ndarray, pose: Pose, rows: slice,
                  cols: slice, raster: _Raster) -> tuple[np.ndarray, np.ndarray]:
        """Returns (hit, free) window cells of one frame for free_space "fan": each column's free
        range as a fan, and the floor points beyond it."""
        if self.config.carve_no_return:
            reach = depth.max(axis=0)  # depth is clipped to max_depth: a no-return ray reaches it
        else:
            reach = np.where(depth < self.camera.max_depth, depth, 0).max(axis=0)
        in_band = (marking >= self._band_low) & (marking <= self._band_high)
        nearest_obstacle = np.min(marking, axis=0, where=in_band, initial=np.inf)
        z_free = np.minimum(np.minimum(reach, nearest_obstacle), self._z_limit) - self._z_margin
        np.maximum(z_free, 0, out=z_free)
        floor_beyond = (marking > self._floor_low) & (marking > z_free) & (marking <= self._floor_high)
        hit, floor = self._point_cells(marking, obstacle, floor_beyond, raster)
        free = self._fan(z_free, pose, rows, cols, raster.shape)
        free |= floor
        return hit, free

    def _point_cells(self, marking: np.ndarray, obstacle: np.ndarray, floor: np.ndarray | None,
                     raster: _Raster) -> tuple[np.ndarray, np.ndarray | None]:
        """Returns the raster cells of a frame's obstacle points and of its floor points (None
        when floor is None)."""
        # Both kinds of points in one pass: a pixel's cell depends on its depth and column only,
        # so of a run of obstacle pixels at one depth down a column (a wall) the first will do.
        points = _run_starts(obstacle, marking)
        if floor is not None:
            points |= floor
        pixels, cells = self._window_cells(marking, np.flatnonzero(points), raster)
        hit = np.zeros(raster.shape, bool)
        hit.ravel()[cells[np.take(obstacle, pixels)]] = True
        if floor is None:
            return hit, None
        floor_cells = np.zeros(raster.shape, bool)
        floor_cells.ravel()[cells[np.take(floor, pixels)]] = True
        return hit, floor_cells

    def take_dirty(self) -> tuple[slice, slice]:
        """Returns the map window changed since the last call (empty slices if none), and resets it."""
        dirty, self._dirty = self._dirty, None
        if dirty is None:
            return slice(0, 0), slice(0, 0)
        return slice(dirty[0], dirty[1]), slice(dirty[2], dirty[3])

    def clear_disc(self, x: float, y: float, radius: float) -> None:
        """Marks free the cells whose centres lie within radius of (x, y) [m], and the cell at it.

        The agent's own footprint is free by construction (in "sticky" mode too: a cell the
        agent stands in cannot hold an obstacle); this keeps the planner's start open.
        """
        reach = int(math.ceil(max(radius, 0) / self.frame.cell_size)) + 1
        rows, cols = self.window_around(x, y, reach)
        cell_rows, cell_cols = np.ogrid[rows, cols]
        centre_row, centre_col = self.frame.to_cell(x, y)
        disc = np.hypot(cell_rows - centre_row, cell_cols - centre_col) <= radius / self.frame.cell_size
        row, col = self.frame.to_index(x, y)
        disc[int(row) - rows.start, int(col) - cols.start] = True
        window = self.evidence[rows, cols]
        window[disc] = np.minimum(window[disc], 0)
        self.seen[rows, cols] |= disc
        self._grow_bbox(rows, cols, disc)

    def mark_occupied(self, x: float, y: float) -> None:
        """Marks the cell holding (x, y) [m] occupied (e.g. where a collision happened)."""
        row, col = (int(v) for v in self.frame.to_index(x, y))
        if not (0 <= row < self.frame.size and 0 <= col < self.frame.size):
            return
        hit = 1.0 if self.config.occupancy_update == "sticky" else self.config.logodds_hit
        self.evidence[row, col] = max(self.evidence[row, col], hit)
        self.seen[row, col] = True
        self._grow_bbox(slice(row, row + 1), slice(col, col + 1), np.ones((1, 1), bool))

    def _band_samples(self, depth: np.ndarray, raster: _Raster) -> np.ndarray:
        """Returns the raster cells that the entry's vacant map marks for one frame: the points
        at _MARCH fractions of each pixel's depth whose heights lie within the obstacle band and
        whose ground distance is within max_range (with registration "entry_warp": within the
        egocentric square, the raster's edges) (update_map(): depth scaled by 0, 0.3, ...,
        9.9 over its 10 m normalisation, projected with the obstacle band).

        The points of one image column lie on one ground ray; they are binned along it every
        _MARCH_BIN metres of depth, and each bin's centre is placed once (hundreds of thousands of
        points a frame, a few ten thousand bins)."""
        # Down a column, a wall's pixels repeat one depth; where their rays start in the band and
        # descend, the first pixel's points hold the others': it alone will do.
        nested = np.broadcast_to(self._nested_rows, depth.shape)
        depth = np.where(nested & ~_run_starts(nested, depth), 0, depth)
        width, bins = depth.shape[1], int(self._z_limit.max() / _MARCH_BIN) + 2
        column_keys = np.broadcast_to((np.arange(width, dtype=np.int32) * bins)[None, :], depth.shape)
        marked = np.zeros(width * bins, bool)
        # One fraction at a time: the arrays stay small (all fractions at once are a million
        # points a frame, whose fresh memory costs more in page faults than the arithmetic).
        for fraction in _MARCH:
            samples = depth * fraction  # forward depths [m]
            inside = (samples >= self._band_low) & (samples <= self._obstacle_high)
            marked[(samples[inside] * np.float32(1 / _MARCH_BIN)).astype(np.int32) + column_keys[inside]] = True
        column, bin_ = np.divmod(np.flatnonzero(marked), bins)
        _, cells = self._ground_cells(((bin_ + 0.5) * _MARCH_BIN).astype(np.float32), column, raster)
        free = np.zeros(raster.shape, bool)
        free.ravel()[cells] = True
        return free

    def _window_cells(self, depth: np.ndarray, pixels: np.ndarray,
                      raster: _Raster) -> tuple[np.ndarray, np.ndarray]:
        """Returns (pixels, cells): the flat pixels of a depth image (full rows) whose points fall
        in the raster, and their raster cells as flat indices into a raster.shape array."""
        keep, cells = self._ground_cells(np.take(depth, pixels), np.take(self._pixel_columns, pixels), raster)
        return (pixels if keep is None else pixels[keep]), cells

    def _ground_cells(self, forward: np.ndarray, columns: np.ndarray,
                      raster: _Raster) -> tuple[np.ndarray | None, np.ndarray]:
        """Returns (keep, cells) for points at forward depths [m] along image columns: which
        points fall in the raster (None: all of them) and their raster cells as flat indices
        into a raster.shape array."""
        # The agent-frame point (f, -right * f) lands on an affine function of f per image
        # column: x = x0 + f (cos + sin right), y = y0 + f (sin - cos right).
        cos, sin, per_cell = raster.cos, raster.sin, 1.0 / self.frame.cell_size
        col_per_depth = ((cos + sin * self._right) * per_cell).astype(np.float32)
        row_per_depth = ((cos * self._right - sin) * per_cell).astype(np.float32)
        c = forward * np.take(col_per_depth, columns)
        c += np.float32(raster.col0)
        r = forward * np.take(row_per_depth, columns)
        r += np.float32(raster.row0)
        c, r = np.rint(c, out=c).astype(np.intp), np.rint(r, out=r).astype(np.intp)
        keep = None
        shape = raster.shape
        if raster.clip:
            keep = (r >= 0) & (r < shape[0]) & (c >= 0) & (c < shape[1])
            r, c = r[keep], c[keep]
        r *= shape[1]
        r += c
        return keep, r

    def _fan(self, z_free: np.ndarray, pose: Pose, rows: slice, cols: slice,
             shape: tuple[int, int]) -> np.ndarray:
        """Fills the polygon camera -> each column's free end, in window cells."""
        canvas = np.zeros(shape, np.uint8)
        if not z_free.any():
            return canvas.astype(bool)  # no column saw anything: not even the camera's cell
        x, y = pose.to_start_frame(np.append(z_free, 0.0), np.append(-self._right * z_free, 0.0))
        r, c = self.frame.to_cell(x, y)
        scale = 1 << _POLY_SHIFT
        vertices = np.stack([(c - cols.start) * scale, (r - rows.start) * scale], axis=1)
        cv2.fillPoly(canvas, [np.rint(vertices).astype(np.int32)], 1, lineType=cv2.LINE_8, shift=_POLY_SHIFT)
        return canvas.astype(bool)

    def _apply(self, rows: slice, cols: slice, hit: np.ndarray, free: np.ndarray) -> None:
        evidence = self.evidence[rows, cols]
        if self.config.occupancy_update == "sticky":
            evidence[hit] = 1.0
        else:
            evidence += self.config.logodds_hit * hit - self.config.logodds_miss * free
            limit = self.config.logodds_limit
            np.clip(evidence, -limit, limit, out=evidence)
        touched = hit | free
        self.seen[rows, cols] |= touched
        self._grow_bbox(rows, cols, touched)

    def _grow_bbox(self, rows: slice, cols: slice, touched: np.ndarray) -> None:
        # cv2's bounding box of the non-zero cells: one pass, no row and column reductions.
        col, row, width, height = cv2.boundingRect(np.ascontiguousarray(touched).view(np.uint8))
        if width == 0:
            return
        box = (rows.start + row, rows.start + row + height, cols.start + col, cols.start + col + width)
        self.bbox = _union(self.bbox, box)
        self._dirty = box if self._dirty is None else _union(self._dirty, box)


def _run_starts(mask: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Returns the mask less each pixel whose upper neighbour is in the mask with an equal value."""
    starts = mask.copy()
    starts[1:] &= ~(mask[:-1] & (values[1:] == values[:-1]))
    return starts


def _union(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    return min(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), max(a[3], b[3])


def _depth_interval(up: np.ndarray, camera_height: float, low: float, high: float) -> tuple[np.ndarray, np.ndarray]:
    """Returns per-row depth bounds [m] where a ray's height camera_height + up * z is in [low, high].

    Args:
        up: (H,) upward offset per metre of depth of each row.
        camera_height: the ray's height at z = 0 [m].
        low, high: the height band [m above floor]; the interval is empty (low > high) when no
            positive depth reaches the band.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        to_low = (low - camera_height) / up
        to_high = (high - camera_height) / up
    rising = up > 0
    z_low = np.where(rising, to_low, to_high)
    z_high = np.where(rising, to_high, to_low)
    level = up == 0  # a horizontal ray stays at camera height
    inside = low <= camera_height <= high
    z_low = np.where(level, 0.0 if inside else np.inf, z_low)
    z_high = np.where(level, np.inf if inside else -np.inf, z_high)
    return np.maximum(np.nan_to_num(z_low, nan=0.0), 0.0), np.nan_to_num(z_high, nan=np.inf)
