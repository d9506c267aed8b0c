"""Benchmarks of the whole loop: rendering, the task's own work per step, steps per second."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.episodes import load_episodes


def bench_loop(episodes_path: Path, root: Path, steps: int = 1000, agent_spec: str = "random") -> dict[str, float]:
    """Run an agent for a number of steps over the first episodes of a file and time each part.

    Returns medians per step [ms]: ``render_ms`` (one RGB-D frame), ``task_ms`` (the rest of
    task.step: motion, collisions, rules, observations), ``agent_ms``, and ``steps_per_s``
    overall with ``task_overhead`` = task_ms / render_ms.
    """
    episodes = load_episodes(episodes_path, root).episodes
    scene = LoadedScene.from_disk(root, episodes[0].scene_id)
    render_times: list[float] = []
    render = scene.render

    def timed_render(position, yaw):
        t = time.perf_counter()
        out = render(position, yaw)
        render_times.append(time.perf_counter() - t)
        return out

    scene.render = timed_render
    task, agent = MultiONTask(scene), load_agent(agent_spec)
    step_times, agent_times, frame_of_step = [], [], []
    same_scene = [e for e in episodes if e.scene_id == episodes[0].scene_id]
    start = time.perf_counter()
    try:
        i = 0
        while len(step_times) < steps:
            obs = task.reset(same_scene[i % len(same_scene)])
            agent.reset(task.task_info())
            i += 1
            done = False
            while not done and len(step_times) < steps:
                t0 = time.perf_counter()
                action = agent.act(obs)
                t1 = time.perf_counter()
                n = len(render_times)
                obs, done = task.step(action)
                step_times.append(time.perf_counter() - t1)
                agent_times.append(t1 - t0)
                frame_of_step.append(render_times[n] if len(render_times) > n else 0.0)
        total = time.perf_counter() - start
    finally:
        scene.close()
    step, frame = np.array(step_times), np.array(frame_of_step)
    rendered = frame > 0
    render_ms = float(np.median(frame[rendered])) * 1e3
    task_ms = float(np.median(step[rendered] - frame[rendered])) * 1e3
    return {"steps": float(steps), "render_ms": render_ms, "task_ms": task_ms,
            "agent_ms": float(np.median(agent_times)) * 1e3, "task_overhead": task_ms / render_ms,
            "steps_per_s": steps / total}
