"""Error of the reward's distance grid (world/nav/distance_grid.py) against the exact geodesic query.

usage: python benchmarks/distance_grid_error.py [POINTS=40] [EPISODES=episodes/val.json,episodes/minival.json]

For every goal of every episode: a grid built as the Gymnasium env builds it, and POINTS random
navigable points of the scene (with that episode's cylinders) each with a neighbour one
MOVE_FORWARD (0.25 m) away in a random direction. Prints, over all points, the median, p95 and
max of the absolute error [cm] and relative error [%] of the distance, and of the absolute error
of the step's distance decrease (what the reward adds) [mm]; how many points the grid left to
the exact query (NaN), and the grid's build time.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from sgolam_cli.world.nav.distance_grid import FloorRaster
from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.world.nav.navigation import Disc, NavigationMap
from sgolam_cli.world.scene_store import load_layout

STEP = 0.25  # [m], a MOVE_FORWARD


def point_pairs(nav: NavigationMap, discs: tuple[Disc, ...], count: int,
                rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """count navigable points and, for each, a navigable point a step away in sight of it."""
    firsts, seconds, have = [], [], 0
    while have < count:
        a = nav.sample_points(rng, 4 * count)
        heading = rng.uniform(-np.pi, np.pi, len(a))
        b = a + STEP * np.stack([np.cos(heading), np.sin(heading)], 1)
        ok = nav.is_navigable(a, discs) & nav.is_navigable(b, discs) & nav.covers_segments(a, b)
        firsts.append(a[ok]), seconds.append(b[ok])
        have += int(ok.sum())
    return np.concatenate(firsts)[:count], np.concatenate(seconds)[:count]


def measure(episode_files: list[Path], root: Path, points: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    navs: dict[str, tuple[NavigationMap, FloorRaster]] = {}
    absolute, relative, step, builds, unanswered = [], [], [], [], 0
    for path in episode_files:
        for ep in load_episodes(path, root).episodes:
            if ep.scene_id not in navs:
                nav = NavigationMap(load_layout(root, ep.scene_id).free_floor())
                navs[ep.scene_id] = nav, FloorRaster(nav)
            nav, raster = navs[ep.scene_id]
            for goal in ep.goals:
                discs = tuple(Disc(c.position[0], c.position[1], c.radius) for c in ep.cylinders if c is not goal)
                t = time.perf_counter()
                grid = raster.distance_grid(goal.position[:2], discs)
                builds.append(time.perf_counter() - t)
                exact = nav.distance_field(goal.position[:2], discs)
                a, b = point_pairs(nav, discs, points, rng)
                ea, eb = np.array([exact(p) for p in a]), np.array([exact(p) for p in b])
                ga, gb = grid.at(a), grid.at(b)
                unanswered += int(np.isnan(ga).sum() + np.isnan(gb).sum())
                ok = np.isfinite(ea) & np.isfinite(eb) & np.isfinite(ga) & np.isfinite(gb)
                absolute.append(np.abs(ga[ok] - ea[ok]))
                relative.append(absolute[-1] / ea[ok])
                step.append(np.abs((ga[ok] - gb[ok]) - (ea[ok] - eb[ok])))
    return {"absolute_cm": 100 * np.concatenate(absolute), "relative_pct": 100 * np.concatenate(relative),
            "step_decrease_mm": 1000 * np.concatenate(step), "build_ms": 1000 * np.array(builds),
            "unanswered": np.array([unanswered])}


def main(points: str = "40", episodes: str = "episodes/val.json,episodes/minival.json") -> None:
    files = [Path(p) for p in episodes.split(",")]
    result = measure(files, Path("scenes"), int(points))
    n = len(result["absolute_cm"])
    print(f"{n} points, {len(result['build_ms'])} goals of {', '.join(map(str, files))}")
    for key in ("absolute_cm", "relative_pct", "step_decrease_mm", "build_ms"):
        v = result[key]
        print(f"  {key:17s} median {np.median(v):7.3f}  p95 {np.percentile(v, 95):7.3f}  max {v.max():7.3f}")
    print(f"  left to the exact query (NaN): {int(result['unanswered'][0])} of {2 * n} queries")


if __name__ == "__main__":
    main(*sys.argv[1:])
