"""Benchmarks: the loop (rendering, the task's own work per step, steps per second) and whole
evaluations (episodes per minute with 1, 2... workers, local or on Ray)."""

from __future__ import annotations

import os
import shutil
import statistics
import tempfile
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.eval.runfolder.folder import EPISODES_FILE, TIMING_FILE
from sgolam_cli.eval.runner import StepHook, run_episode
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.spec import TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import load_episodes


def bench_loop(episodes_path: Path, root: Path, steps: int = 1000, agent_spec: str = "random",
               rules: TaskConfig = TaskConfig()) -> dict[str, float]:
    """Run an agent for a number of steps over the first episodes of a file and time each part,
    through the episode loop of ``sgolam eval`` (``runner.run_episode``, goal tracking included).

    Returns medians per step [ms]: ``render_ms`` (one RGB-D frame; its mean and 95th percentile
    ``render_mean_ms``, ``render_p95_ms``), ``task_ms`` (the rest of task.step: motion,
    collisions, rules, observations and their noise under ``rules``), ``step_ms`` (a whole
    task.step, with ``step_mean_ms`` and ``step_p95_ms``), ``agent_ms`` (act(), with its 95th percentile
    ``agent_p95_ms``), ``steps_per_s`` overall with ``task_overhead`` = task_ms / render_ms,
    and ``load_ms``, the scene's start (navigation, compiled model, renderer). ``agent_sections`` is the agent's own breakdown by module
    ({section: {median_ms, p95_ms, mean_ms, max_ms}}) when it has a ``timings()`` method. ``noise``
    is each noise model's own cost under ``rules`` ({"rgb" | "depth" | "actuation": (mean, median,
    p95) ms per call}, only the models switched on; inside ``task_ms``). ``gl``
    is what drew the frames: GL vendor, renderer and version (a GPU's, or llvmpipe); ``geoms_drawn``
    the mean number of the scene's ``geoms`` a frame drew (the others could not show in it).
    """
    episodes = load_episodes(episodes_path, root).episodes
    load_start = time.perf_counter()
    scene = LoadedScene.from_disk(root, episodes[0].scene_id)
    load_ms = (time.perf_counter() - load_start) * 1e3
    gl = dict(scene.renderer.gl_info)
    render_times: list[float] = []
    scene.render = timed(scene.render, render_times)
    task, agent = MultiONTask(scene, rules), load_agent(agent_spec)
    noise_times = time_noise_models(task)
    clock = _LoopClock(scene, render_times, steps)
    same_scene = [e for e in episodes if e.scene_id == episodes[0].scene_id]
    start = time.perf_counter()
    try:
        episode = 0
        while len(clock.step) < steps:  # the episodes of the scene in turn, the last one cut short
            run_episode(task, agent, same_scene[episode % len(same_scene)], hook=clock)
            episode += 1
        total = time.perf_counter() - start
        geoms = scene.renderer.model.ngeom
    finally:
        scene.close()
    step, frame, agent_times, drawn = np.array(clock.step), np.array(clock.frame), clock.act, clock.drawn
    rendered = frame > 0
    render_mean_ms, render_ms, render_p95_ms = mean_median_p95_ms(frame[rendered])
    step_mean_ms, step_ms, step_p95_ms = mean_median_p95_ms(step)
    task_ms = float(np.median(step[rendered] - frame[rendered])) * 1e3
    timings = getattr(agent, "timings", None)
    return {"steps": float(steps), "render_ms": render_ms, "render_mean_ms": render_mean_ms,
            "render_p95_ms": render_p95_ms, "load_ms": load_ms, "task_ms": task_ms,
            "step_ms": step_ms, "step_mean_ms": step_mean_ms, "step_p95_ms": step_p95_ms,
            "agent_ms": float(np.median(agent_times)) * 1e3,
            "agent_p95_ms": float(np.percentile(agent_times, 95)) * 1e3, "task_overhead": task_ms / render_ms,
            "steps_per_s": steps / total, "agent_sections": timings() if callable(timings) else {},
            "noise": {name: mean_median_p95_ms(times) for name, times in noise_times.items() if times}, "gl": gl,
            "geoms_drawn": float(np.mean(drawn)) if drawn else 0.0, "geoms": float(geoms)}


