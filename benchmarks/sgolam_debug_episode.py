"""Runs one episode with an SGoLAM agent and draws what it believed over the true house.

    python benchmarks/sgolam_debug_episode.py EPISODES EPISODE_ID [--agent-config paper]
        [--root scenes] [--out runs/debug] [--every 0] [--at STEP ...]

Writes OUT/EPISODE_ID-final.png (and one picture per --at step or every --every steps): the
scene's layout (true walls, furniture and cylinders, goals numbered), the agent's occupancy map
registered back into the world frame (free cells pale blue, occupied cells red), its goal-map
cells and estimates (crosses in the goal's colour), its planned path (magenta) and target, the
last frontier cells considered (green), the
trajectory (orange) and collisions (black dots). Also prints a line per FOUND and the end.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import cv2
import numpy as np

from sgolam_cli.sim.gl_backend import configure

configure()  # before anything imports mujoco

from sgolam_cli.agents.base import FOUND  # noqa: E402
from sgolam_cli.agents.sgolam import SGoLAMAgent
from sgolam_cli.eval.runner import StepHook, run_episode
from sgolam_cli.categories import COLOURS
from sgolam_cli.task.multion import MultiONTask
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.dataset.generator import episode_leg_paths
from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.eval.pictures.topdown import GOAL_BGR, draw_episode, draw_layout, legend


def start_to_world(episode, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Start-frame (forward, left) points [m] -> world (x, y) [m]."""
    c, s = math.cos(episode.start_yaw), math.sin(episode.start_yaw)
    x0, y0 = episode.start_position[:2]
    return np.stack([x0 + c * np.asarray(x) - s * np.asarray(y), y0 + s * np.asarray(x) + c * np.asarray(y)], -1)


def draw(scene: LoadedScene, episode, agent: SGoLAMAgent, task: MultiONTask, path: Path, lines: list[str],
         scale: float = 60.0) -> None:
    canvas = draw_layout(scene.layout, scale=scale)
    state = agent.debug_state()
    frame = agent.occupancy.frame
    occupancy = state["occupancy"]
    overlay = canvas.image.copy()
    half = max(1, int(round(frame.cell_size * canvas.scale / 2)))
    for value, bgr in ((1, (250, 210, 150)), (2, (30, 30, 220))):
        rows, cols = np.nonzero(occupancy == value)
        x, y = frame.to_world(rows, cols)
        for px, py in canvas.px(start_to_world(episode, x, y)):
            cv2.rectangle(overlay, (int(px) - half, int(py) - half), (int(px) + half, int(py) + half), bgr, -1)
    canvas.image = cv2.addWeighted(canvas.image, 0.45, overlay, 0.55, 0)
    draw_episode(canvas, episode, episode_leg_paths(scene.nav, episode))
    goal_map = state["goal_map"]
    for k, colour in enumerate(COLOURS):
        rows, cols = np.nonzero(goal_map[:, :, k])
        if rows.size == 0:
            continue
        x, y = frame.to_world(rows, cols)
        pts = canvas.px(start_to_world(episode, x, y))
        bgr = GOAL_BGR[colour]
        for px, py in pts:
            cv2.circle(canvas.image, (int(px), int(py)), 1, bgr, -1)
        estimate = agent.goals.goal_map.estimate(k)
        ex, ey = canvas.px(start_to_world(episode, estimate[0], estimate[1]))[0]
        cv2.drawMarker(canvas.image, (int(ex), int(ey)), (0, 0, 0), cv2.MARKER_CROSS, 16, 4)
        cv2.drawMarker(canvas.image, (int(ex), int(ey)), bgr, cv2.MARKER_CROSS, 14, 2)
    rows, cols = np.nonzero(state["frontier"])
    if rows.size:
        centre = (state["downsample"] - 1) / 2
        x, y = frame.to_world(rows * state["downsample"] + centre, cols * state["downsample"] + centre)
        for px, py in canvas.px(start_to_world(episode, x, y)):
            cv2.circle(canvas.image, (int(px), int(py)), 2, (0, 160, 0), -1)
    if len(state["path"]):
        x, y = frame.to_world(state["path"][:, 0], state["path"][:, 1])
        canvas.polyline(start_to_world(episode, x, y), (200, 0, 200), 2)
    if len(state["target"]):
        x, y = frame.to_world(*state["target"])
        canvas.disc(start_to_world(episode, x, y), 0.12, (200, 0, 200))
    trajectory = np.array(task.record.trajectory)[:, :2]
    canvas.polyline(trajectory, (0, 140, 255), 1)
    for point in task.record.collision_points:
        canvas.disc(point, 0.05, (0, 0, 0))
    legend(canvas, lines)
    canvas.save(path)


class Debugger(StepHook):
    """Prints each FOUND and draws the agent's beliefs at the chosen steps, before the step."""

    def __init__(self, task: MultiONTask, episode, agent: SGoLAMAgent, args: argparse.Namespace):
        self.task, self.episode, self.agent, self.args, self.step = task, episode, agent, args, 0

    def acted(self, obs: dict, action: int) -> None:
        task, episode, args, step = self.task, self.episode, self.args, self.step
        if action == FOUND:
            print(f"step {step}: FOUND goal {task.goal_index} geodesic {task.goal_distance():.2f} m")
        if step in args.at or (args.every and step % args.every == 0):
            draw(task.scene, episode, self.agent, task, Path(args.out) / f"{episode.episode_id}-{step:04d}.png",
                 [f"{episode.episode_id} step {step} goal {task.goal_index} mode {self.agent._mode}"], args.scale)
        self.step += 1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("episodes")
    parser.add_argument("episode_id")
    parser.add_argument("--agent-config", default="paper")
    parser.add_argument("--root", default="scenes")
    parser.add_argument("--out", default="runs/debug")
    parser.add_argument("--every", type=int, default=0)
    parser.add_argument("--at", type=int, nargs="*", default=[])
    parser.add_argument("--scale", type=float, default=60.0, help="picture scale [px / m]")
    args = parser.parse_args()
    episode = next(e for e in load_episodes(args.episodes, args.root).episodes if e.episode_id == args.episode_id)
    scene = LoadedScene.from_disk(args.root, episode.scene_id)
    task = MultiONTask(scene)
    agent = SGoLAMAgent(args.agent_config)
    out = Path(args.out)
    try:
        record = run_episode(task, agent, episode, hook=Debugger(task, episode, agent, args))
        summary = (f"{episode.episode_id}: {record.end_reason} steps {record.steps} found {len(record.found_at)} "
                   f"path {record.path_length:.1f} m legs {[round(v, 1) for v in record.legs]} "
                   f"collisions {record.collisions}")
        print(summary)
        draw(scene, episode, agent, task, out / f"{episode.episode_id}-final.png", [summary], args.scale)
    finally:
        scene.close()


if __name__ == "__main__":
    main()
