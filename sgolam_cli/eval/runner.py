"""The batch runner: every episode through the task with one agent, scene by scene.

Episodes run grouped by scene, so a scene is loaded once; rows come back in the episode file's
order. Each finished episode is handed to a callback at once (the report appends it to disk),
and an agent that raises turns its episode into an ``error`` row instead of ending the run.
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sgolam_cli.agents.registry import load_agent
from sgolam_cli.task.multion import EpisodeRecord, MultiONTask, TaskConfig
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.episodes import Episode


@dataclass
class EpisodeOutcome:
    """One finished episode: its record, the time it took and, for an error, the traceback."""

    index: int  # position in the episode file
    record: EpisodeRecord
    wall_time_s: float
    error: str = ""


def run_episode(task: MultiONTask, agent: Any, episode: Episode) -> EpisodeRecord:
    """Run one episode to its end; exceptions of the agent propagate to the caller."""
    obs = task.reset(episode)
    info = task.task_info()
    if getattr(agent, "uses_ground_truth", False):
        agent.reset(info, ground_truth=task.ground_truth())
    else:
        agent.reset(info)
    done = False
    while not done:
        obs, done = task.step(agent.act(obs))
    return task.record


def by_scene(episodes: Iterable[tuple[int, Episode]]) -> dict[str, list[tuple[int, Episode]]]:
    """Episodes grouped by scene, scenes in order of first appearance."""
    groups: dict[str, list[tuple[int, Episode]]] = {}
    for item in episodes:
        groups.setdefault(item[1].scene_id, []).append(item)
    return groups


def run_scene(root: str | Path, scene_id: str, items: list[tuple[int, Episode]], agent_spec: str,
              agent_config: Path | None, on_done: Callable[[EpisodeOutcome], None],
              task_config: TaskConfig = TaskConfig()) -> None:
    """Run a scene's episodes with a fresh agent, calling on_done after each one."""
    scene = LoadedScene.from_disk(root, scene_id)
    try:
        task = MultiONTask(scene, task_config)
        agent = load_agent(agent_spec, agent_config)
        for index, episode in items:
            t = time.perf_counter()
            try:
                record, error = run_episode(task, agent, episode), ""
            except Exception:  # the agent's fault: keep the row, log the traceback, go on
                error = traceback.format_exc()
                record = task.record if task.episode is episode else EpisodeRecord.empty(episode)
                record.end_reason = "error"
                agent = load_agent(agent_spec, agent_config)  # a clean agent for the next episode
            on_done(EpisodeOutcome(index, record, time.perf_counter() - t, error))
    finally:
        scene.close()
