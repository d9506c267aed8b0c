"""Per-step overhead of an isolated plug-in agent (eval/isolation/agent_proxy.py) against the same agent in
the worker's process, on the same episode in the same run.

usage: python benchmarks/agent_isolation.py [STEPS=500] [EPISODE=0]   (from the checkout's root)

Only act() is timed. Isolated, it includes writing rgb and depth into shared memory, the JSON
of the other observations, the round trip over the socket and the agent's process copying the
images out. Two agents: ``Turner``, which turns left every step (its act() costs nothing, so the
isolated time is the proxy's overhead), and the oracle, whose act() makes several ground-truth
requests that the worker answers (with --allow-privileged). Prints the wall-clock time of act()
(mean, median, p95 [ms]) and the CPU time a step costs (mean [ms]): this process's thread in
act(), plus, isolated, the agent's process. On a loaded machine the wall clock also counts the
waits for a core; the CPU time does not.
"""

from __future__ import annotations

import sys
import time
from typing import Any


class Turner:
    """Turns left, always: an agent whose act() costs nothing. Imported by the agent's process,
    so this module imports nothing heavy at its top."""

    def reset(self, task_info: Any) -> None:
        pass

    def act(self, observations: dict) -> int:
        return 2


class Timed:
    """An agent whose act() calls are timed, by the clock and by this thread's CPU time."""

    def __init__(self, agent: Any):
        from sgolam_cli.agents.base import is_privileged

        self.agent, self.times, self.cpu = agent, [], []
        self.uses_ground_truth = is_privileged(agent)

    def reset(self, task_info: Any, ground_truth: Any = None) -> None:
        if self.uses_ground_truth:
            self.agent.reset(task_info, ground_truth=ground_truth)
        else:
            self.agent.reset(task_info)

    def act(self, observations: dict) -> int:
        started, cpu = time.perf_counter(), time.thread_time()
        action = self.agent.act(observations)
        self.times.append(time.perf_counter() - started)
        self.cpu.append(time.thread_time() - cpu)
        return action


def process_cpu_s(pid: int) -> float:
    """User and system CPU time of a process so far [s] (Linux /proc)."""
    import os

    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main(steps: int = 500, index: int = 0) -> None:
    from sgolam_cli.sim.gl_backend import configure

    configure()
    from pathlib import Path

    import numpy as np

    from sgolam_cli.agents.registry import load_agent
    from sgolam_cli.eval.isolation.agent_proxy import AgentProxy, Isolation
    from sgolam_cli.eval.runner import run_episode
    from sgolam_cli.task.multion import MultiONTask, TaskConfig
    from sgolam_cli.task.scene import LoadedScene
    from sgolam_cli.world.dataset.episodes import load_episodes

    episode = load_episodes(Path("episodes/minival.json"), Path("scenes")).episodes[index]
    task = MultiONTask(LoadedScene.from_disk(Path("scenes"), episode.scene_id), TaskConfig(max_steps=steps))
    cases = [("turner", lambda: Turner(), lambda: AgentProxy("benchmarks.agent_isolation:Turner", None, Isolation())),
             ("oracle", lambda: load_agent("oracle"),
              lambda: AgentProxy("sgolam_cli.agents.baselines:OracleAgent", None, Isolation(allow_privileged=True)))]
    print(f"act() per step [ms], episode {episode.episode_id}, up to {steps} steps; the first 10 of each not counted")
    print(f"{'agent':8} {'where':11} {'steps':>5} {'mean':>7} {'median':>7} {'p95':>7} {'cpu':>7}")
    for name, in_process, isolated in cases:
        means = {}
        for where, make in (("in-process", in_process), ("isolated", isolated)):
            agent = make()
            timed = Timed(agent)
            pid = agent.pid if isinstance(agent, AgentProxy) else None
            agent_cpu = process_cpu_s(pid) if pid else 0.0
            run_episode(task, timed, episode)
            agent_cpu = process_cpu_s(pid) - agent_cpu if pid else 0.0  # its reset() too: a step's worth
            if isinstance(agent, AgentProxy):
                agent.close()
            ms = np.array(timed.times[10:]) * 1e3
            cpu = (sum(timed.cpu) + agent_cpu) / len(timed.cpu) * 1e3
            means[where] = ms.mean(), np.median(ms), cpu
            print(f"{name:8} {where:11} {len(ms):5d} {ms.mean():7.3f} {np.median(ms):7.3f} "
                  f"{np.percentile(ms, 95):7.3f} {cpu:7.3f}")
        (mean, median, cpu), (mean0, median0, cpu0) = means["isolated"], means["in-process"]
        print(f"{name:8} overhead of isolation a step [ms]: mean {mean - mean0:.3f}, median {median - median0:.3f}, "
              f"cpu {cpu - cpu0:.3f}")
    task.scene.close()


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
