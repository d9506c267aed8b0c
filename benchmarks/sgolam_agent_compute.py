"""The SGoLAM agent's own compute per step, by module, on real rendered observations.

    python benchmarks/sgolam_agent_compute.py [--episodes episodes/val.json] [--count 4]
        [--steps 400] [--config default] [--repeats 3] [--root scenes] [--cache DIR]
        [--baseline GIT_REF]

Each of --count episodes (spread evenly over the file, so over its scenes) is run once in the
MuJoCo task with the agent, and every observation it was given (256 x 256 RGB-D, GPS, compass,
goal) is recorded, up to --steps steps; with --cache the recordings are kept as .npz files and
reused by later runs. The recording is then replayed through --repeats fresh agents; the agent is
deterministic, so every replay takes the recorded actions (checked). A step's time per module is
its minimum over the replays, which filters out other processes on a shared machine; rendering
and the task's own work are not in it. Prints the median, p95, mean and max per module
(mapping, goals, costmap, frontier, planner, policy) and of the whole step.

With --baseline, the agent package of that git commit (sgolam_cli/agents/sgolam, imported under
another name) is replayed too, step by step in turn with this tree's, so that both see the same
load; both must take the recorded actions (a pure speed-up changes none), and the table gets the
baseline's figures and the ratio of the means.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib
import json
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from sgolam_cli.sim.gl_backend import configure

configure()  # before anything imports mujoco

from sgolam_cli.agents.base import TaskInfo, category_id  # noqa: E402
from sgolam_cli.agents.sgolam import SGoLAMAgent, load_config  # noqa: E402
from sgolam_cli.eval.runner import StepHook, run_episode  # noqa: E402
from sgolam_cli.task.multion import MultiONTask  # noqa: E402
from sgolam_cli.task.scene import LoadedScene  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402

_ARRAYS = ("rgb", "depth", "gps", "compass", "multiobjectgoal", "collided")
_PACKAGE = "sgolam_cli.agents.sgolam"
_BASELINE_PACKAGE = "sgolam_baseline_agent"


class Recording(StepHook):
    """Keeps every observation and the action taken on it, up to ``steps`` steps."""

    def __init__(self, steps: int):
        self.steps, self.observations, self.actions = steps, [], []

    def go_on(self) -> bool:
        return len(self.actions) < self.steps

    def acted(self, obs: dict, action: int) -> None:
        self.observations.append(obs)
        self.actions.append(action)


def record(root: Path, episode, config, steps: int) -> tuple[TaskInfo, list[dict], list[int]]:
    """Runs the agent on one episode for up to steps steps; returns its task info, observations
    and actions."""
    scene = LoadedScene.from_disk(root, episode.scene_id)
    try:
        task, kept = MultiONTask(scene), Recording(steps)
        run_episode(task, SGoLAMAgent(config), episode, hook=kept)
        info = task.task_info()
    finally:
        scene.close()
    return info, kept.observations, kept.actions


def save(path: Path, info: TaskInfo, observations: list[dict], actions: list[int]) -> None:
    arrays = {key: np.stack([np.asarray(o[key]) for o in observations]) for key in _ARRAYS}
    np.savez_compressed(path, actions=np.array(actions), info=json.dumps(info.__dict__), **arrays)


def load(path: Path) -> tuple[TaskInfo, list[dict], list[int]]:
    data = np.load(path)
    raw = json.loads(str(data["info"]))
    info = TaskInfo(**{k: tuple(v) if isinstance(v, list) else v for k, v in raw.items()})
    count = len(data["actions"])
    columns = {key: data[key] for key in _ARRAYS}
    observations = [{key: columns[key][i] for key in _ARRAYS} for i in range(count)]
    for o in observations:
        o["compass"], o["multiobjectgoal"], o["collided"] = float(o["compass"]), int(o["multiobjectgoal"]), bool(o["collided"])
        o["objectgoal"] = category_id(o["multiobjectgoal"])  # what a --baseline from before MultiON's sensor reads
    return info, observations, data["actions"].tolist()


def baseline_agent(ref: str, into: Path, config_name: str) -> Callable[[], object]:
    """Returns a maker of git commit ref's SGoLAMAgent with its own reading of config_name: its
    agent package is extracted into a folder and imported as _BASELINE_PACKAGE (its own imports
    renamed to match)."""
    archive = into / "baseline.tar"
    folder = _PACKAGE.replace(".", "/")
    try:
        subprocess.run(["git", "archive", "--output", str(archive), ref, folder], check=True,
                       capture_output=True, text=True)
    except subprocess.CalledProcessError as error:
        sys.exit(f"--baseline {ref}: git archive failed: {error.stderr.strip()}")
    with tarfile.open(archive) as tar:
        tar.extractall(into, filter="data")
    package = into / _BASELINE_PACKAGE
    (into / folder).rename(package)
    for source in package.rglob("*.py"):
        source.write_text(source.read_text().replace(_PACKAGE, _BASELINE_PACKAGE))
    sys.path.insert(0, str(into))
    module = importlib.import_module(_BASELINE_PACKAGE)
    config = module.load_config(config_name)
    return lambda: module.SGoLAMAgent(config)


def replay(makers: dict[str, Callable[[], object]], info: TaskInfo, observations: list[dict], actions: list[int],
           repeats: int) -> dict[str, dict[str, np.ndarray]]:
    """Returns {agent: {section: (steps,) seconds}}, the minimum over repeats fresh agents from
    each maker, the agents acting in turn on each observation."""
    runs: dict[str, list[dict[str, np.ndarray]]] = {name: [] for name in makers}
    for _ in range(repeats):
        agents = {name: make() for name, make in makers.items()}
        for agent in agents.values():
            agent.reset(info)
        for step, (observation, action) in enumerate(zip(observations, actions)):
            for name, agent in agents.items():
                if agent.act(observation) != action:
                    raise RuntimeError(f"the {name} agent took another action than the recording at step {step}")
        for name, agent in agents.items():
            runs[name].append(agent.profiler.times())
    return {name: {section: np.min([run[section] for run in agent_runs], axis=0) for section in agent_runs[0]}
            for name, agent_runs in runs.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=Path, default=Path("episodes/val.json"))
    parser.add_argument("--root", type=Path, default=Path("scenes"))
    parser.add_argument("--count", type=int, default=4, help="episodes, spread over the file")
    parser.add_argument("--steps", type=int, default=400, help="recorded steps per episode, at most")
    parser.add_argument("--config", default="default", help="paper, default or a TOML file")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cache", type=Path, default=None, help="keep and reuse recordings here")
    parser.add_argument("--baseline", default=None, help="a git commit whose agent is replayed in turn with this one")
    args = parser.parse_args()
    config = load_config(args.config)
    digest = hashlib.sha1(json.dumps(config.to_dict(), sort_keys=True).encode()).hexdigest()[:10]
    episodes = load_episodes(args.episodes, args.root).episodes
    picked = [episodes[int(i)] for i in np.linspace(0, len(episodes) - 1, args.count).round()]
    with tempfile.TemporaryDirectory() as scratch:
        makers = {"this": lambda: SGoLAMAgent(config)}
        if args.baseline:
            makers = {"baseline": baseline_agent(args.baseline, Path(scratch), args.config)} | makers
        per_step: dict[str, dict[str, list[np.ndarray]]] = {name: {} for name in makers}
        for episode in picked:
            info, observations, actions = recording(args, episode, config, digest)
            for name, sections in replay(makers, info, observations, actions, args.repeats).items():
                for section, seconds in sections.items():
                    per_step[name].setdefault(section, []).append(seconds)
    height, width = info.image_size
    total_steps = sum(len(chunk) for chunk in per_step["this"]["total"])
    print(f"SGoLAM agent compute per step: config {args.config!r}, {width} x {height} RGB-D, "
          f"{total_steps} steps of {len(picked)} episodes of {args.episodes}, min over {args.repeats} replays")
    if args.baseline:
        print(f"baseline {args.baseline} and this tree in turn, step by step; ratio = this mean / baseline mean")
    print(f"{'module':9s} {'agent':8s} {'median':>8s} {'p95':>8s} {'mean':>8s} {'max':>8s}   [ms]")
    for section in per_step["this"]:
        means = {}
        for name in per_step:
            ms = np.concatenate(per_step[name][section]) * 1e3
            means[name] = ms.mean()
            ratio = f"  ratio {means['this'] / means['baseline']:.3f}" if name == "this" and len(means) == 2 else ""
            print(f"{section:9s} {name:8s} {np.median(ms):8.3f} {np.percentile(ms, 95):8.3f} {ms.mean():8.3f} "
                  f"{ms.max():8.1f}{ratio}")


def recording(args: argparse.Namespace, episode, config, digest: str) -> tuple[TaskInfo, list[dict], list[int]]:
    """Returns an episode's recording: from the cache if there, else recorded (and cached)."""
    cached = args.cache / f"{episode.episode_id}-{digest}-{args.steps}.npz" if args.cache else None
    tic = time.perf_counter()
    if cached is not None and cached.is_file():
        recorded, source = load(cached), "cached"
    else:
        recorded, source = record(args.root, episode, config, args.steps), "recorded"
        if cached is not None:
            cached.parent.mkdir(parents=True, exist_ok=True)
            save(cached, *recorded)
    print(f"{episode.episode_id} ({episode.scene_id}): {len(recorded[2])} steps {source} "
          f"in {time.perf_counter() - tic:.1f} s", file=sys.stderr)
    return recorded


if __name__ == "__main__":
    main()
