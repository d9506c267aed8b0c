"""Which worker runs which episode: scene-affine hand-out, and the dispatch loop over a pool.

A ``WorkerPool`` (``process_pool.ProcessPool``, ``ray_pool.RayPool``) runs one episode per worker
at a time; ``dispatch`` keeps every worker busy, and a ``SceneScheduler`` hands each free worker
its next episode, preferring one more episode of the scene it has loaded, so a scene is loaded
about once per worker that needs it. Every finished episode goes to a callback at once, in
completion order; reports sort rows back into the episode file's order.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Protocol

from sgolam_cli.eval.runner import EpisodeOutcome
from sgolam_cli.world.dataset.episodes import Episode


class RunStopped(Exception):
    """Raised by a caller's on_done to stop a run: no new episode starts (see dispatch)."""


def scene_order(items: list[tuple[int, Episode]]) -> list[tuple[int, Episode]]:
    """Episodes grouped by scene (scenes in order of first appearance), file order within a scene."""
    first: dict[str, int] = {}
    for pos, (_, ep) in enumerate(items):
        first.setdefault(ep.scene_id, pos)
    return sorted(items, key=lambda item: (first[item[1].scene_id], item[0]))


class SceneScheduler:
    """Which episode a free worker runs next, so that each scene is loaded by as few workers as can be.

    A worker gets the next episode of the scene it has loaded while one is left; else the first
    scene (in scene order) that no other worker holds; else, near the end, a share of the scene
    with the most episodes left. Within a scene, episodes go in file order.
    """

    def __init__(self, items: list[tuple[int, Episode]]):
        self.left: dict[str, deque[tuple[int, Episode]]] = {}
        for item in scene_order(items):
            self.left.setdefault(item[1].scene_id, deque()).append(item)
        self.holding: dict[int, str] = {}  # worker -> the scene of its last episode

    def next_for(self, worker: int) -> tuple[int, Episode] | None:
        """The (index, episode) for this worker to run next, or None when nothing is left."""
        if not self.left:
            return None
        scene = self.holding.get(worker)
        if scene not in self.left:
            held = {s for w, s in self.holding.items() if w != worker}
            unheld = [s for s in self.left if s not in held]
            scene = unheld[0] if unheld else max(self.left, key=lambda s: len(self.left[s]))
        queue = self.left[scene]
        item = queue.popleft()
        if not queue:
            del self.left[scene]
        self.holding[worker] = scene
        return item


class WorkerPool(Protocol):
    """Workers that run one episode at a time each: the local processes, or Ray actors."""

    size: int

    def submit(self, worker: int, index: int, episode: Episode) -> None:
        """Start an episode on an idle worker (replacing the worker first if it died)."""

    def wait(self) -> list[tuple[int, EpisodeOutcome]]:
        """Block until at least one worker finished; returns (worker, outcome) pairs."""

    def close(self, graceful: bool) -> None:
        """Stop every worker: let them release their renderers, or kill them at once."""


def dispatch(pool: WorkerPool, items: list[tuple[int, Episode]],
             on_done: Callable[[EpisodeOutcome], None]) -> None:
    """Run every item on the pool's workers, one episode per worker at a time; closes the pool.

    When on_done raises (RunStopped: an invalid action), no new episode starts, the
    episodes already running still finish and go to on_done (so none of them is lost), and
    then the first exception is raised again."""
    scheduler = SceneScheduler(items)
    busy = 0
    graceful = False
    stop: Exception | None = None
    try:
        for worker in range(pool.size):
            item = scheduler.next_for(worker)
            if item is not None:
                pool.submit(worker, *item)
                busy += 1
        while busy:
            for worker, outcome in pool.wait():
                busy -= 1
                try:
                    on_done(outcome)
                except Exception as e:
                    stop = stop or e
                item = scheduler.next_for(worker) if stop is None else None
                if item is not None:
                    pool.submit(worker, *item)
                    busy += 1
        graceful = True
    finally:
        pool.close(graceful)
    if stop is not None:
        raise stop
