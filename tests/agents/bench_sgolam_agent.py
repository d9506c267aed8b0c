"""Measures the SGoLAM agent's per-step compute in a toy house (not a test; run it by hand).

    python tests/agents/bench_sgolam_agent.py [--size 256] [--config paper] [--episodes 3]
        [--house small|large] [--repeats 3]

Each episode is run once (toy rendering, not timed) while its observations are recorded; the
recording is then replayed through fresh agents --repeats times, and each step's time per
module is the minimum over the replays, which filters out other processes on a shared machine.
The agent is deterministic, so every replay takes the same actions.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from sgolam_toyworld import ToyEpisode, ToyWorld  # noqa: E402

from sgolam_cli.agents.base import TaskInfo  # noqa: E402
from sgolam_cli.agents.sgolam import SGoLAMAgent  # noqa: E402


def house() -> ToyWorld:
    """A 12 x 9 m house: five rooms, doors of 0.9 to 1.2 m, furniture, all 8 cylinders."""
    world = ToyWorld.room(12, 9, cell=0.02)
    world.wall(4.0, 0, 4.1, 9)
    world.opening(4.0, 1.5, 4.1, 2.5)
    world.opening(4.0, 6.0, 4.1, 7.0)
    world.wall(8.0, 0, 8.1, 9)
    world.opening(8.0, 3.5, 8.1, 4.6)
    world.wall(0, 4.5, 4.0, 4.6)
    world.opening(2.0, 4.5, 2.9, 4.6)
    world.wall(8.1, 5.0, 12, 5.1)
    world.opening(9.5, 5.0, 10.7, 5.1)
    world.wall(5.0, 3.0, 6.5, 4.0, height=0.75)   # a table
    world.wall(1.0, 6.5, 2.0, 8.5, height=0.5)    # a bed
    world.wall(9.0, 1.0, 9.6, 1.6, height=0.45)   # a stool
    world.wall(10.5, 7.5, 11.8, 8.8, height=1.8)  # a wardrobe
    for category, (x, y) in enumerate([(6.0, 7.5), (10.5, 2.5), (1.0, 1.0), (3.0, 8.0),
                                       (6.5, 1.0), (11.0, 6.0), (2.5, 3.5), (9.0, 8.0)]):
        world.cylinder(category, x, y)
    return world


class _Recorder:
    """Wraps an agent and keeps every observation it was given."""

    def __init__(self, agent: SGoLAMAgent):
        self.agent, self.observations, self.actions = agent, [], []

    def reset(self, task: TaskInfo) -> None:
        self.agent.reset(task)

    def act(self, observations: dict) -> int:
        self.observations.append(observations)
        self.actions.append(self.agent.act(observations))
        return self.actions[-1]


def large_house() -> ToyWorld:
    """A 20 x 15 m house (300 m2): a corridor, eight rooms, doors of 0.9 to 1.2 m, furniture."""
    world = ToyWorld.room(20, 15, cell=0.025)
    world.wall(0, 6.0, 20, 6.1)       # corridor between y = 6.1 and 8.0
    world.wall(0, 8.0, 20, 8.1)
    for x in (5.0, 10.0, 15.0):       # rooms south and north of the corridor
        world.wall(x, 0, x + 0.1, 6.0)
        world.wall(x, 8.1, x + 0.1, 15)
    for x0 in (0.0, 5.1, 10.1, 15.1):
        world.opening(x0 + 1.5, 6.0, x0 + 2.5, 6.1)
        world.opening(x0 + 2.0, 8.0, x0 + 3.1, 8.1)
    world.opening(5.0, 2.0, 5.1, 3.0)  # two rooms also open into each other
    world.wall(2.0, 1.0, 3.5, 2.0, height=0.75)
    world.wall(7.0, 10.0, 9.0, 11.5, height=0.5)
    world.wall(12.0, 3.0, 13.0, 3.6, height=0.45)
    world.wall(16.0, 12.5, 19.5, 14.8, height=1.8)
    for category, (x, y) in enumerate([(3.0, 12.0), (8.0, 4.0), (12.5, 11.0), (17.5, 2.5),
                                       (1.0, 7.0), (18.0, 10.0), (6.5, 13.5), (14.0, 1.0)]):
        world.cylinder(category, x, y)
    return world


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--config", default="paper")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--house", choices=("small", "large"), default="small")
    args = parser.parse_args()
    world = house() if args.house == "small" else large_house()
    rng = np.random.default_rng(0)
    starts = ([(2.0, 2.5, 0.3), (6.0, 5.5, -2.0), (10.0, 7.0, 2.5), (6.0, 2.0, 1.6)] if args.house == "small"
              else [(2.0, 3.0, 0.3), (10.0, 7.0, 3.0), (17.0, 12.0, -1.5), (7.5, 1.5, 1.6)])
    per_step: dict[str, list[np.ndarray]] = {}
    for episode in range(args.episodes):
        goals = tuple(int(g) for g in rng.permutation(8)[:3])
        task = TaskInfo(goals=goals, image_size=(args.size, args.size), max_steps=2500, seed=episode)
        recorder = _Recorder(SGoLAMAgent(args.config))
        run = ToyEpisode(world, task, starts[episode % len(starts)]).run(recorder)
        print(f"episode {episode}: goals {goals} found {run.found} wrong {run.wrong_found} steps {run.steps} "
              f"path {run.path_length:.1f} m found_at {[(s, round(d, 2)) for s, d in run.found_at]} "
              f"planner rebuilds {recorder.agent.navigator.rebuilds}")
        replays = []
        for _ in range(args.repeats):
            agent = SGoLAMAgent(args.config)
            agent.reset(task)
            actions = [agent.act(observations) for observations in recorder.observations]
            if actions != recorder.actions:
                raise RuntimeError("the agent is not deterministic: a replay took other actions")
            replays.append(agent.profiler.times())
        for name in replays[0]:
            per_step.setdefault(name, []).append(np.min([times[name] for times in replays], axis=0))
    print(f"per-step compute, {args.size} x {args.size}, config {args.config!r}, min over {args.repeats} replays:")
    for name, chunks in per_step.items():
        ms = np.concatenate(chunks) * 1e3
        print(f"{name:9s} median {np.median(ms):6.2f} ms  p95 {np.percentile(ms, 95):6.2f} ms  "
              f"mean {ms.mean():6.2f} ms  max {ms.max():7.1f} ms")


if __name__ == "__main__":
    main()
