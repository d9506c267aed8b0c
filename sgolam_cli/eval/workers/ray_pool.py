"""``--backend ray``: the same episodes on Ray actors, on a cluster or on a local Ray instance.

Each worker is one actor holding an ``EpisodeRunner``, so it keeps its renderer, scene and agent
between episodes exactly as a local worker process (``process_pool``) does, and runs
``EpisodeRunner.run``: the rows, actions and pictures it returns are the local backend's. The
``scheduler`` hands out the episodes, one per actor at a time. The GL backend chosen here
(``MUJOCO_GL``, ``PYOPENGL_PLATFORM``, ``SGOLAM_GL_BACKEND``, a user's ``MUJOCO_EGL_DEVICE_ID``)
goes to the actors through their ``runtime_env``, since mujoco reads it when imported, and so do
the cache's switches (``SGOLAM_CACHE_DIR``, ``SGOLAM_NO_CACHE``). Scene and config paths are made absolute;
on a cluster of several machines they must exist at the same paths on every node (a shared
folder), and every node needs this sgolam and the GL packages installed.

Ray is optional (``pip install sgolam[ray]``) and imported only here.
"""

from __future__ import annotations

import logging
import os
from dataclasses import replace
from pathlib import Path
from typing import Any

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runner import EpisodeOutcome, EpisodeRunner, RunSpec, crashed_outcome
from sgolam_cli.sim.gl_backend import CHOSEN_VAR, DEVICE_VAR
from sgolam_cli.world.nav.array_cache import DIR_VAR as CACHE_DIR_VAR
from sgolam_cli.world.nav.array_cache import OFF_VAR as CACHE_OFF_VAR
from sgolam_cli.world.dataset.episodes import Episode

GL_VARS = ("MUJOCO_GL", "PYOPENGL_PLATFORM", CHOSEN_VAR, DEVICE_VAR, CACHE_DIR_VAR, CACHE_OFF_VAR)


def import_ray() -> Any:
    """The ray module, or an InputError that says how to install it."""
    try:
        import ray
    except ImportError:
        raise InputError("--backend", "ray is not installed",
                         fix="pip install sgolam[ray] (or pip install 'ray>=2.9'), or use --backend local") from None
    return ray


class EpisodeActor:
    """A Ray actor running episodes with one EpisodeRunner (one renderer, the last scene, the agent)."""

    def __init__(self, spec: RunSpec, worker: int):
        from sgolam_cli.sim.gl_backend import configure, place_worker

        configure()  # MUJOCO_GL and friends came in the runtime_env: no probing again
        place_worker(worker)  # its own GPU of its node, where EGL has several
        self.runner = EpisodeRunner(spec)

    def run(self, index: int, episode: Episode) -> EpisodeOutcome:
        return self.runner.run(index, episode)

    def close(self) -> None:
        self.runner.close()


def absolute_spec(spec: RunSpec) -> RunSpec:
    """The spec with its paths absolute: actors do not run in this process's folder (an
    --agent-python given by name, without a folder, is looked up on each node's PATH)."""
    config = Path(spec.agent_config).resolve() if spec.agent_config else None
    python = spec.isolation.python
    if python and os.sep in python:
        python = str(Path(python).absolute())  # not resolved: a venv's python is a link it needs as named
    return replace(spec, root=Path(spec.root).resolve(), agent_config=config,
                   isolation=replace(spec.isolation, python=python))


class RayPool:
    """One EpisodeActor per worker; connects to (or starts) Ray, and disconnects when closed.

    Args:
        spec: what each actor runs.
        size: number of actors; None takes the cluster's CPUs.
        address: a Ray cluster address ("auto", "ray://host:10001", "host:6379"); None starts a
            local Ray instance, unless this process is connected to one already.
    """

    def __init__(self, spec: RunSpec, size: int | None, address: str | None = None):
        ray = self.ray = import_ray()
        self.started = not ray.is_initialized()
        env = {k: os.environ[k] for k in GL_VARS if k in os.environ}
        if self.started:
            kwargs: dict[str, Any] = {"logging_level": logging.WARNING, "runtime_env": {"env_vars": env}}
            if address is None:
                kwargs["include_dashboard"] = False
                if size:
                    kwargs["num_cpus"] = max(size, os.cpu_count() or 1)
            try:
                ray.init(address=address, **kwargs)
            except (ConnectionError, RuntimeError, ValueError) as e:
                raise InputError("--address", f"cannot connect to Ray at {address!r}: {str(e).splitlines()[0]}",
                                 fix="start a cluster with `ray start --head`, or check the address") from None
        cpus = float(ray.cluster_resources().get("CPU", 1.0))
        self.size = size or max(1, int(cpus))
        per_actor = 1.0 if self.size <= cpus else cpus / self.size  # never more actors than can start
        self._cls = ray.remote(num_cpus=per_actor)(EpisodeActor).options(runtime_env={"env_vars": env})
        self._spec = absolute_spec(spec)
        self._actors: list[Any] = [None] * self.size
        self._running: dict[Any, tuple[int, int, Episode]] = {}  # object ref -> (worker, index, episode)

    def submit(self, worker: int, index: int, episode: Episode) -> None:
        if self._actors[worker] is None:
            self._actors[worker] = self._cls.remote(self._spec, worker)
        ref = self._actors[worker].run.remote(index, episode)
        self._running[ref] = (worker, index, episode)

    def wait(self) -> list[tuple[int, EpisodeOutcome]]:
        ray = self.ray
        ready, _ = ray.wait(list(self._running), num_returns=1)
        finished = []
        for ref in ready:
            worker, index, episode = self._running.pop(ref)
            try:
                outcome = ray.get(ref)
            except (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError) as e:
                outcome = crashed_outcome(index, episode, self._spec.agent, f"the Ray actor died ({type(e).__name__}: {e})")
                self._actors[worker] = None  # a new actor for this worker's next episode
            finished.append((worker, outcome))
        return finished

    def close(self, graceful: bool) -> None:
        ray = self.ray
        actors = [a for a in self._actors if a is not None]
        if graceful and actors:
            try:
                ray.get([a.close.remote() for a in actors], timeout=30)
            except Exception:  # an actor that cannot close is killed below all the same
                pass
        for actor in actors:
            ray.kill(actor)
        self._actors = [None] * self.size
        if self.started:
            ray.shutdown()
