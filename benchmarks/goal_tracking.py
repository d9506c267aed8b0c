"""Per-step cost of tracking the goals (task/goal_tracking.py: pixel-exact visibility, reach)
against the rest of the step, in the same run of the same episodes.

usage: python benchmarks/goal_tracking.py [AGENT=sgolam] [EPISODES=3] [STEPS=600]   (from the checkout's root)

Runs the agent on the first EPISODES episodes of episodes/val.json (at most STEPS steps each),
the loop of eval/runner.run_episode with each part timed by its hook: act(), task.step() (motion,
rules and the RGB-D render) and the tracker's update(). Prints the mean, median and p95 [ms] of each and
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
from sgolam_cli.eval.runner import StepHook, run_episode
from sgolam_cli.task.goal_tracking import GoalTracker
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.episodes import load_episodes


class Clock(StepHook):
    """Times act(), task.step() and the tracker's update() of each step, up to ``steps`` steps an
    episode; builds each goal's distance field before the episode, timed apart."""

    def __init__(self, steps: int):
        self.steps, self.taken, self.fields = steps, 0, []
        self.times: dict[str, list[float]] = {"act": [], "step": [], "tracker": []}
        self.tracker: GoalTracker | None = None

    def started(self, task: MultiONTask) -> None:
        self.taken, self.tracker = 0, None
        for j in range(task.episode.num_goals):
            t = time.perf_counter()
            task.goal_distance(j)
            self.fields.append(time.perf_counter() - t)

    def go_on(self) -> bool:
        self.mark = time.perf_counter()
        return self.taken < self.steps

    def acted(self, obs: dict, action: int) -> None:
        self.mark = self._lap("act")

    def stepped(self, obs: dict | None, done: bool) -> None:
        self.mark = self._lap("step")
        self.taken += 1
        if done:
            self.times["tracker"].append(0.0)  # nothing to track after the last step

    def tracked(self, tracker: GoalTracker) -> None:
        self._lap("tracker")
        self.tracker = tracker

    def _lap(self, part: str) -> float:
        now = time.perf_counter()
        self.times[part].append(now - self.mark)
        return now


def main(agent_name: str = "sgolam", count: int = 3, steps: int = 600) -> None:
    episodes = load_episodes(Path("episodes/val.json"), Path("scenes")).episodes[:count]
    clock, passes = Clock(steps), 0
    for episode in episodes:
        scene = LoadedScene.from_disk("scenes", episode.scene_id)
        run_episode(MultiONTask(scene), load_agent(agent_name), episode, hook=clock)
        passes += clock.tracker.visibility.segmentation_passes if clock.tracker else 0
        scene.close()
    times, fields = clock.times, clock.fields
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
