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
computed only for those few candidate pixels, from tables of (v - c)^2 per channel and colour.

Sensor noise (not in the paper; only on a track whose TaskInfo reports it, so noiseless runs are
unchanged): under Gaussian RGB noise no pixel keeps its exact colour, so the image is median
filtered first and matched within a radius from the filtered noise's sigma, and each region so
found must show the colour's noisy mean over its own raw pixels, a far tighter test for a large
region (near-black shadows are not black goals); under depth noise a region's points far from
its median depth (edge pixels that read the surface behind) are dropped, and its heights and
extent are judged on quantiles, not extremes.
"""

from __future__ import annotations

import functools
import math
import statistics
from collections.abc import Iterable, Sequence

import cv2
import numpy as np

from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import GoalConfig
from sgolam_cli.agents.sgolam.mapping import MapFrame

_NORMAL_QUANTILES = 4096  # the grid that noisy_channel_moments averages the noise over
_BIT_INDEX = np.zeros(256, np.int8)  # k at 2^k: the colour of a one-bit table entry
_BIT_INDEX[1 << np.arange(8)] = np.arange(8)


class ColourMatcher:
    """Finds the pixels of each colour, in regions of at least min_component pixels.

    Args:
        colours: (n, 3) colours on 0..255, n <= 8 (one bit each in a uint8 table).
        epsilon: match radius on [0, 1] RGB, one for all colours or one per colour (the entry
            thresholded Habitat's shaded goals per colour).
        min_component: delta, smallest kept 8-connected region [px], one or one per colour.
    """

    def __init__(self, colours: Sequence[Sequence[int]], epsilon: float | Sequence[float],
                 min_component: int | Sequence[int]):
        self.colours = np.asarray(colours, np.int32).reshape(-1, 3)
        count = len(self.colours)
        if count > 8:
            raise ValueError(f"at most 8 colours fit a uint8 bit table, got {count}")
        self.min_components = _per_colour(min_component, count, "min_component").astype(np.int64)
        self._radius_sq = (_per_colour(epsilon, count, "epsilon") * 255.0) ** 2  # the same test on 0..255
        values = np.arange(256)[:, None]
        table = np.zeros((256, 3), np.uint8)
        for k, colour in enumerate(self.colours):
            table |= (np.abs(values - colour) ** 2 < self._radius_sq[k]).astype(np.uint8) << k
        # One table per channel: cv2.LUT on a split plane is faster than on the 3-channel image.
        self._channel_tables = tuple(np.ascontiguousarray(table[:, c]) for c in range(3))
        # (v - c)^2 per channel, colour and value: the exact distances become three gathers.
        self._square_tables = tuple(((values[:, 0] - self.colours[:, c:c + 1]) ** 2).astype(np.float64)
                                    for c in range(3))
        # Values are integers: under one level of radius, matching every channel is matching
        # exactly, so the table alone decides (the paper's epsilon = 0.001 is 0.255 levels).
        self._exact_per_channel = bool(np.all(self._radius_sq < 1.0))
        # Two colours' boxes meet where each channel has a value within both radii; where no two
        # meet (the eight corner colours under any radius short of 127.5 levels), a candidate's
        # one bit names its only possible colour.
        members = ((table[:, :, None] >> np.arange(count)) & 1).astype(np.int64)  # (value, channel, colour)
        meet = (np.einsum("vcj,vck->cjk", members, members) > 0).all(axis=0)
        self._disjoint_boxes = not np.any(meet & ~np.eye(count, dtype=bool))

    def detect(self, rgb: np.ndarray, categories: Iterable[int] | None = None) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        """Returns {category: (pixel rows, pixel cols)} of kept matches.

        Args:
            rgb: (H, W, 3) uint8 image.
            categories: only these colour indices (all when None).
        """
        return {k: (np.concatenate([rows for rows, _ in parts]), np.concatenate([cols for _, cols in parts]))
                for k, parts in self.detect_components(rgb, categories).items()}

    def detect_components(self, rgb: np.ndarray,
                          categories: Iterable[int] | None = None) -> dict[int, list[tuple[np.ndarray, np.ndarray]]]:
        """Returns {category: [(pixel rows, pixel cols) of each kept 8-connected region]}."""
        planes = cv2.split(np.ascontiguousarray(rgb))
        red, green, blue = (cv2.LUT(plane, table) for plane, table in zip(planes, self._channel_tables))
        bits = cv2.bitwise_and(cv2.bitwise_and(red, green), blue)
        if categories is not None:
            bits = cv2.bitwise_and(bits, int(sum(1 << k for k in categories)))
        if cv2.countNonZero(bits) == 0:
            return {}
        points = cv2.findNonZero(bits).reshape(-1, 2)
        candidate_rows, candidate_cols = points[:, 1], points[:, 0]
        flat = candidate_rows * bits.shape[1] + candidate_cols  # flat gathers are cheaper than (row, col) ones
        candidate_bits = bits.reshape(-1).take(flat)
        if self._exact_per_channel:
            best = _BIT_INDEX.take(candidate_bits)  # one bit each: boxes of side < 1 level are disjoint
        else:
            best = self._nearest_within([plane.reshape(-1).take(flat) for plane in planes], candidate_bits)
        found = {}
        counts = np.bincount(best + 1, minlength=len(self.colours) + 1)[1:]  # -1 (no colour) first
        for k in np.flatnonzero(counts >= self.min_components):  # too few pixels make no region
            pick = best == k
            kept = self._large_components(candidate_rows[pick], candidate_cols[pick], self.min_components[k])
            if kept:
                found[int(k)] = kept
        return found

    def _nearest_within(self, channels: Sequence[np.ndarray], candidate_bits: np.ndarray) -> np.ndarray:
        """Returns each candidate's nearest colour index within epsilon, or -1; of equally near
        colours the first.

        Args:
            channels: the candidates' red, green and blue values (uint8 each).
            candidate_bits: the candidates' table bits: the colours whose box holds them.
        """
        if self._disjoint_boxes:
            colour = _BIT_INDEX.take(candidate_bits)
            row = colour.astype(np.intp) * 256  # the colour's row of each flattened table
            distance = sum(table.reshape(-1).take(row + values) for table, values in zip(self._square_tables, channels))
            return np.where(distance < self._radius_sq.take(colour), colour, np.int8(-1))
        best = np.full(len(candidate_bits), -1, np.int8)
        best_distance = np.full(len(candidate_bits), np.inf)
        present = int(np.bitwise_or.reduce(candidate_bits))
        for k in (k for k in range(len(self.colours)) if present >> k & 1):
            maybe = np.flatnonzero(candidate_bits & np.uint8(1 << k))
            distance = sum(table[k].take(values.take(maybe)) for table, values in zip(self._square_tables, channels))
            better = (distance < self._radius_sq[k]) & (distance < best_distance.take(maybe))
            best[maybe[better]] = k
            best_distance[maybe[better]] = distance[better]
        return best

    @staticmethod
    def _large_components(rows: np.ndarray, cols: np.ndarray, min_component: int) -> list[tuple[np.ndarray, np.ndarray]]:
        # Label only the bounding box of this colour's pixels: components cannot leave it.
        mask, r0, c0 = _box_mask(rows, cols)
        # The same labels as connectedComponentsWithStats, at a fraction of its cost; the areas
        # are counts of the pixels' labels.
        count, labels = cv2.connectedComponents(mask, connectivity=8)
        label = labels.reshape(-1).take((rows - r0) * mask.shape[1] + (cols - c0))
        keep = np.flatnonzero(np.bincount(label, minlength=count) >= min_component)
        keep = keep[keep > 0]  # label 0 is the background
        picks = (label == k for k in keep)
        return [(rows[pick], cols[pick]) for pick in picks]


def median_sigma(sigma: float, samples: int) -> float:
    """Returns the standard deviation of the median of `samples` draws of noise of sigma (the
    asymptotic sqrt(pi / 2) sigma / sqrt(samples))."""
    return math.sqrt(math.pi / 2) * sigma / math.sqrt(samples)


def noisy_match_radius(epsilon: float | Sequence[float], intensity: float, kernel: int, sigmas: float) -> np.ndarray:
    """Returns the match radius per colour on [0, 1] RGB for an image median filtered over
    kernel x kernel pixels whose channels had Gaussian noise of sigma intensity: sigmas times
    the filtered noise's sigma, or epsilon where that is wider."""
    return np.maximum(np.asarray(epsilon, np.float64), sigmas * median_sigma(intensity, kernel * kernel))


@functools.lru_cache(maxsize=64)
def noisy_channel_moments(value: int, intensity: float) -> tuple[float, float]:
    """Returns the mean and standard deviation of a channel of value (0..255) under Gaussian RGB
    noise of sigma intensity on [0, 1], as the published model draws it (scaled by 255,
    clipped, the fraction dropped), over a grid of normal quantiles."""
    normal = statistics.NormalDist()
    quantiles = np.array([normal.inv_cdf((i + 0.5) / _NORMAL_QUANTILES) for i in range(_NORMAL_QUANTILES)])
    levels = np.clip(value + np.floor(255.0 * intensity * quantiles), 0, 255)
    return float(levels.mean()), float(levels.std())


def colour_noise_moments(colour: Sequence[int], intensity: float) -> np.ndarray:
    """Returns the (3, 2) mean and standard deviation of each channel of colour (0..255) under
    Gaussian RGB noise of sigma intensity (noisy_channel_moments)."""
    return np.array([noisy_channel_moments(int(c), float(intensity)) for c in colour])


def region_has_colour(pixels: np.ndarray, moments: np.ndarray, epsilon: float, sigmas: float) -> bool:
    """Returns whether a region's noisy pixels (n, 3, uint8) are of the colour whose
    colour_noise_moments are moments: their mean is within sigmas standard errors (Euclidean
    over the channels, in units of each channel's standard error) of what the colour gives
    under the noise, or within epsilon [0, 1 RGB] of it. Over a region the mean is far sharper
    than the filtered image: a near-black shadow (a few levels above 0) passes the filtered
    image's radius, not this."""
    # The integer sum is exact, so this is the float mean to the bit, without a float copy.
    offset = pixels.sum(axis=0) / len(pixels) - moments[:, 0]
    errors = moments[:, 1] / math.sqrt(len(pixels))
    return bool(np.linalg.norm(offset / errors) <= sigmas or np.linalg.norm(offset) <= epsilon * 255.0)


def depth_inliers(z: np.ndarray, margin: float) -> np.ndarray:
    """Returns the mask of depths within margin [m] of their median."""
    return np.abs(z - np.median(z)) <= margin


def _box_mask(rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, int, int]:
    """Returns (mask, r0, c0): a uint8 mask of the cells' bounding box, 1 at each cell."""
    r0, c0 = rows.min(), cols.min()
    mask = np.zeros((rows.max() - r0 + 1, cols.max() - c0 + 1), np.uint8)
    mask.reshape(-1)[(rows - r0) * mask.shape[1] + (cols - c0)] = 1
    return mask, r0, c0


def _per_colour(value: float | Sequence[float], count: int, name: str) -> np.ndarray:
    """Returns one value per colour: a scalar for all, or a sequence of exactly count."""
    values = np.asarray(value, np.float64)
    if values.ndim == 0:
        values = np.full(count, values)
    if values.shape != (count,):
        raise ValueError(f"{name}: one value or {count} (one per colour), got {len(values)}")
    return values


class GoalMap:
    """The M x M x n goal map G: which cells held a pixel of each colour.

    Args:
        frame: the occupancy map's frame (the same cells).
        categories: n, the number of colours.
        estimate: "mean" (the paper: the mean of a colour's cells) or "cluster" (the mean of its
            largest cluster of cells, so a stray detection elsewhere does not pull it away).
    """

    def __init__(self, frame: MapFrame, categories: int, estimate: str = "mean"):
        self.frame = frame
        self._rule = estimate
        # Channel-first storage keeps one colour's cells contiguous; `grid` shows it as M x M x n.
        self._cells = np.zeros((categories, frame.size, frame.size), bool)
        self._vetoed = np.zeros((categories, frame.size, frame.size), bool)  # cells of rejected regions
        self._sums = np.zeros((categories, 2))  # sum of (row, col) over non-zero cells
        self._counts = np.zeros(categories, np.int64)
        self._estimates: dict[int, tuple[float, float]] = {}  # cached until the channel changes

    @property
    def grid(self) -> np.ndarray:
        """(M, M, n) bool view of the goal map."""
        return np.moveaxis(self._cells, 0, -1)

    def add(self, category: int, x: np.ndarray, y: np.ndarray) -> None:
        """Marks the cells holding start-frame points (x, y) [m] for a colour (not vetoed ones)."""
        flat = self._flat_cells(x, y)
        channel = self._cells[category].reshape(-1)
        new = flat[~channel[flat] & ~self._vetoed[category].reshape(-1)[flat]]
        if new.size:
            channel[new] = True
            self._count(category, new, +1)

    def veto(self, category: int, x: np.ndarray, y: np.ndarray) -> None:
        """Clears the cells holding points (x, y) [m] of a region that is not the goal, for good."""
        flat = self._flat_cells(x, y)
        self._vetoed[category].reshape(-1)[flat] = True
        channel = self._cells[category].reshape(-1)
        held = flat[channel[flat]]
        if held.size:
            channel[held] = False
            self._count(category, held, -1)

    def _flat_cells(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        rows, cols = self.frame.to_index(x, y)
        inside = self.frame.inside(rows, cols)
        return np.unique(rows[inside] * self.frame.size + cols[inside])

    def _count(self, category: int, flat: np.ndarray, sign: int) -> None:
        self._sums[category] += sign * np.array((np.sum(flat // self.frame.size), np.sum(flat % self.frame.size)))
        self._counts[category] += sign * flat.size
        self._estimates.pop(category, None)

    def localized(self, category: int) -> bool:
        """Returns whether any cell holds this colour."""
        return bool(self._counts[category])

    def estimate(self, category: int) -> tuple[float, float] | None:
        """Returns the start-frame (x, y) [m] of the goal by the estimate rule, or None if none."""
        count = self._counts[category]
        if not count:
            return None
        if category not in self._estimates:
            row, col = self._sums[category] / count if self._rule == "mean" else self._largest_cluster_mean(category)
            x, y = self.frame.to_world(row, col)
            self._estimates[category] = (float(x), float(y))
        return self._estimates[category]

    def _largest_cluster_mean(self, category: int) -> tuple[float, float]:
        rows, cols = np.nonzero(self._cells[category])
        mask, r0, c0 = _box_mask(rows, cols)
        # Cells of one cylinder's surface lie within its 0.3 m; the 5 x 5 dilation joins cells up to
        # four empty cells apart (20 cm at 5 cm cells).
        joined = cv2.dilate(mask, np.ones((5, 5), np.uint8))
        _, labels, stats, _ = cv2.connectedComponentsWithStats(joined, connectivity=8)
        label = labels[rows - r0, cols - c0]
        sizes = np.bincount(label, minlength=len(stats))
        pick = label == int(np.argmax(sizes))  # ties: the lowest label, a fixed scan order
        return float(rows[pick].mean()), float(cols[pick].mean())


class GoalLocalizer:
    """Detects colours in RGB, back-projects them with depth and caches them in a GoalMap.

    Only points between goals.min_height and goals.max_height count (the entry projected goal
    pixels from 0.8 m below the camera to its height). With goals.shape_check, a colour region
    must also look like a goal cylinder as a whole: a region that reaches outside that band or
    spreads wider than goals.max_width is no goal, and its cells are vetoed for that colour; one
    narrower than goals.min_width (a table leg, an edge), or whose top is in view but below
    goals.min_top_height (a white cabinet), is left out.

    Args:
        config: the goals section of the configuration.
        camera: the RGB-D camera (RGB and depth share the pixel grid).
        frame: the map frame.
        colours: the colours to match on 0..255, indexed by category id (prototypes).
        also: more colours a category may show, indexed alike (the primaries, where they differ
            from the prototypes): matched too, with the same radius, as that category.
        rgb_noise: the track's Gaussian RGB noise intensity (0: none): the image is median
            filtered (goals.rgb_denoise_kernel) and matched within noisy_match_radius, and a
            region counts only if region_has_colour.
        depth_noise: the track's depth noise multiplier (0: none): regions keep only their
            depth_inliers (goals.depth_outlier_margin), and the shape check judges quantiles
            (goals.depth_noise_quantile).
    """

    def __init__(self, config: GoalConfig, camera: PinholeCamera, frame: MapFrame,
                 colours: Sequence[Sequence[int]], rgb_noise: float = 0.0, depth_noise: float = 0.0,
                 also: Sequence[Sequence[int]] = ()):
        self.config = config
        self.camera = camera
        count = len(np.asarray(colours).reshape(-1, 3))
        self._epsilons = _per_colour(config.colour_epsilon or config.epsilon, count, "epsilon")
        self._rgb_noise = rgb_noise
        self._depth_margin = config.depth_outlier_margin if depth_noise > 0 else 0.0
        self._shape_quantile = config.depth_noise_quantile if depth_noise > 0 else 0.0
        # A matcher per colour set: (matcher, its colours' category ids, their noise moments).
        self._matchers = [self._matcher(colours, list(range(count)))]
        extra = [k for k in range(len(also)) if tuple(also[k]) != tuple(colours[k])]
        if extra:  # also the other colours a category may show (the primaries besides prototypes)
            self._matchers.append(self._matcher([also[k] for k in extra], extra))
        self.goal_map = GoalMap(frame, count, config.estimate)
        self._right = camera.right_per_depth
        self._up = camera.up_per_depth

    def _matcher(self, colours: Sequence[Sequence[int]], ids: list[int]) -> tuple[ColourMatcher, list[int], list]:
        config, epsilon = self.config, self._epsilons[ids]
        minimum = _per_colour(config.colour_min_component or config.min_component, len(self._epsilons),
                              "min_component")[ids]
        moments = []
        if self._rgb_noise > 0:
            epsilon = noisy_match_radius(epsilon, self._rgb_noise, config.rgb_denoise_kernel, config.rgb_noise_sigmas)
            moments = [colour_noise_moments(colour, self._rgb_noise) for colour in colours]
        return ColourMatcher(colours, epsilon, minimum), ids, moments

    def observe(self, rgb: np.ndarray, depth: np.ndarray, pose: Pose, current_goal: int) -> None:
        """Adds one RGB-D frame taken at pose; maps every colour, or only current_goal."""
        config = self.config
        noisy = self._rgb_noise > 0
        filtered = cv2.medianBlur(np.ascontiguousarray(rgb), config.rgb_denoise_kernel) if noisy else rgb
        for matcher, ids, moments in self._matchers:
            only = None if config.cache_all_colours else [ids.index(current_goal)] if current_goal in ids else []
            for index, regions in matcher.detect_components(filtered, only).items():
                self._add_regions(ids[index], regions, rgb, depth, pose, moments[index] if noisy else None)

    def _add_regions(self, category: int, regions: list[tuple[np.ndarray, np.ndarray]], rgb: np.ndarray,
                     depth: np.ndarray, pose: Pose, moments: np.ndarray | None) -> None:
        config = self.config
        for rows, cols in regions:
            if moments is not None and not region_has_colour(
                    rgb.reshape(-1, 3).take(rows * rgb.shape[1] + cols, axis=0), moments,
                    self._epsilons[category], config.rgb_noise_sigmas):
                continue
            z = depth[rows, cols]
            # No return or no depth: the pixel's colour is real but its place is not.
            valid = self.camera.valid(z)
            if self._depth_margin and valid.any():
                valid[valid] = depth_inliers(z[valid], self._depth_margin)
            if not valid.any():
                continue
            rows, cols, z = rows[valid], cols[valid], z[valid].astype(np.float64)
            height = self.camera.camera_height + self._up[rows] * z
            forward, left = z, -self._right[cols] * z
            in_band = (height >= config.min_height) & (height <= config.max_height)
            if config.max_range > 0:  # the entry's egocentric window: a square round the agent
                in_band &= (forward < config.max_range) & (np.abs(left) < config.max_range)
            if config.shape_check:
                verdict = shape_verdict(config, height, forward, left, rows.min() > 0, self._shape_quantile)
                if verdict == "veto":
                    self.goal_map.veto(category, *pose.to_start_frame(forward, left))
                if verdict != "goal":
                    continue
            if in_band.any():
                self.goal_map.add(category, *pose.to_start_frame(forward[in_band], left[in_band]))


def shape_verdict(config: GoalConfig, height: np.ndarray, forward: np.ndarray, left: np.ndarray,
                  top_in_view: bool, quantile: float = 0.0) -> str:
    """Returns what a colour region's points say (goals.shape_check): "veto" (reaching outside
    the height band, or wider than max_width: no goal), "none" (narrower than min_width, a leg or
    an edge or a goal seen through a slit; or its top is in view and below min_top_height, a
    box; no evidence either way) or "goal".

    Args:
        height, forward, left: the region's points [m above the floor, m ahead, m to the left].
        top_in_view: the region does not touch the image's first row.
        quantile: 0 judges the band and the extent on the extreme points; q > 0 the band's
            floor and the extent on the q and 1 - q quantiles, so a few noisy depths cannot veto
            a goal. The band's top stays the highest point: a depth error moves a point's height
            by its ray's slope times the error, large far below the camera, small at a goal's
            top 0.12 m above it, so the top is judged as without noise (a taller dark appliance
            reaches above it).
    """
    if quantile > 0:
        # One call for all three (the same numbers as one each): (low, high) x (height, forward, left).
        (low, low_forward, low_left), (_, high_forward, high_left) = np.quantile(
            np.stack((height, forward, left)), (quantile, 1 - quantile), axis=1)
        in_band = config.min_height <= low and height.max() <= config.max_height
        spread = math.hypot(high_forward - low_forward, high_left - low_left)
    else:
        in_band = bool(((height >= config.min_height) & (height <= config.max_height)).all())
        spread = _spread(forward, left)
    if not in_band or spread > config.max_width:
        return "veto"
    if spread < config.min_width:
        return "none"
    if height.max() < config.min_top_height and top_in_view:
        return "none"  # an occluded goal would be rare
    return "goal"


def _spread(forward: np.ndarray, left: np.ndarray) -> float:
    """Returns the largest horizontal extent [m] of points: the diagonal of their box."""
    return float(math.hypot(np.ptp(forward), np.ptp(left)))