class _LoopClock(StepHook):
    """Times each step of the episode loop (``runner.run_episode``), until ``steps`` steps: act(),
    the whole task.step, the frame it rendered (0 where none) and the geoms that frame drew."""

    def __init__(self, scene: LoadedScene, render_times: list[float], steps: int):
        self.scene, self.render_times, self.steps = scene, render_times, steps
        self.act: list[float] = []
        self.step: list[float] = []
        self.frame: list[float] = []
        self.drawn: list[int] = []

    def go_on(self) -> bool:
        self.started_act = time.perf_counter()
        return len(self.step) < self.steps

    def acted(self, obs: dict, action: int) -> None:
        self.started_step, self.frames = time.perf_counter(), len(self.render_times)
        self.act.append(self.started_step - self.started_act)

    def stepped(self, obs: dict | None, done: bool) -> None:
        self.step.append(time.perf_counter() - self.started_step)
        rendered = len(self.render_times) > self.frames
        self.frame.append(self.render_times[self.frames] if rendered else 0.0)
        if rendered:
            self.drawn.append(self.scene.renderer.drawn_geoms())


def timed(function, times: list[float]):
    """``function``, appending the seconds of each call to ``times``."""
    def call(*args, **kwargs):
        t = time.perf_counter()
        out = function(*args, **kwargs)
        times.append(time.perf_counter() - t)
        return out
    return call


class _TimedModel:
    """Stands in for a noise model (frozen, so its methods cannot be wrapped in place), timing every call."""

    def __init__(self, model, times: list[float]):
        self._model, self._times = model, times

    def __getattr__(self, name: str):
        return timed(getattr(self._model, name), self._times)


def time_noise_models(task: MultiONTask) -> dict[str, list[float]]:
    """Times every call of the task's noise models from now on: {"rgb" | "depth" | "actuation": seconds}."""
    times: dict[str, list[float]] = {}
    for name in ("rgb", "depth", "actuation"):
        model = getattr(task, f"{name}_noise")
        if model is not None:
            setattr(task, f"{name}_noise", _TimedModel(model, times.setdefault(name, [])))
    return times


def mean_median_p95_ms(seconds) -> tuple[float, float, float]:
    """(mean, median, p95) of durations in seconds, in ms."""
    ms = np.asarray(seconds) * 1e3
    return float(np.mean(ms)), float(np.median(ms)), float(np.percentile(ms, 95))


def render_comparison(worlds: Sequence[tuple[Path, Path]], steps: int, rounds: int) -> list[str]:
    """Frame costs of several worlds (episode file, scenes folder) timed in turns, ``rounds``
    times each, as lines: each world's median over rounds of the render mean, median and p95
    and of the scene start, then every world's ratio of mean and median to the first's."""
    runs: dict[int, list[dict[str, float]]] = {i: [] for i in range(len(worlds))}
    for _ in range(rounds):
        for i, (episodes, root) in enumerate(worlds):
            runs[i].append(bench_loop(episodes, root, steps))
    keys = ("render_mean_ms", "render_ms", "render_p95_ms", "load_ms")
    medians = [{k: statistics.median(r[k] for r in runs[i]) for k in keys} for i in range(len(worlds))]
    width = max(len(str(e)) for e, _ in worlds)
    lines = [f"{'RGB-D frame [ms], medians of ' + str(rounds) + ' rounds':<{width}}   mean  median    p95  scene start"]
    for (episodes, _), m in zip(worlds, medians):
        lines.append(f"{str(episodes):<{width}}  {m['render_mean_ms']:5.2f}  {m['render_ms']:6.2f}  "
                     f"{m['render_p95_ms']:5.2f}  {m['load_ms']:7.0f} ms")
    for (episodes, _), m in list(zip(worlds, medians))[1:]:
        lines.append(f"{worlds[0][0]} / {episodes}: mean {medians[0]['render_mean_ms'] / m['render_mean_ms']:.2f}x, "
                     f"median {medians[0]['render_ms'] / m['render_ms']:.2f}x")
    return lines


