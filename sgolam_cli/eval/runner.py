"""The batch runner: every episode through the task with one agent, serially or on several workers.

One ``EpisodeRunner`` per worker keeps the last scene loaded (one renderer per process) and the
agent. Workers are processes started with ``spawn`` (forking after a GL context exists hangs), or
Ray actors (``sgolam_cli.eval.ray_backend``); either way a ``SceneScheduler`` hands each free
worker its next episode, preferring one more episode of the scene it has loaded, so a scene is
loaded about once per worker that needs it. An agent that raises turns its episode into an
``error`` row with the traceback, and the run goes on; so does a worker process that dies (it is
replaced). An agent that returns something other than an action is broken for every episode:
its outcome says so (``invalid_action``) and the caller stops the run. Every finished episode is handed to a callback at once, in completion order; reports
sort rows back into the episode file's order.

Besides its record, an episode brings back the actions it took (a digit string, for replay) and,
when asked, its pictures as file contents (``topdown/<id>.png``, ``videos/<id>.mp4``): they are
drawn inside the worker, where the scene and its renderer live, and written by the caller, so a
worker on another machine needs no access to the run folder.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any, Protocol

from sgolam_cli.agents.base import is_action
from sgolam_cli.agents.registry import load_agent
from sgolam_cli.errors import InvalidAction
from sgolam_cli.task.multion import EpisodeRecord, MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.episodes import Episode

ACTION_DIGITS = "0123"  # an episode's actions are stored as one digit per step


class RunStopped(Exception):
    """Raised by a caller's on_done to stop a run: no new episode starts (see dispatch)."""


@dataclass
class EpisodeOutcome:
    """One finished episode: its record, the time it took and, for an error, the traceback.

    actions: the actions applied, one digit each (0 FOUND, 1 forward, 2 left, 3 right).
    files: pictures to write, by path relative to the run folder.
    """

    index: int  # position in the episode file
    record: EpisodeRecord
    wall_time_s: float
    error: str = ""
    actions: str = ""
    files: dict[str, bytes] = field(default_factory=dict)
    cpu_time_s: float = 0.0  # of the worker process, all its threads (llvmpipe renders on several)
    invalid_action: str = ""  # what the agent returned instead of an action: the run must stop


@dataclass(frozen=True)
class RunSpec:
    """What every worker needs to run episodes: where scenes are, which agent, which pictures.

    topdown: draw ``topdown/<episode_id>.png`` of every episode.
    video: record ``videos/<episode_id>.mp4`` of every episode (RGB, depth, agent map, top-down).
    """

    root: Path
    agent: str
    agent_config: Path | None = None
    task_config: TaskConfig = field(default_factory=TaskConfig)
    topdown: bool = False
    video: bool = False


def encode_actions(actions: Iterable[int]) -> str:
    """Actions as one digit each: '1123...'."""
    return "".join(ACTION_DIGITS[int(a)] for a in actions)


def run_episode(task: MultiONTask, agent: Any, episode: Episode, actions: list[int] | None = None,
                on_act: Callable[[dict, int], None] | None = None) -> EpisodeRecord:
    """Run one episode to its end; exceptions of the agent propagate to the caller.

    Args:
        actions: if given, every action the task applied is appended to it.
        on_act: if given, called with (observations, action) after each act, before the step.
    """
    obs = task.reset(episode)
    info = task.task_info()
    if getattr(agent, "uses_ground_truth", False):
        agent.reset(info, ground_truth=task.ground_truth())
    else:
        agent.reset(info)
    done = False
    while not done:
        action = agent.act(obs)
        if not is_action(action):  # before anything (a video frame) uses it
            raise InvalidAction(action)
        if on_act is not None:
            on_act(obs, action)
        obs, done = task.step(action)
        if actions is not None:
            actions.append(action)
    return task.record


