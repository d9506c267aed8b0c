"""Long-run memory: many episodes in one process, alternating scenes, must keep memory flat.

Runs N episodes (cycling through an episode file, every episode in a different scene from the
previous one so that scenes and renderers are loaded and released each time) with a short step
limit, and prints the resident memory every REPORT episodes.

usage: python benchmarks/long_run_memory.py [EPISODES=episodes/val.json] [N=500] [MAX_STEPS=20]
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from sgolam_cli.sim.gl_backend import configure

configure()

from sgolam_cli.eval.runner import EpisodeRunner, RunSpec  # noqa: E402
from sgolam_cli.task.multion import TaskConfig  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402

REPORT = 50


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def interleave_scenes(episodes):
    """Round-robin over scenes, so consecutive episodes never share a scene."""
    by_scene: dict[str, list] = {}
    for ep in episodes:
        by_scene.setdefault(ep.scene_id, []).append(ep)
    queues = list(by_scene.values())
    order = []
    while any(queues):
        for q in queues:
            if q:
                order.append(q.pop(0))
    return order


def main() -> None:
    path = Path(sys.argv[1] if len(sys.argv) > 1 else "episodes/val.json")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 500
    max_steps = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    episodes = interleave_scenes(load_episodes(path, "scenes").episodes)
    runner = EpisodeRunner(RunSpec(Path("scenes"), "random", task_config=TaskConfig(max_steps=max_steps)))
    samples, start = [], time.perf_counter()
    for i in range(n):
        outcome = runner.run(i, episodes[i % len(episodes)])
        if outcome.error:
            raise SystemExit(outcome.error)
        if (i + 1) % REPORT == 0:
            samples.append(rss_mb())
            print(f"episodes {i + 1:4d}  rss {samples[-1]:7.1f} MB  ({time.perf_counter() - start:.0f} s)", flush=True)
    runner.close()
    first, last = samples[0], samples[-1]
    print(f"rss after {REPORT} episodes {first:.1f} MB, after {n}: {last:.1f} MB, growth {last - first:+.1f} MB "
          f"({(last - first) / max(n - REPORT, 1) * 1024:.1f} KB per episode)")


if __name__ == "__main__":
    main()
