"""Local worker processes for ``--workers N``: each runs episodes with its own ``EpisodeRunner``.

Workers are started with ``spawn`` (forking after a GL context exists hangs) and fed one episode
at a time through their own pipe. A worker that dies becomes its episode's error row and is
replaced for the next one.

The signals that stop a run (Ctrl-C, SIGTERM, SIGHUP) reach the whole process group; they are
the parent's alone to handle, so workers ignore them (a worker they killed would read as a
crashed episode). The parent stops its workers with STOP_SIGNAL, on which a worker leaves at
once through its cleanup (its renderer, a plug-in agent's process), so nothing outlives the run.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from multiprocessing.connection import Connection, wait
from typing import Any

from sgolam_cli.eval.runner import EpisodeOutcome, EpisodeRunner, RunSpec, crashed_outcome
from sgolam_cli.world.dataset.episodes import Episode

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)  # what stops a run: the parent's to handle
STOP_SIGNAL = signal.SIGUSR1  # the parent's "stop now" to a worker busy with an episode


def ignore_stop_signals() -> None:
    """In a child process: leave Ctrl-C, SIGTERM and SIGHUP to the parent, which stops the run."""
    for signum in STOP_SIGNALS:
        signal.signal(signum, signal.SIG_IGN)


def _leave(signum: int, frame: Any) -> None:
    raise SystemExit(0)  # unwinds through the worker's cleanup


def _worker_main(spec: RunSpec, worker: int, workers: int, conn: Connection) -> None:
    """Local worker process number ``worker`` of ``workers``: run (index, episode) messages until
    None or the parent is gone."""
    from sgolam_cli.sim.gl_backend import configure, place_worker

    ignore_stop_signals()
    signal.signal(STOP_SIGNAL, _leave)
    configure()  # inherits the parent's choice through the environment
    place_worker(worker, workers)  # its own GPU, where EGL has several; llvmpipe's threads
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
        proc = self._ctx.Process(target=_worker_main, args=(self.spec, worker, self.size, child), daemon=True,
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
                outcome = crashed_outcome(index, episode, self.spec.agent,
                                          f"the worker process died (exit code {proc.exitcode})")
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
            elif proc.is_alive():
                os.kill(proc.pid, STOP_SIGNAL)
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