class EpisodeRunner:
    """Runs episodes one at a time in this process, keeping the last scene and the agent.

    Args:
        spec: the run's agent, scenes and pictures.
        render: False loads scenes without a renderer (observations carry no images): enough to
            replay stored actions for a top-down picture.
    """

    def __init__(self, spec: RunSpec, render: bool = True):
        self.spec, self.render = spec, render
        self.scene: LoadedScene | None = None
        self.task: MultiONTask | None = None
        self.agent: Any = None
        self._pictures: Any = None  # pictures.ScenePictures of the loaded scene, made when needed

    def _scene_for(self, scene_id: str) -> MultiONTask:
        if self.scene is None or self.scene.scene_id != scene_id:
            self.close()  # release the previous renderer before making the next one
            self.scene = LoadedScene.from_disk(self.spec.root, scene_id, render=self.render)
            self.task = MultiONTask(self.scene, self.spec.task_config)
        return self.task

    def _scene_pictures(self) -> Any:
        from sgolam_cli.eval.pictures import ScenePictures

        if self._pictures is None:
            self._pictures = ScenePictures(self.scene.layout, self.scene.nav.region)
        return self._pictures

    def run(self, index: int, episode: Episode, agent: Any = None) -> EpisodeOutcome:
        """Run one episode; ``agent`` replaces the run's own agent for this episode (replays)."""
        t, cpu = time.perf_counter(), time.process_time()
        task = video = None
        actions: list[int] = []
        try:
            task = self._scene_for(episode.scene_id)
            if agent is None:
                if self.agent is None:
                    self.agent = load_agent(self.spec.agent, self.spec.agent_config)
                agent = self.agent
            on_act = None
            if self.spec.video:
                from sgolam_cli.eval.video import EpisodeVideo

                video = EpisodeVideo(self._scene_pictures(), episode, task, agent, self.spec.agent)
                on_act = video.add
            record, error = run_episode(task, agent, episode, actions, on_act), ""
        except InvalidAction as e:  # a fault of the agent's code, not of this episode
            self.agent = None
            if video is not None:
                video.discard()
            return EpisodeOutcome(index, EpisodeRecord.empty(episode), time.perf_counter() - t,
                                  invalid_action=f"act() returned {e.action!r:.60} at step {len(actions) + 1} "
                                                 f"of episode {episode.episode_id}")
        except Exception:  # the agent's or the renderer's fault: keep the row, log, go on
            error = traceback.format_exc()
            record = task.record if task is not None and task.episode is episode else EpisodeRecord.empty(episode)
            record.end_reason = "error"
            self.agent = None  # a clean agent for the next episode
        wall_time, cpu_time = time.perf_counter() - t, time.process_time() - cpu
        files: dict[str, bytes] = {}
        if task is not None and task.episode is episode and (self.spec.topdown or video is not None):
            try:
                files = self._draw(episode, record, video, agent)
            except Exception:  # a picture that cannot be drawn is a fault of this episode's run
                error += traceback.format_exc()
                record.end_reason = "error"
        return EpisodeOutcome(index, record, wall_time, error, encode_actions(actions), files, cpu_time)

    def _draw(self, episode: Episode, record: EpisodeRecord, video: Any, agent: Any) -> dict[str, bytes]:
        files = {}
        if video is not None:
            files.update(video.finish())
        if self.spec.topdown:
            state, note = final_agent_map(agent, record)
            files.update(self._scene_pictures().topdown_file(episode, record, self.spec.agent, state, note))
        return files

    def close(self) -> None:
        if self.scene is not None:
            self.scene.close()
        self.scene = self.task = self._pictures = None


def final_agent_map(agent: Any, record: EpisodeRecord) -> tuple[dict | None, str]:
    """The agent's ``debug_state()`` at the end of an episode, for its top-down picture, else a
    short note why there is none (empty for agents without one); never raises, since a picture
    must not turn a finished episode into an error."""
    debug_state = getattr(agent, "debug_state", None)
    if not callable(debug_state):
        return None, ""
    if record.steps == 0:  # it failed before acting: its state would be the previous episode's
        return None, "no agent map"
    try:
        state = debug_state()
    except Exception:
        return None, "debug_state() failed"
    return state, "" if state is not None else "no agent map"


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


def crashed_outcome(index: int, episode: Episode, reason: str) -> EpisodeOutcome:
    """The error row of an episode whose worker died under it."""
    record = EpisodeRecord.empty(episode)
    record.end_reason = "error"
    return EpisodeOutcome(index, record, 0.0, f"{reason} while running this episode\n")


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


def _worker_main(spec: RunSpec, conn: Connection) -> None:
    """A local worker process: run (index, episode) messages until None or the parent is gone."""
    from sgolam_cli.sim.gl_backend import configure

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    configure()  # inherits the parent's choice through the environment
    runner = EpisodeRunner(spec)
    try:
        while True:
            try:
                message = conn.recv()
            except EOFError:  # the parent died
                return
            if message is None:
                return
            conn.send(runner.run(*message))
    finally:
        runner.close()


class ProcessPool:
    """Local worker processes (spawn), each fed one episode at a time through its own pipe."""

    def __init__(self, spec: RunSpec, size: int):
        self.spec, self.size = spec, size
        self._ctx = multiprocessing.get_context("spawn")
        self._procs: list[Any] = [None] * size
        self._conns: list[Connection | None] = [None] * size
        self._running: dict[int, tuple[int, Episode]] = {}

    def _start(self, worker: int) -> None:
        parent, child = self._ctx.Pipe()
        proc = self._ctx.Process(target=_worker_main, args=(self.spec, child), daemon=True,
                                 name=f"sgolam-worker-{worker}")
        proc.start()
        child.close()  # the child holds the only other end: its death reads as EOF here
        self._procs[worker], self._conns[worker] = proc, parent

    def submit(self, worker: int, index: int, episode: Episode) -> None:
        if self._procs[worker] is None or not self._procs[worker].is_alive():
            self._start(worker)
        try:
            self._conns[worker].send((index, episode))
        except OSError:  # it died just now: wait() reads the EOF and reports the episode
            pass
        self._running[worker] = (index, episode)

    def wait(self) -> list[tuple[int, EpisodeOutcome]]:
        by_conn = {self._conns[w]: w for w in self._running}
        finished = []
        for conn in wait(list(by_conn)):
            worker = by_conn[conn]
            index, episode = self._running.pop(worker)
            try:
                outcome = conn.recv()
            except (EOFError, OSError):
                proc = self._procs[worker]
                proc.join(5)
                outcome = crashed_outcome(index, episode, f"the worker process died (exit code {proc.exitcode})")
                conn.close()
                self._procs[worker] = self._conns[worker] = None
            finished.append((worker, outcome))
        return finished

    def close(self, graceful: bool) -> None:
        for worker, proc in enumerate(self._procs):
            if proc is None:
                continue
            if graceful and proc.is_alive():
                try:
                    self._conns[worker].send(None)
                except OSError:
                    pass
            else:
                proc.terminate()
        for worker, proc in enumerate(self._procs):
            if proc is None:
                continue
            proc.join(10)
            if proc.is_alive():
                proc.kill()
                proc.join()
            self._conns[worker].close()
        self._procs = [None] * self.size
        self._conns = [None] * self.size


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
        from sgolam_cli.eval.ray_backend import RayPool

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
