"""Per-step cost of tracking the goals (task/goal_tracking.py: pixel-exact visibility, reach)
against the rest of the step, in the same run of the same episodes.

usage: python benchmarks/goal_tracking.py [AGENT=sgolam] [EPISODES=3] [STEPS=600]   (from the checkout's root)

Runs the agent on the first EPISODES episodes of episodes/val.json (at most STEPS steps each),
the loop of eval/runner.run_episode with each part timed: act(), task.step() (motion, rules and
the RGB-D render) and the tracker's update(). Prints the mean, median and p95 [ms] of each and
the tracker's share of a step's time (the sum of the means), and how many segmentation passes
the visibility needed. The tracker reads the finished frame, so timing it apart is the same as
timing the loop with and without it. Each goal's geodesic distance field, which the task builds
at the first query (the tracker's first step within 1.5 m, else FOUND's), is built before the
episode and timed apart: FOUND needs it anyway.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.task.goal_tracking import GoalTracker
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import load_episodes


def main(agent_name: str = "sgolam", count: int = 3, steps: int = 600) -> None:
    episodes = load_episodes(Path("episodes/val.json"), Path("scenes")).episodes[:count]
    times: dict[str, list[float]] = {"act": [], "step": [], "tracker": []}
    passes, fields = 0, []
    for episode in episodes:
        scene = LoadedScene.from_disk("scenes", episode.scene_id)
        task, agent = MultiONTask(scene), load_agent(agent_name)
        obs = task.reset(episode)
        for j in range(episode.num_goals):
            t = time.perf_counter()
            task.goal_distance(j)
            fields.append(time.perf_counter() - t)
        tracker = GoalTracker(task)
        tracker.update()
        agent.reset(task.task_info())
        done, n = False, 0
        while not done and n < steps:
            t0 = time.perf_counter()
            action = agent.act(obs)
            t1 = time.perf_counter()
            obs, done = task.step(action)
            t2 = time.perf_counter()
            if not done:
                tracker.update()
            t3 = time.perf_counter()
            times["act"].append(t1 - t0)
            times["step"].append(t2 - t1)
            times["tracker"].append(t3 - t2)
            n += 1
        passes += tracker.visibility.segmentation_passes
        scene.close()
    means = {k: float(np.mean(v)) * 1e3 for k, v in times.items()}
    for k, v in times.items():
        a = np.asarray(v) * 1e3
        print(f"{k:8s} mean {a.mean():7.3f}  median {np.median(a):7.3f}  p95 {np.percentile(a, 95):7.3f} ms")
    share = means["tracker"] / (means["act"] + means["step"])
    print(f"{len(times['act'])} steps of {agent_name}; tracker / (act + step) = {100 * share:.1f} % of the mean step; "
          f"{passes} segmentation passes; a goal's distance field {1e3 * np.mean(fields):.0f} ms once (mean)")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(args[0] if args else "sgolam", int(args[1]) if len(args) > 1 else 3, int(args[2]) if len(args) > 2 else 600)
