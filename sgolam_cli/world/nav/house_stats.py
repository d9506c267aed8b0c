"""House statistics as the HM3D paper defines them, computed from a layout, so that our scenes can
be set beside Matterport3D's (``benchmarks/house_stats.py`` prints the table).

The definitions are those of facebookresearch/habitat-matterport3d-dataset,
scale_comparison/metrics.py (the code behind the HM3D paper's Table 1):

- navigable area: the navmesh area for a cylinder of radius 0.1 m and height 1.5 m; ours is the
  free floor eroded by the agent radius (``NavigationMap.area``), the same body.
- navigation complexity: the largest geodesic / Euclidean distance ratio over random pairs of
  navigable points on one floor.
- scene clutter: the area of the scene's surfaces within 0.5 m of the navmesh, over the navmesh
  area. Our surfaces are few and known, so instead of a mesh search: the floor near the navmesh,
  each obstacle's side up to the height where it leaves the 0.5 m, and low furniture tops.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
import shapely
from shapely.geometry import Polygon

from sgolam_cli.world.layout import Layout
from sgolam_cli.world.nav.navigation import NavigationMap

CLUTTER_REACH = 0.5  # HM3D's closeness threshold [m]
SIDE_STEP = 0.05  # obstacle sides are measured every this many metres
MEAN_RATIO_MIN_DISTANCE = 1.0  # [m] (why: pairs a wall's width apart have ratios in the hundreds)


@dataclass(frozen=True)
class HouseStats:
    """One scene's statistics; areas in m^2."""

    navigable_area: float
    rooms: int
    navigable_per_room: float
    clutter: float
    navigation_complexity: float
    mean_geodesic_ratio: float  # over pairs at least MEAN_RATIO_MIN_DISTANCE apart


def navigable_area(layout: Layout) -> float:
    """HM3D's navigable area of a layout [m^2] (the free floor eroded by the agent radius)."""
    return NavigationMap(layout.free_floor()).area


def house_stats(layout: Layout, *, sources: int = 20, targets: int = 50, seed: int = 0) -> HouseStats:
    """The statistics of one layout; the geodesic ratios over sources x targets seeded pairs."""
    nav = NavigationMap(layout.free_floor())
    ratios, distances = _distance_ratios(nav, np.random.default_rng(seed), sources, targets)
    far = distances >= MEAN_RATIO_MIN_DISTANCE
    rooms = len(layout.rooms)
    return HouseStats(
        navigable_area=nav.area, rooms=rooms,
        navigable_per_room=nav.area / rooms if rooms else math.nan,
        clutter=clutter(layout, nav),
        navigation_complexity=float(ratios.max()) if len(ratios) else math.nan,
        mean_geodesic_ratio=float(ratios[far].mean()) if far.any() else math.nan,
    )


def _distance_ratios(nav: NavigationMap, rng: np.random.Generator, sources: int,
                     targets: int) -> tuple[np.ndarray, np.ndarray]:
    """Geodesic / Euclidean ratios and Euclidean distances of random pairs in the largest part of
    the navigable floor (HM3D skips disconnected pairs; ours are all connected)."""
    ratios, distances = [], []
    ends = nav.sample_points(rng, targets)
    for start in nav.sample_points(rng, sources):
        to_start = nav.distance_field(start)
        for end in ends:
            euclidean = math.dist(start, end)
            geodesic = to_start(end)
            if euclidean > 1e-6 and math.isfinite(geodesic):
                ratios.append(geodesic / euclidean)
                distances.append(euclidean)
    return np.array(ratios), np.array(distances)


def clutter(layout: Layout, nav: NavigationMap) -> float:
    """HM3D's scene clutter of a layout: surface area within CLUTTER_REACH of the navigable floor
    (the floor, obstacle sides, furniture tops) over the navigable area."""
    if nav.area <= 0:
        return math.nan
    near = nav.region.buffer(CLUTTER_REACH)
    free = layout.free_floor()
    floor = free.intersection(near).area
    return (floor + _side_area(layout, nav) + _top_area(layout, nav)) / nav.area


def _side_area(layout: Layout, nav: NavigationMap) -> float:
    """The obstacles' vertical sides (walls, furniture, the outer shell's inside) within reach: at
    horizontal distance d from the navigable floor a side is within reach up to sqrt(r^2 - d^2)."""
    edge = shapely.segmentize(layout.free_floor().boundary, SIDE_STEP)
    points, lengths = [], []
    for line in shapely.get_parts(edge):
        xy = np.asarray(line.coords)
        points.append((xy[1:] + xy[:-1]) / 2)
        lengths.append(np.hypot(*(xy[1:] - xy[:-1]).T))
    mids, length = np.concatenate(points), np.concatenate(lengths)
    d = shapely.distance(nav.region, shapely.points(mids))
    reach = np.sqrt(np.maximum(CLUTTER_REACH**2 - d**2, 0.0))
    return float((np.minimum(reach, _obstacle_height(layout, mids)) * length).sum())


def _obstacle_height(layout: Layout, points: np.ndarray) -> np.ndarray:
    """Height of what stands at each point of the free floor's edge: the tallest piece of furniture
    touching it, else a wall."""
    height = np.full(len(points), layout.wall_height)
    if not layout.furniture:
        return height
    pieces = [Polygon(f.footprint) for f in layout.furniture]
    point_idx, piece_idx = shapely.STRtree(pieces).query(shapely.points(points), predicate="dwithin",
                                                          distance=1e-6)
    tallest = np.zeros(len(points))
    np.maximum.at(tallest, point_idx, np.array([layout.furniture[i].height for i in piece_idx]))
    return np.where(tallest > 0, tallest, height)


def _top_area(layout: Layout, nav: NavigationMap) -> float:
    """Tops of furniture lower than the reach, within sqrt(r^2 - h^2) of the navigable floor."""
    area = 0.0
    for piece in layout.furniture:
        if piece.height < CLUTTER_REACH:
            reach = math.sqrt(CLUTTER_REACH**2 - piece.height**2)
            area += Polygon(piece.footprint).intersection(nav.region.buffer(reach)).area
    return area


def summarize(stats: list[HouseStats]) -> dict[str, tuple[float, float, float, float]]:
    """(mean, median, min, max) of each statistic over scenes, by field name."""
    return {f.name: (float(np.mean(v)), float(np.median(v)), float(np.min(v)), float(np.max(v)))
            for f in fields(HouseStats) for v in [np.array([getattr(s, f.name) for s in stats], float)]}
