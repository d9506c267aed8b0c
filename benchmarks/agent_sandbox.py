"""What the sandbox (eval/isolation/sandbox.py) costs a plug-in agent: per episode, the start of its process
(the proxy made, the module imported, the agent built, its first reset()), and per step, act().

usage: python benchmarks/agent_sandbox.py [STARTS=10] [STEPS=300]   (from the checkout's root)

Both with the same agent (benchmarks/agent_isolation.py's Turner, whose act() costs nothing) in
its own process, in the sandbox and as the user (--no-sandbox). Prints the median and mean of
each [ms] and the difference. A step's cost comes from the round trip and the images' copy,
which the sandbox leaves as they are; a start pays for bwrap's namespaces and mounts.
"""

from __future__ import annotations

import sys
import time


def main(starts: int = 10, steps: int = 300) -> None:
    from sgolam_cli.sim.gl_backend import configure

    configure()
    from pathlib import Path

    import numpy as np

    from sgolam_cli.eval.isolation.agent_proxy import AgentProxy, Isolation
    from sgolam_cli.eval.runner import run_episode
    from sgolam_cli.eval.isolation.sandbox import sandbox_problem
    from sgolam_cli.task.multion import MultiONTask, TaskConfig
    from sgolam_cli.task.scene import LoadedScene
    from sgolam_cli.world.dataset.episodes import load_episodes
    sys.path.insert(0, str(Path.cwd()))  # benchmarks.agent_isolation, which the agent's process imports too
    from benchmarks.agent_isolation import Timed

    if sandbox_problem():
        sys.exit(f"no sandbox here: {sandbox_problem()}")
    episode = load_episodes(Path("episodes/minival.json"), Path("scenes")).episodes[0]
    task = MultiONTask(LoadedScene.from_disk(Path("scenes"), episode.scene_id), TaskConfig(max_steps=steps))
    info = (task.reset(episode), task.task_info())[1]
    results = {}
    for where, sandbox in (("sandbox", True), ("user", False)):
        start_ms = []
        for _ in range(starts):
            started = time.perf_counter()
            agent = AgentProxy("benchmarks.agent_isolation:Turner", None, Isolation(sandbox=sandbox))
            agent.reset(info)
            start_ms.append((time.perf_counter() - started) * 1e3)
            agent.close()
        agent = AgentProxy("benchmarks.agent_isolation:Turner", None, Isolation(sandbox=sandbox))
        timed = Timed(agent)
        run_episode(task, timed, episode)
        agent.close()
        step_ms = np.array(timed.times[10:]) * 1e3
        results[where] = (np.median(start_ms), np.mean(start_ms), np.median(step_ms), step_ms.mean())
        print(f"{where:8} start {results[where][0]:7.1f} ms median ({results[where][1]:.1f} mean, {starts} starts); "
              f"act() {results[where][2]:.3f} ms median ({results[where][3]:.3f} mean, {len(step_ms)} steps)")
    (s0, s1, a0, a1), (u0, u1, b0, b1) = results["sandbox"], results["user"]
    print(f"sandbox overhead: {s0 - u0:.1f} ms a start (median), {a0 - b0:+.3f} ms a step (median; mean {a1 - b1:+.3f})")
    task.scene.close()


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
