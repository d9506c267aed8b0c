"""The challenge entry's registration (mapping.registration = "entry_warp"): its egocentric
grids turned into the map by bilinear sampling, and the map quantised after each frame
(utils/geometry.py Registration and get_grid(), update_map() in agents/dstar_sgolam_walker.py
of eunsunlee/SGoLAM). OccupancyMap rasterises the grids and applies the cells."""

from __future__ import annotations

import math

import numpy as np

# update_map()'s quantisation: below 0.3 unknown, above 0.6 occupied, vacant between (a value of
# exactly 0.3 or 0.6 it leaves as it is; here free).
QUANT_KNOWN, QUANT_OCCUPIED = np.float32(0.3), np.float32(0.6)


def camera_corner(row: float, col: float) -> tuple[float, float]:
    """The map point (row, col) [cells] where the camera goes for an agent at fractional cell
    (row, col): the forward-left corner of its cell.

    The entry's floor of the agent's position puts its camera on a cell corner (to_grid: the
    sub-cell position is dropped). Our cell centres are whole cells from the start, the entry's
    half a cell off (its start is a corner); a corner of our own cells keeps the egocentric cell
    centres on ours, so that a heading of 0 or 90 degrees is a shift of whole cells."""
    return math.floor(row + 0.5) - 0.5, math.ceil(col - 0.5) + 0.5  # forward is +col, left is -row


def turned_grids(vacant: np.ndarray, occupied: np.ndarray, yaw: float, corner: tuple[float, float],
                 rows: slice, cols: slice) -> tuple[np.ndarray, np.ndarray]:
    """Returns, on the map window (rows, cols), the values of square egocentric grids of vacant
    (0.5) and occupied (1) cells (bool, rows backward and columns right of the camera at their
    centre point) turned by yaw about the camera placed at corner, as Registration.forward()
    does with F.grid_sample (bilinear, zero padding)."""
    side = vacant.shape[0]
    rasters = np.zeros((2, side + 2, side + 2), np.float32)  # a ring of zeros: the padding
    rasters[0, 1:-1, 1:-1] = np.float32(0.5) * vacant
    rasters[1, 1:-1, 1:-1] = occupied
    # Each map cell's offset from the camera [cells], right and ahead in the start frame, read
    # from the grid turned by the heading (get_grid's theta).
    right = (np.arange(rows.start, rows.stop) - corner[0])[:, None]
    ahead = (np.arange(cols.start, cols.stop) - corner[1])[None, :]
    cos, sin = math.cos(yaw), math.sin(yaw)
    centre = (side - 1) / 2
    sample_rows = (centre + sin * right - cos * ahead).astype(np.float32)
    sample_cols = (centre + cos * right + sin * ahead).astype(np.float32)
    vacant_value, occupied_value = bilinear(rasters, sample_rows, sample_cols)
    return vacant_value, occupied_value


def quantised(vacant_value: np.ndarray, occupied_value: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Returns (hit, free) cells of a frame's turned values. The map's own cells are 0, 0.5 or 1
    already (and sticky), so max(map, vacant, occupied) quantised moves a cell only by the
    frame's values: above 0.6 to occupied, from 0.3 to free if it was unknown."""
    hit = occupied_value > QUANT_OCCUPIED
    free = (np.maximum(vacant_value, occupied_value) >= QUANT_KNOWN) & ~hit
    return hit, free


def bilinear(padded: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Returns (k, *rows.shape) samples of k rasters at fractional (row, col), cell centres at
    whole numbers: bilinear, and zero off the rasters (torch's grid_sample, zeros padding).

    Args:
        padded: (k, H + 2, W + 2) rasters of H x W cells within a ring of zeros.
        rows, cols: where to sample [cells of the H x W rasters].
    """
    count, height, width = padded.shape[0], padded.shape[1] - 2, padded.shape[2] - 2
    inside = (rows > -1) & (rows < height) & (cols > -1) & (cols < width)
    rows, cols = rows[inside], cols[inside]
    top, left = np.floor(rows), np.floor(cols)
    down, across = rows - top, cols - left  # the weights of the next row and column
    stride = width + 2
    corner = (top.astype(np.intp) + 1) * stride + left.astype(np.intp) + 1  # in the padded rasters
    samples = np.zeros((count,) + inside.shape, padded.dtype)
    for raster, out in zip(padded.reshape(count, -1), samples):
        upper_left, upper_right = raster[corner], raster[corner + 1]
        lower_left, lower_right = raster[corner + stride], raster[corner + stride + 1]
        upper = upper_left + (upper_right - upper_left) * across
        lower = lower_left + (lower_right - lower_left) * across
        out[inside] = upper + (lower - upper) * down
    return samples
