"""The batch runner: every episode through the task with one agent, serially or in a process pool.

One ``EpisodeRunner`` per process keeps the last scene loaded (one renderer per process), so
episodes submitted in scene order load each scene once per worker. Workers are started with
``spawn``: forking after a GL context exists hangs. An agent that raises turns its episode into
an ``error`` row with the traceback, and the run goes on. Every finished episode is handed to a
callback at once, in completion order; reports sort rows back into the episode file's order.
"""

from __future__ import annotations

import multiprocessing
import time
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.task.multion import EpisodeRecord, MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.episodes import Episode


@dataclass
class EpisodeOutcome:
    """One finished episode: its record, the time it took and, for an error, the traceback."""

    index: int  # position in the episode file
    record: EpisodeRecord
    wall_time_s: float
    error: str = ""


@dataclass(frozen=True)
class RunSpec:
    """What every worker needs to run episodes: where scenes are and which agent to build."""

    root: Path
    agent: str
    agent_config: Path | None = None
    task_config: TaskConfig = field(default_factory=TaskConfig)


def run_episode(task: MultiONTask, agent: Any, episode: Episode) -> EpisodeRecord:
    """Run one episode to its end; exceptions of the agent propagate to the caller."""
    obs = task.reset(episode)
    info = task.task_info()
    if getattr(agent, "uses_ground_truth", False):
        agent.reset(info, ground_truth=task.ground_truth())
    else:
        agent.reset(info)
    done = False
    while not done:
        obs, done = task.step(agent.act(obs))
    return task.record


class EpisodeRunner:
    """Runs episodes one at a time in this process, keeping the last scene and the agent."""

    def __init__(self, spec: RunSpec):
        self.spec = spec
        self.scene: LoadedScene | None = None
        self.task: MultiONTask | None = None
        self.agent: Any = None

    def _scene_for(self, scene_id: str) -> MultiONTask:
        if self.scene is None or self.scene.scene_id != scene_id:
            self.close()  # release the previous renderer before making the next one
            self.scene = LoadedScene.from_disk(self.spec.root, scene_id)
            self.task = MultiONTask(self.scene, self.spec.task_config)
        return self.task

    def run(self, index: int, episode: Episode) -> EpisodeOutcome:
        t = time.perf_counter()
        task = None
        try:
            task = self._scene_for(episode.scene_id)
            if self.agent is None:
                self.agent = load_agent(self.spec.agent, self.spec.agent_config)
            record, error = run_episode(task, self.agent, episode), ""
        except Exception:  # the agent's or the renderer's fault: keep the row, log, go on
            error = traceback.format_exc()
            record = task.record if task is not None and task.episode is episode else EpisodeRecord.empty(episode)
            record.end_reason = "error"
            self.agent = None  # a clean agent for the next episode
        return EpisodeOutcome(index, record, time.perf_counter() - t, error)

    def close(self) -> None:
        if self.scene is not None:
            self.scene.close()
        self.scene = self.task = None


_worker: EpisodeRunner | None = None


def _start_worker(spec: RunSpec) -> None:
    from sgolam_cli.sim.gl_backend import configure

    global _worker
    configure()  # inherits the parent's choice through the environment
    _worker = EpisodeRunner(spec)


def _run_in_worker(index: int, episode: Episode) -> EpisodeOutcome:
    assert _worker is not None, "worker not initialised"
    return _worker.run(index, episode)


def scene_order(items: list[tuple[int, Episode]]) -> list[tuple[int, Episode]]:
    """Episodes grouped by scene (scenes in order of first appearance), file order within a scene."""
    first: dict[str, int] = {}
    for pos, (_, ep) in enumerate(items):
        first.setdefault(ep.scene_id, pos)
    return sorted(items, key=lambda item: (first[item[1].scene_id], item[0]))


def run_all(spec: RunSpec, items: list[tuple[int, Episode]], workers: int,
            on_done: Callable[[EpisodeOutcome], None]) -> None:
    """Run every (index, episode) with this many processes, calling on_done as each finishes."""
    items = scene_order(items)
    if workers <= 1 or len(items) <= 1:
        runner = EpisodeRunner(spec)
        try:
            for index, episode in items:
                on_done(runner.run(index, episode))
        finally:
            runner.close()
        return
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(workers, len(items)), mp_context=ctx,
                             initializer=_start_worker, initargs=(spec,)) as pool:
        # Keep a few episodes queued per worker, not all: submission order then stays scene order.
        pending, queue = set(), iter(items)
        try:
            for index, episode in queue:
                pending.add(pool.submit(_run_in_worker, index, episode))
                if len(pending) >= 2 * workers:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in done:
                        on_done(future.result())
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    on_done(future.result())
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