def bench_eval(episodes_path: Path, root: Path, agent_spec: str, configs: list[tuple[str, int]],
               limit: int | None = None, address: str | None = None, rounds: int = 1) -> Iterator[dict[str, Any]]:
    """Evaluate the same episodes once per (backend, workers), ``rounds`` times over, timing each run.

    Each run goes through ``prepare``/``execute`` exactly as ``sgolam eval`` does, into a
    temporary folder, so its time includes starting the workers (and Ray). The configurations
    take turns (1, 2, 1, 2...), so on a shared machine a change of load hits them alike. Yields
    one row per run as it finishes: ``round``, ``wall_s``, ``episodes_per_min``, ``speedup`` over
    the first configuration of the same round, ``median_episode_s`` (per-episode wall time in the
    workers), ``median_episode_cpu_s`` (the CPU time the worker spent on it: when it is about
    the same for 1 and 2 workers while the wall time per episode grows, the workers are waiting
    for cores that others use) and ``identical`` (whether its episodes.csv equals the very first
    run's, byte for byte).
    """
    reference: bytes | None = None
    for round_ in range(rounds):
        first: dict[str, Any] | None = None
        for backend, workers in configs:
            row, table = timed_eval(episodes_path, root, agent_spec, backend, workers, limit, address)
            row["round"] = round_
            first = first or row
            reference = table if reference is None else reference
            row["speedup"] = row["episodes_per_min"] / first["episodes_per_min"]
            row["identical"] = table == reference
            yield row


def timed_eval(episodes_path: Path, root: Path, agent_spec: str, backend: str, workers: int,
               limit: int | None, address: str | None) -> tuple[dict[str, Any], bytes]:
    """One whole evaluation into a temporary folder: its timing row and its episodes.csv."""
    from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
    from sgolam_cli.eval.selection import Selection

    folder = Path(tempfile.mkdtemp(prefix="sgolam-bench-"))
    try:
        req = EvalRequest(episodes_path, agent_spec, folder / "run", root, selection=Selection(limit=limit),
                          workers=workers, backend=backend, address=address)
        run = prepare(req)
        start = time.perf_counter()
        execute(run)
        wall = time.perf_counter() - start
        table = (folder / "run" / EPISODES_FILE).read_bytes()
        timing = pd.read_csv(folder / "run" / TIMING_FILE)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    n = len(timing)
    return {"backend": backend, "workers": workers, "episodes": n, "wall_s": wall,
            "episodes_per_min": 60.0 * n / wall, "median_episode_s": float(timing["wall_time_s"].median()),
            "median_episode_cpu_s": float(timing["cpu_time_s"].median()), "steps": int(timing["steps"].sum())}, table


# --- the table `sgolam bench --workers` prints ---

def throughput_header(agent_spec: str, episodes_path: Path) -> list[str]:
    """The table's first lines: the machine it runs on (cores, load) and the column names."""
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    return [f"eval throughput of {agent_spec} on {episodes_path} ({os.cpu_count()} cores, load average {load}); "
            "each run includes starting its workers",
            f"{'round':>5} {'backend':8} {'workers':>7} {'episodes':>8} {'steps':>7} {'wall [s]':>9} "
            f"{'episodes/min':>13} {'speed-up':>9} {'episode wall [s]':>17} {'episode CPU [s]':>16}  episodes.csv"]


def throughput_row(run: dict[str, Any], reference: bool) -> str:
    """A row of :func:`bench_eval`; the very first run's episodes.csv is the reference of the others."""
    same = "reference" if reference else ("identical" if run["identical"] else "DIFFERENT")
    return (f"{run['round'] + 1:>5} {run['backend']:8} {run['workers']:>7} {run['episodes']:>8} {run['steps']:>7} "
            f"{run['wall_s']:>9.1f} {run['episodes_per_min']:>13.1f} {run['speedup']:>8.2f}x "
            f"{run['median_episode_s']:>17.2f} {run['median_episode_cpu_s']:>16.2f}  {same}")


def throughput_medians(runs: Sequence[dict[str, Any]], configs: list[tuple[str, int]]) -> list[str]:
    """Per (backend, workers), the medians over its rounds: steadier than one round on a shared machine."""
    lines = []
    for backend, workers in configs:
        mine = [r for r in runs if (r["backend"], r["workers"]) == (backend, workers)]
        lines.append(f"{'median':>5} {backend:8} {workers:>7} {'':>8} {'':>7} "
                     f"{statistics.median(r['wall_s'] for r in mine):>9.1f} "
                     f"{statistics.median(r['episodes_per_min'] for r in mine):>13.1f} "
                     f"{statistics.median(r['speedup'] for r in mine):>8.2f}x")
    return lines
