"""The SGoLAM agent's own compute per step, by module, on real rendered observations.

    python benchmarks/sgolam_agent_compute.py [--episodes episodes/val.json] [--count 4]
        [--steps 400] [--config default] [--repeats 3] [--root scenes] [--cache DIR]

Each of --count episodes (spread evenly over the file, so over its scenes) is run once in the
MuJoCo task with the agent, and every observation it was given (256 x 256 RGB-D, GPS, compass,
goal) is recorded, up to --steps steps; with --cache the recordings are kept as .npz files and
reused by later runs. The recording is then replayed through --repeats fresh agents; the agent is
deterministic, so every replay takes the recorded actions (checked). A step's time per module is
its minimum over the replays, which filters out other processes on a shared machine; rendering
and the task's own work are not in it. Prints the median, p95, mean and max per module
(mapping, goals, costmap, frontier, planner, policy) and of the whole step.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from pathlib import Path

import numpy as np

from sgolam_cli.sim.gl_backend import configure

configure()  # before anything imports mujoco

from sgolam_cli.agents.base import TaskInfo  # noqa: E402
from sgolam_cli.agents.sgolam import SGoLAMAgent, load_config  # noqa: E402
from sgolam_cli.task.multion import MultiONTask  # noqa: E402
from sgolam_cli.task.scene import LoadedScene  # noqa: E402
from sgolam_cli.world.episodes import load_episodes  # noqa: E402

_ARRAYS = ("rgb", "depth", "gps", "compass", "objectgoal", "collided")


def record(root: Path, episode, config, steps: int) -> tuple[TaskInfo, list[dict], list[int]]:
    """Runs the agent on one episode for up to steps steps; returns its task info, observations
    and actions."""
    scene = LoadedScene.from_disk(root, episode.scene_id)
    try:
        task, agent = MultiONTask(scene), SGoLAMAgent(config)
        obs = task.reset(episode)
        info = task.task_info()
        agent.reset(info)
        observations, actions, done = [], [], False
        while not done and len(actions) < steps:
            observations.append(obs)
            actions.append(agent.act(obs))
            obs, done = task.step(actions[-1])
    finally:
        scene.close()
    return info, observations, actions


def save(path: Path, info: TaskInfo, observations: list[dict], actions: list[int]) -> None:
    arrays = {key: np.stack([np.asarray(o[key]) for o in observations]) for key in _ARRAYS}
    np.savez_compressed(path, actions=np.array(actions), info=json.dumps(info.__dict__), **arrays)


def load(path: Path) -> tuple[TaskInfo, list[dict], list[int]]:
    data = np.load(path)
    raw = json.loads(str(data["info"]))
    info = TaskInfo(**{k: tuple(v) if isinstance(v, list) else v for k, v in raw.items()})
    count = len(data["actions"])
    columns = {key: data[key] for key in _ARRAYS}
    observations = [{key: columns[key][i] for key in _ARRAYS} | {"goals": info.goals} for i in range(count)]
    for o in observations:
        o["compass"], o["objectgoal"], o["collided"] = float(o["compass"]), int(o["objectgoal"]), bool(o["collided"])
    return info, observations, data["actions"].tolist()


def replay(config, info: TaskInfo, observations: list[dict], actions: list[int], repeats: int) -> dict[str, np.ndarray]:
    """Returns {section: (steps,) seconds}, the minimum over repeats fresh agents."""
    runs = []
    for _ in range(repeats):
        agent = SGoLAMAgent(config)
        agent.reset(info)
        taken = [agent.act(o) for o in observations]
        if taken != actions:
            raise RuntimeError("the agent is not deterministic: a replay took other actions")
        runs.append(agent.profiler.times())
    return {name: np.min([run[name] for run in runs], axis=0) for name in runs[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=Path, default=Path("episodes/val.json"))
    parser.add_argument("--root", type=Path, default=Path("scenes"))
    parser.add_argument("--count", type=int, default=4, help="episodes, spread over the file")
    parser.add_argument("--steps", type=int, default=400, help="recorded steps per episode, at most")
    parser.add_argument("--config", default="default", help="paper, default or a TOML file")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cache", type=Path, default=None, help="keep and reuse recordings here")
    args = parser.parse_args()
    config = load_config(args.config)
    digest = hashlib.sha1(json.dumps(config.to_dict(), sort_keys=True).encode()).hexdigest()[:10]
    episodes = load_episodes(args.episodes, args.root).episodes
    picked = [episodes[int(i)] for i in np.linspace(0, len(episodes) - 1, args.count).round()]
    per_step: dict[str, list[np.ndarray]] = {}
    for episode in picked:
        cached = args.cache / f"{episode.episode_id}-{digest}-{args.steps}.npz" if args.cache else None
        tic = time.perf_counter()
        if cached is not None and cached.is_file():
            info, observations, actions = load(cached)
            source = "cached"
        else:
            info, observations, actions = record(args.root, episode, config, args.steps)
            source = "recorded"
            if cached is not None:
                cached.parent.mkdir(parents=True, exist_ok=True)
                save(cached, info, observations, actions)
        print(f"{episode.episode_id} ({episode.scene_id}): {len(actions)} steps {source} "
              f"in {time.perf_counter() - tic:.1f} s", file=sys.stderr)
        for name, seconds in replay(config, info, observations, actions, args.repeats).items():
            per_step.setdefault(name, []).append(seconds)
    height, width = info.image_size
    total_steps = sum(len(chunk) for chunk in per_step["total"])
    print(f"SGoLAM agent compute per step: config {args.config!r}, {width} x {height} RGB-D, "
          f"{total_steps} steps of {len(picked)} episodes of {args.episodes}, min over {args.repeats} replays")
    print(f"{'module':9s} {'median':>8s} {'p95':>8s} {'mean':>8s} {'max':>8s}   [ms]")
    for name, chunks in per_step.items():
        ms = np.concatenate(chunks) * 1e3
        print(f"{name:9s} {np.median(ms):8.3f} {np.percentile(ms, 95):8.3f} {ms.mean():8.3f} {ms.max():8.1f}")


if __name__ == "__main__":
    main()
