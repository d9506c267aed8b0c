"""`sgolam eval`: load episodes, run an agent on them, write the run folder.

``prepare`` checks every input before any work starts (episodes, scenes, agent, backend, the run
folder, resume compatibility); ``execute`` runs what is left on the chosen backend and writes
each finished episode at once: its pictures (``topdown/``, ``videos/``, each written whole under
a temporary name, then renamed), then its line in ``results.jsonl``, so a logged episode always
has its files, and a killed run resumes from the lines it kept. The run folder is locked for
the run (``run_folder.RunLock``); a file that cannot be written (a full disk) stops the run as
bad input, keeping the rows logged, and ``--resume`` finishes it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import multiprocessing
import os
import platform
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd

from sgolam_cli.agents.registry import config_text, plugin_code
from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_proxy import Isolation, check_agent, is_plugin
from sgolam_cli.eval.workers.backends import check_backend, run_all
from sgolam_cli.eval.bounds import LOCAL_WORKERS_PER_CORE, MAX_WORKERS
from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.workers.process_pool import ignore_stop_signals
from sgolam_cli.eval.runfolder.files import write_in
from sgolam_cli.eval.runfolder.folder import (ResultsLog, RunLock, WriteFailed, check_free_space, check_resumable,
                                        check_resumable_rows, prepare_out_dir, record_gl, remove_partial_files,
                                        write_meta, write_tables)
from sgolam_cli.eval.runner import EpisodeOutcome, RunSpec
from sgolam_cli.eval.isolation.sandbox import sandbox_problem
from sgolam_cli.eval.workers.scheduler import RunStopped
from sgolam_cli.eval.selection import Selection
from sgolam_cli.sim.gl_backend import GLBackendError
from sgolam_cli.task.noise_seeds import AGENT_SEED_RULE, DEFAULT_NOISE_KEY, key_sha256
from sgolam_cli.task.tracks import DEFAULT_TRACK, check_track_episodes, get_track
from sgolam_cli.world.dataset.checks import scene_problems
from sgolam_cli.world.dataset.episodes import Episode, EpisodeSet, load_episodes
from sgolam_cli.world.scene_store import scene_files, scene_sha256

# Legs to check (each ~30 ms of geodesics) beyond which the check runs on several processes: a
# process costs about a second to start, so fewer legs are checked here.
SERIAL_LEGS = 100


@dataclass(frozen=True)
class EvalRequest:
    episodes: Path
    agent: str
    out_dir: Path
    root: Path = Path("scenes")
    agent_config: Path | None = None
    selection: Selection = Selection()
    workers: int | None = 1  # None: the machine's cores (local) or the Ray cluster's CPUs (ray)
    resume: bool = False
    topdown: bool = False
    video: bool = False
    backend: str = "local"
    address: str | None = None  # of a Ray cluster
    isolation: Isolation = Isolation()  # how a plug-in agent's own process runs
    track: str = DEFAULT_TRACK  # the challenge's rules (task/tracks.py)
    noise_key: str = DEFAULT_NOISE_KEY  # the evaluator's, for the noise draws (run.json keeps its hash)


# The distributions whose versions a run records, under the name run.json gives them. The two
# first draw the pixels (MuJoCo's bindings ship as mujoco-core since 4.0, as mujoco before).
RECORDED_VERSIONS = {"sgolam": ("sgolam",), "mujoco": ("mujoco-core", "mujoco"), "PyOpenGL": ("PyOpenGL",),
                     "numpy": ("numpy",), "shapely": ("shapely",), "scipy": ("scipy",),
                     "opencv-python-headless": ("opencv-python-headless",), "pandas": ("pandas",),
                     "trimesh": ("trimesh",)}


def _versions() -> dict[str, str]:
    found = {}
    for name, distributions in RECORDED_VERSIONS.items():
        for distribution in distributions:
            try:
                found[name] = metadata.version(distribution)
                break
            except metadata.PackageNotFoundError:
                continue
    found["python"] = platform.python_version()
    return found


def _git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True,
                              timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def run_metadata(req: EvalRequest, episode_set: EpisodeSet, selected: list[tuple[int, Episode]],
                 privileged: bool, scenes_sha256: dict[str, str]) -> dict[str, Any]:
    """What a run needs to be reproduced: versions, commit, inputs, the agent's effective config
    (its file's text, else the built-in one it runs with) and its hash, a plug-in's code hash;
    whether the agent took the task's ground truth (privileged); every rule of its track; and the
    hash of each scene it runs on (``scene_store.scene_sha256``), which verify and resume check."""
    config = config_text(req.agent, req.agent_config)
    return {
        "agent": req.agent,
        "agent_code": plugin_code(req.agent),
        "track": get_track(req.track).describe(),
        "privileged": privileged,
        "sandbox": req.isolation.sandbox if is_plugin(req.agent) else None,
        "noise_key_sha256": key_sha256(req.noise_key),
        "agent_seed": AGENT_SEED_RULE,
        "agent_config": str(req.agent_config) if req.agent_config else None,
        "agent_config_text": config,
        "agent_config_sha256": hashlib.sha256(config.encode()).hexdigest(),
        "episodes_file": episode_set.path,
        "episodes_file_resolved": str(Path(episode_set.path).resolve()),
        "episodes_sha256": episode_set.sha256,
        "episodes_selected": len(selected),
        "selection": req.selection.describe(),
        "seeds": [e.seed for _, e in selected],
        "scenes_root": str(req.root),
        "scenes_root_resolved": str(Path(req.root).resolve()),
        "scenes_sha256": scenes_sha256,
        "backend": req.backend,
        "pictures": {"topdown": req.topdown, "video": req.video},
        "versions": _versions(),
        "git_commit": _git_commit(),
        "gl_backend": os.environ.get("MUJOCO_GL", ""),
        "machine": {"platform": platform.platform(), "cpus": os.cpu_count(), "python": sys.version.split()[0]},
        "command": recorded_command(sys.argv),
    }


class RendererFault(RunStopped):
    """A worker's renderer could not start: the run stops at once, as a fault of the machine."""


SECRET_OPTIONS = ("--noise-key",)


def recorded_command(argv: list[str]) -> list[str]:
    """The command line for run.json, with the value of a secret option (the noise key) left out."""
    shown, hide = [], False
    for arg in argv:
        name = arg.split("=", 1)[0]
        shown.append("<hidden>" if hide else f"{name}=<hidden>" if name in SECRET_OPTIONS and "=" in arg else arg)
        hide = arg in SECRET_OPTIONS
    return shown


def with_sandbox(req: EvalRequest) -> tuple[EvalRequest, list[str]]:
    """The request with a plug-in's sandbox off where it cannot run (``sandbox.sandbox_problem``),
    and the warning that says so; run.json records whether the run was sandboxed."""
    if not (req.isolation.sandbox and is_plugin(req.agent)):
        return req, []
    problem = sandbox_problem()
    if problem is None:
        return req, []
    unsandboxed = dataclasses.replace(req, isolation=dataclasses.replace(req.isolation, sandbox=False))
    return unsandboxed, [f"the plug-in runs without a sandbox: {problem}; run.json and the leaderboard say so"]


def check_workers(workers: int | None, backend: str) -> None:
    """Refuse a worker count outside its range (eval.bounds): every local worker is a process
    with its own renderer, so more than a few per core would only exhaust memory."""
    most = MAX_WORKERS if backend == "ray" else LOCAL_WORKERS_PER_CORE * (os.cpu_count() or 1)
    if workers is not None and not 1 <= workers <= most:
        where = "with --backend ray" if backend == "ray" else f"here ({os.cpu_count()} cores)"
        raise InputError("--workers", f"{workers} is outside 1-{most} {where}", fix=f"give 1 to {most} workers")


def check_episodes(req: EvalRequest, selected: list[tuple[int, Episode]]) -> None:
    """Refuse, before any work starts, episodes whose start or goals are off the navigable floor or
    out of reach, and recorded legs that are not our geodesics (SPL and PPL are divided by them,
    so an edited leg would inflate or zero them): ``episode_checks.scene_problems`` per scene,
    on a few processes when there are many legs. The first problem in file order is reported."""
    scenes: dict[str, list[tuple[int, Episode]]] = {}
    for i, ep in selected:
        scenes.setdefault(ep.scene_id, []).append((i, ep))
    legs = sum(ep.num_goals for _, ep in selected)
    processes = min(len(scenes), req.workers or os.cpu_count() or 1, os.cpu_count() or 1) if legs > SERIAL_LEGS else 1
    jobs = [[req.root] * len(scenes), list(scenes), list(scenes.values())]
    if processes > 1:
        with ProcessPoolExecutor(processes, multiprocessing.get_context("spawn"), ignore_stop_signals) as pool:
            found = [p for problems in pool.map(scene_problems, *jobs) for p in problems]
    else:
        found = [p for problems in map(scene_problems, *jobs) for p in problems]
    if not found:
        return
    i, fld, problem = min(found)
    ep = dict(selected)[i]
    root = "" if req.root == Path("scenes") else f" --root {req.root}"
    raise InputError(req.episodes, f"{problem} (episode {ep.episode_id}, scene {ep.scene_id})",
                     field=f"episodes[{i}].{fld}",
                     fix=f"fix or drop the episode; `sgolam episodes check {req.episodes}{root}` lists every problem")


@dataclass
class PreparedRun:
    """A run whose inputs are checked and whose folder is ready and locked: nothing left to fail
    on input."""

    req: EvalRequest
    episode_set: EpisodeSet
    todo: list  # (index, episode) still to run
    finished: int  # episodes already in the log (resume)
    selected: list  # (index, episode) of the whole selection
    lock: RunLock  # released by execute
    warnings: list[str] = field(default_factory=list)  # for the user: lines of the log not read

    @property
    def total(self) -> int:
        return len(self.todo) + self.finished


def prepare(req: EvalRequest) -> PreparedRun:
    """Check every input (episodes, scenes, agent, run folder) before any work starts."""
    from sgolam_cli.task.scene import compile_scene  # imports mujoco: after the GL backend is chosen

    check_backend(req.backend, req.address)
    check_workers(req.workers, req.backend)
    track = get_track(req.track)
    if req.video:
        from sgolam_cli.eval.pictures.video import check_video_writer

        check_video_writer()
    episode_set = load_episodes(req.episodes, req.root)
    check_track_episodes(track, episode_set)
    req, sandbox_warnings = with_sandbox(req)
    privileged = check_agent(req.agent, req.agent_config, req.isolation)
    selected = req.selection.apply(episode_set.episodes, req.episodes)
    hashes = {}
    for scene_id in sorted({ep.scene_id for _, ep in selected}):  # each scene.xml checked once
        files = scene_files(req.root, scene_id)
        compile_scene(req.root, scene_id, files)
        hashes[scene_id] = scene_sha256(req.root, scene_id, files)
    check_episodes(req, selected)
    meta = run_metadata(req, episode_set, selected, privileged, hashes)
    lock = prepare_out_dir(req.out_dir, req.resume)
    try:
        warnings, done = list(sandbox_warnings), set()
        if req.resume:
            check_resumable(req.out_dir, meta)
            log = ResultsLog(req.out_dir).read(dict(selected))
            check_resumable_rows(log)
            warnings += [w for w in [log.warning()] if w]
            done = {row["index"] for row in log.rows}
        todo = [(i, ep) for i, ep in selected if i not in done]
        check_free_space(req.out_dir, len(todo), req.topdown, req.video)
        if not req.resume:
            write_meta(req.out_dir, meta)
    except InputError:  # a write that failed (WriteFailed) included
        lock.abandon()  # a folder made for this run is removed: no empty run folder is left behind
        raise
    return PreparedRun(req, episode_set, todo, len(selected) - len(todo), selected, lock, warnings)


def execute(run: PreparedRun, on_done: Callable[[dict[str, Any]], None] = lambda row: None) -> pd.DataFrame:
    """Run every episode still to do, appending each to the log; returns the summary table."""
    req = run.req
    log = ResultsLog(req.out_dir)
    selected = dict(run.selected)
    gl_seen: list[dict[str, str]] = []

    def finished(outcome: EpisodeOutcome) -> None:
        if outcome.renderer_fault:  # not logged: it is no episode's result, and --resume reruns it
            raise RendererFault(outcome.renderer_fault)
        if outcome.invalid_action:  # no new episode starts; those running finish and are logged
            raise RunStopped(outcome.invalid_action)
        if outcome.gl and outcome.gl not in gl_seen:  # a worker's first scene: what GL drew it
            gl_seen.append(outcome.gl)
            record_gl(req.out_dir, gl_seen)
        for name, data in outcome.files.items():  # pictures first: a logged row has its files
            write_in(req.out_dir, name, data)
        log.append(outcome.row, outcome.error)
        on_done(outcome.row)

    spec = RunSpec(req.root, req.agent, req.agent_config, task_config=get_track(req.track).rules,
                   topdown=req.topdown, video=req.video, isolation=req.isolation, noise_key=req.noise_key)
    try:
        remove_partial_files(req.out_dir)
        run_all(spec, run.todo, req.workers, finished, req.backend, req.address)
        episodes, timing, summary = run_tables(log.rows(selected))
        write_tables(req.out_dir, episodes, timing, summary)
    except RendererFault as e:
        raise GLBackendError(f"{e} (the run stopped at its first episode without a renderer; "
                             f"{len(log.rows(selected))} episode(s) finished are kept: rerun with --resume "
                             "once rendering works)") from None
    except RunStopped as e:
        raise InputError(f"--agent {req.agent}", str(e),
                         fix="return 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT or 3 TURN_RIGHT from act(), then rerun "
                             f"with --resume to keep the {len(log.rows(selected))} episode(s) finished") from None
    except WriteFailed as e:
        raise InputError(e.path, f"cannot be written ({e.strerror}): the run stopped",
                         fix=f"free some disk space, then rerun with --resume to finish the run (the "
                             f"{len(log.rows(selected))} episode(s) finished are kept)") from None
    finally:
        run.lock.release()
    return summary
