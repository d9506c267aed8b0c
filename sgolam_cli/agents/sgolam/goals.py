"""Goal localization: colour thresholding, connected components, a goal map per colour.

SGoLAM's Goal Localization module (Kim et al. 2021): for every colour c_i, pixels with
||I(x, y) - c_i|| < epsilon (on [0, 1] RGB) are putative goals; 8-connected components
(Wu, Otoo and Suzuki 2005, as cv2.connectedComponentsWithStats) smaller than delta pixels are
dropped; the kept pixels are back-projected through the depth into an M x M x n goal map G, one
channel per colour, caching every colour so a later goal seen early needs no search. A goal's
estimate is the mean location of its channel's non-zero cells.

Speed: instead of n full-image distance computations, one cv2.LUT per channel maps each value to
the set of colours (a bit each) it is within epsilon of on that channel alone; the AND over the
channels is a superset of the true matches (a box around each ball), and exact distances are
computed only for those few candidate pixels.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import cv2
import numpy as np

from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import GoalConfig
from sgolam_cli.agents.sgolam.mapping import MapFrame


class ColourMatcher:
    """Finds the pixels of each colour, in regions of at least min_component pixels.

    Args:
        colours: (n, 3) colours on 0..255, n <= 8 (one bit each in a uint8 table).
        epsilon: match radius on [0, 1] RGB.
        min_component: delta, smallest kept 8-connected region [px].
    """

    def __init__(self, colours: Sequence[Sequence[int]], epsilon: float, min_component: int):
        self.colours = np.asarray(colours, np.int32).reshape(-1, 3)
        if len(self.colours) > 8:
            raise ValueError(f"at most 8 colours fit a uint8 bit table, got {len(self.colours)}")
        self.min_component = min_component
        self._radius_sq = (epsilon * 255.0) ** 2  # the same test on 0..255 values
        values = np.arange(256)[:, None]
        table = np.zeros((256, 1, 3), np.uint8)
        for k, colour in enumerate(self.colours):
            table[:, 0, :] |= (np.abs(values - colour) ** 2 < self._radius_sq).astype(np.uint8) << k
        self._channel_table = table
        # Values are integers: under one level of radius, matching every channel is matching
        # exactly, so the table alone decides (the paper's epsilon = 0.001 is 0.255 levels).
        self._exact_per_channel = self._radius_sq < 1.0

    def detect(self, rgb: np.ndarray, categories: Iterable[int] | None = None) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        """Returns {category: (pixel rows, pixel cols)} of kept matches.

        Args:
            rgb: (H, W, 3) uint8 image.
            categories: only these colour indices (all when None).
        """
        red, green, blue = cv2.split(cv2.LUT(np.ascontiguousarray(rgb), self._channel_table))
        bits = cv2.bitwise_and(cv2.bitwise_and(red, green), blue)
        if categories is not None:
            bits = cv2.bitwise_and(bits, int(sum(1 << k for k in categories)))
        if cv2.countNonZero(bits) == 0:
            return {}
        points = cv2.findNonZero(bits).reshape(-1, 2)
        candidate_rows, candidate_cols = points[:, 1], points[:, 0]
        candidate_bits = bits[candidate_rows, candidate_cols]
        if self._exact_per_channel:
            best = np.log2(candidate_bits).astype(np.int8)  # one bit each: boxes of side < 1 level are disjoint
        else:
            best = self._nearest_within(rgb[candidate_rows, candidate_cols].astype(np.int32), candidate_bits)
        found = {}
        for k in np.unique(best[best >= 0]):
            pick = best == k
            kept = self._large_components(candidate_rows[pick], candidate_cols[pick])
            if kept is not None:
                found[int(k)] = kept
        return found

    def _nearest_within(self, values: np.ndarray, candidate_bits: np.ndarray) -> np.ndarray:
        """Returns each candidate's nearest colour index within epsilon, or -1."""
        best = np.full(len(values), -1, np.int8)
        best_distance = np.full(len(values), np.inf)
        for k in range(len(self.colours)):
            maybe = (candidate_bits & (1 << k)) != 0
            if not maybe.any():
                continue
            distance = np.full(len(values), np.inf)
            distance[maybe] = ((values[maybe] - self.colours[k]) ** 2).sum(axis=1)
            better = (distance < self._radius_sq) & (distance < best_distance)
            best[better] = k
            best_distance[better] = distance[better]
        return best

    def _large_components(self, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        if rows.size < self.min_component:
            return None
        # Label only the bounding box of this colour's pixels: components cannot leave it.
        r0, c0 = rows.min(), cols.min()
        mask = np.zeros((rows.max() - r0 + 1, cols.max() - c0 + 1), np.uint8)
        mask[rows - r0, cols - c0] = 1
        _, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
        keep = stats[:, cv2.CC_STAT_AREA] >= self.min_component
        keep[0] = False  # label 0 is the background
        kept = keep[labels[rows - r0, cols - c0]]
        return (rows[kept], cols[kept]) if kept.any() else None


class GoalMap:
    """The M x M x n goal map G: which cells held a pixel of each colour.

    Args:
        frame: the occupancy map's frame (the same cells).
        categories: n, the number of colours.
    """

    def __init__(self, frame: MapFrame, categories: int):
        self.frame = frame
        # Channel-first storage keeps one colour's cells contiguous; `grid` shows it as M x M x n.
        self._cells = np.zeros((categories, frame.size, frame.size), bool)
        self._sums = np.zeros((categories, 2))  # sum of (row, col) over non-zero cells
        self._counts = np.zeros(categories, np.int64)

    @property
    def grid(self) -> np.ndarray:
        """(M, M, n) bool view of the goal map."""
        return np.moveaxis(self._cells, 0, -1)

    def add(self, category: int, x: np.ndarray, y: np.ndarray) -> None:
        """Marks the cells holding start-frame points (x, y) [m] for a colour."""
        rows, cols = self.frame.to_index(x, y)
        inside = self.frame.inside(rows, cols)
        flat = np.unique(rows[inside] * self.frame.size + cols[inside])
        channel = self._cells[category].reshape(-1)
        new = flat[~channel[flat]]
        if new.size == 0:
            return
        channel[new] = True
        self._sums[category] += (np.sum(new // self.frame.size), np.sum(new % self.frame.size))
        self._counts[category] += new.size

    def localized(self, category: int) -> bool:
        """Returns whether any cell holds this colour."""
        return bool(self._counts[category])

    def estimate(self, category: int) -> tuple[float, float] | None:
        """Returns the start-frame (x, y) [m] of the mean non-zero cell, or None if none."""
        count = self._counts[category]
        if not count:
            return None
        row, col = self._sums[category] / count
        x, y = self.frame.to_world(row, col)
        return float(x), float(y)


class GoalLocalizer:
    """Detects colours in RGB, back-projects them with depth and caches them in a GoalMap.

    Args:
        config: the goals section of the configuration.
        camera: the RGB-D camera (RGB and depth share the pixel grid).
        frame: the map frame.
        colours: the category colours on 0..255, indexed by category id.
    """

    def __init__(self, config: GoalConfig, camera: PinholeCamera, frame: MapFrame,
                 colours: Sequence[Sequence[int]]):
        self.config = config
        self.camera = camera
        self.matcher = ColourMatcher(colours, config.epsilon, config.min_component)
        self.goal_map = GoalMap(frame, len(colours))
        self._right = camera.right_per_depth

    def observe(self, rgb: np.ndarray, depth: np.ndarray, pose: Pose, current_goal: int) -> None:
        """Adds one RGB-D frame taken at pose; maps every colour, or only current_goal."""
        only = None if self.config.cache_all_colours else (current_goal,)
        for category, (rows, cols) in self.matcher.detect(rgb, only).items():
            z = depth[rows, cols]
            # No return or no depth: the pixel's colour is real but its place is not.
            valid = self.camera.valid(z)
            if not valid.any():
                continue
            z = z[valid].astype(np.float64)
            x, y = pose.to_start_frame(z, -self._right[cols[valid]] * z)
            self.goal_map.add(category, x, y)
