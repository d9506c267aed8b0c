"""Benchmark of the exact geodesics: graph build, leg queries, per-step goal distance queries.

usage: python benchmarks/geodesics.py [EPISODES=episodes/val.json] [ROOT=scenes] [COUNT=30]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.world.nav.navigation import Disc, NavigationMap
from sgolam_cli.world.scene_store import load_layout


def bench_geodesic(episodes_path: Path, root: Path, episodes: int = 30, seed: int = 0) -> dict[str, float]:
    """Mean and median timings [ms] over the first episodes of a file: ``build_ms`` (a scene's static
    visibility graph), ``leg_ms`` (one leg, cylinders included, first query of its obstacle set),
    ``field_ms`` (a goal's distance field) and ``step_query_ms`` (distance from a random navigable
    point to a goal, as the task asks it on FOUND)."""
    eps = load_episodes(episodes_path, root).episodes[:episodes]
    rng = np.random.default_rng(seed)
    navs: dict[str, NavigationMap] = {}
    build, leg, field, query = [], [], [], []
    for ep in eps:
        if ep.scene_id not in navs:
            t = time.perf_counter()
            navs[ep.scene_id] = NavigationMap(load_layout(root, ep.scene_id).free_floor())
            build.append(time.perf_counter() - t)
        nav = navs[ep.scene_id]
        goal = ep.goals[0]
        others = tuple(Disc(c.position[0], c.position[1], c.radius) for c in ep.cylinders if c is not goal)
        t = time.perf_counter()
        nav.geodesic(ep.start_position[:2], goal.position[:2], others)
        leg.append(time.perf_counter() - t)
        t = time.perf_counter()
        dist = nav.distance_field(goal.position[:2], others)
        field.append(time.perf_counter() - t)
        for p in nav.sample_points(rng, 20):
            t = time.perf_counter()
            dist(p)
            query.append(time.perf_counter() - t)
    ms = lambda v: (float(np.mean(v)) * 1e3, float(np.median(v)) * 1e3)  # noqa: E731
    return {"scenes": float(len(navs)), "build_ms": ms(build), "leg_ms": ms(leg), "field_ms": ms(field),
            "step_query_ms": ms(query), "step_query_p95_ms": float(np.percentile(query, 95)) * 1e3}


def main(episodes: str = "episodes/val.json", root: str = "scenes", count: str = "30") -> None:
    figures = bench_geodesic(Path(episodes), Path(root), int(count))
    print(f"{episodes}: {int(figures.pop('scenes'))} scenes; p95 of a step query "
          f"{figures.pop('step_query_p95_ms'):.3f} ms")
    for name, (mean, median) in figures.items():
        print(f"  {name:<14} mean {mean:8.3f}  median {median:8.3f}")


if __name__ == "__main__":
    main(*sys.argv[1:])
