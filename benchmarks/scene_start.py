"""Benchmark of a worker's scene start, part by part, in a fresh spawned process as eval's workers are.

A worker that switches to a scene loads its layout, checks and compiles its scene.xml, builds the
navigation map and the static visibility graph (on the first goal distance), the kinematic body
and a renderer. This times each part per scene, over every scene of a split, and prints the mean,
median and p95 per part and of their sum (the first scene of a process also pays the imports'
first use and the GL library's start; it is shown apart and left out of the statistics).

usage: python benchmarks/scene_start.py [ROOT=scenes] [SPLIT=val] [ROUNDS=2]

ROUNDS passes over the split run in the same process, so with the navigation cache on, the first
pass may fill it and the later ones read it (``SGOLAM_NO_CACHE=1`` times the build every time).
"""

from __future__ import annotations

import multiprocessing
import sys
import time
from pathlib import Path

import numpy as np

PARTS = ("layout", "scene_xml", "navigation", "static_graph", "body", "compile", "renderer")


def time_parts(root: str, scene_ids: list[str], rounds: int) -> list[dict[str, float]]:
    """Seconds per part for each scene start, in this process (run it in a spawned one)."""
    from sgolam_cli.sim import gl_backend

    gl_backend.configure()
    import mujoco

    from sgolam_cli.sim.body import layout_body
    from sgolam_cli.sim.renderer import SceneRenderer
    from sgolam_cli.world.nav.navigation import NavigationMap
    from sgolam_cli.world.scene_store import load_layout, scene_xml

    starts = []
    renderer = None
    for _ in range(rounds):
        for scene_id in scene_ids:
            t, parts = time.perf_counter(), {}

            def lap(name: str) -> None:
                nonlocal t
                now = time.perf_counter()
                parts[name], t = now - t, now

            if renderer is not None:
                renderer.close()  # as the worker does before the next scene
            layout = load_layout(root, scene_id)
            lap("layout")
            xml = scene_xml(root, scene_id)
            lap("scene_xml")
            nav = NavigationMap(layout.free_floor())
            lap("navigation")
            nav.edge_i  # the static graph, built on the episode's first goal distance
            lap("static_graph")
            layout_body(layout, radius=nav.agent_radius)
            lap("body")
            model = mujoco.MjModel.from_xml_path(str(xml))
            lap("compile")
            renderer = SceneRenderer(model)
            lap("renderer")
            starts.append(parts)
    if renderer is not None:
        renderer.close()
    return starts


def summary(starts: list[dict[str, float]]) -> list[str]:
    """Lines: per part and in total, mean, median and p95 [ms] over the scene starts."""
    lines = [f"{'part':<13} {'mean':>8} {'median':>8} {'p95':>8}  [ms]"]
    for name in (*PARTS, "total"):
        v = np.array([sum(s.values()) if name == "total" else s[name] for s in starts]) * 1e3
        lines.append(f"{name:<13} {v.mean():8.1f} {np.median(v):8.1f} {np.percentile(v, 95):8.1f}")
    return lines


def main(root: str = "scenes", split: str = "val", rounds: str = "2") -> None:
    from sgolam_cli.world.scene_store import list_scenes

    scene_ids = list_scenes(root, split)
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        starts = pool.apply(time_parts, (root, scene_ids, int(rounds)))
    first = starts.pop(0)
    print(f"{root}/{split}: {len(scene_ids)} scenes x {rounds} rounds in a spawned process; "
          f"the first start {1e3 * sum(first.values()):.0f} ms is left out")
    per_round = len(scene_ids)
    if int(rounds) > 1 and len(starts) >= per_round:
        for label, part in (("first round", starts[:per_round - 1]), ("later rounds", starts[per_round - 1:])):
            print(f"-- {label} ({len(part)} starts)")
            print("\n".join(summary(part)))
    else:
        print("\n".join(summary(starts)))


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    main(*sys.argv[1:])
