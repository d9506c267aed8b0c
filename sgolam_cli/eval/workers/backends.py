"""Where a run's episodes run: the one place that picks a backend and a pool for it.

``local`` runs one worker in this process, or several as spawned processes
(``process_pool``); ``ray`` runs one Ray actor per worker (``ray_pool``), on a cluster or on a
local Ray instance. Every backend runs ``runner.EpisodeRunner``, so the rows, actions and
pictures are the same whichever runs them.
"""

from __future__ import annotations

import os
from collections.abc import Callable

from sgolam_cli.errors import InputError
from sgolam_cli.eval.workers.process_pool import ProcessPool
from sgolam_cli.eval.runner import EpisodeOutcome, EpisodeRunner, RunSpec
from sgolam_cli.eval.workers.scheduler import dispatch, scene_order
from sgolam_cli.world.dataset.episodes import Episode

BACKENDS = ("local", "ray")


def check_backend(backend: str, address: str | None) -> None:
    """Refuse an unknown backend, an address without Ray, and Ray when it is not installed."""
    if backend not in BACKENDS:
        raise InputError("--backend", f"unknown backend {backend!r}", fix="use one of " + ", ".join(BACKENDS))
    if address and backend != "ray":
        raise InputError("--address", "is the address of a Ray cluster", fix="add --backend ray, or drop --address")
    if backend == "ray":
        from sgolam_cli.eval.workers.ray_pool import import_ray

        import_ray()


def run_all(spec: RunSpec, items: list[tuple[int, Episode]], workers: int | None,
            on_done: Callable[[EpisodeOutcome], None], backend: str = "local",
            address: str | None = None) -> None:
    """Run every (index, episode) on this many workers, calling on_done as each finishes.

    Args:
        workers: how many; None is this machine's cores (local) or the Ray cluster's CPUs.
        backend: "local" (this process for one worker, else spawned processes) or "ray"
            (one Ray actor per worker, on the cluster at ``address``, or a local one).
        address: the Ray cluster ("auto", "ray://host:10001", "host:6379"); None starts one here.
    """
    if backend == "ray":
        from sgolam_cli.eval.workers.ray_pool import RayPool  # Ray is optional: imported only when asked for

        pool = RayPool(spec, workers, address)
        dispatch(pool, items, on_done)
        return
    workers = workers or os.cpu_count() or 1
    if workers <= 1 or len(items) <= 1:
        runner = EpisodeRunner(spec)
        try:
            for index, episode in scene_order(items):
                on_done(runner.run(index, episode))
        finally:
            runner.close()
        return
    dispatch(ProcessPool(spec, min(workers, len(items))), items, on_done)
