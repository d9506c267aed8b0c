"""The learned agents' own compute per step (numpy forward pass), on real rendered observations.

    python benchmarks/learned_agent_compute.py [--agents nomap,projneural] [--episodes episodes/minival.json]
        [--steps 200] [--repeats 3]

The file's episodes are run in turn with each agent (256 x 256 RGB-D frames, as eval renders
them) until --steps steps, and every observation is kept; then --repeats fresh agents replay
them (seeded, so they act the same). A step's time is its minimum over the replays, which filters
out other processes on a shared machine. Prints the median, mean and p95 of the whole act() and
of its first part, the 256 -> 64 px image shrink (inputs.image_input).
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

import numpy as np

from sgolam_cli.sim.gl_backend import configure

configure()  # before anything imports mujoco

from sgolam_cli.agents.learned.inputs import image_input  # noqa: E402
from sgolam_cli.agents.registry import load_agent  # noqa: E402
from sgolam_cli.eval.runner import StepHook, run_episode  # noqa: E402
from sgolam_cli.task.multion import MultiONTask  # noqa: E402
from sgolam_cli.task.scene import LoadedScene  # noqa: E402
from sgolam_cli.task.spec import MULTION_RULES  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402


class Observations(StepHook):
    """Keeps every observation the agent acted on."""

    def __init__(self):
        self.kept: list[dict] = []

    def acted(self, obs: dict, action: int) -> None:
        self.kept.append(obs)


def record(name: str, episodes: str, root: str, steps: int) -> list[tuple[object, list[dict]]]:
    """(task info, observations) of the file's episodes in turn, run by the agent, until steps."""
    recorded, total = [], 0
    for episode in load_episodes(episodes, root).episodes:
        scene = LoadedScene.from_disk(root, episode.scene_id)
        task = MultiONTask(scene, replace(MULTION_RULES, max_steps=steps - total))
        seen = Observations()
        run_episode(task, load_agent(name), episode, hook=seen)
        scene.close()
        observations = seen.kept
        recorded.append((task.task_info(), observations))
        total += len(observations)
        if total >= steps:
            break
    return recorded


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--agents", default="nomap,projneural")
    parser.add_argument("--episodes", default="episodes/minival.json")
    parser.add_argument("--root", default="scenes")
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    for name in args.agents.split(","):
        recorded = record(name, args.episodes, args.root, args.steps)
        count = sum(len(observations) for _, observations in recorded)
        act, shrink = np.full(count, np.inf), np.full(count, np.inf)
        for _ in range(args.repeats):
            i = 0
            for info, observations in recorded:
                agent = load_agent(name)
                agent.reset(info)
                for obs in observations:
                    t = time.perf_counter()
                    agent.act(obs)
                    act[i] = min(act[i], time.perf_counter() - t)
                    t = time.perf_counter()
                    image_input(obs["rgb"], obs["depth"], agent.config["image_size"], info.max_depth)
                    shrink[i] = min(shrink[i], time.perf_counter() - t)
                    i += 1
        for part, times in (("act", act), ("image shrink", shrink)):
            ms = times * 1000
            print(f"{name:10s} {part:12s} {len(ms)} steps: median {np.median(ms):.2f} ms, mean {ms.mean():.2f}, "
                  f"p95 {np.percentile(ms, 95):.2f}")


if __name__ == "__main__":
    main()
