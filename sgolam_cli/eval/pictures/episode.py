"""Top-down pictures of an episode as it ran: the ground-truth house with what the agent did.

``sgolam eval --topdown`` writes one per episode (``topdown/<episode_id>.png``), and ``sgolam
show`` draws the same picture again from the stored actions. On the house (``eval.topdown``:
rooms, navigable area, furniture, the start arrow, the goals numbered in their colours, each
leg's shortest path dashed) it draws
the trajectory (blue), a ring in goal j's colour labelled ``Fj`` where FOUND found goal j, a red
cross at every collision, a black X at a wrong FOUND, the last pose (indigo), and above the house
a legend with the episode's metrics. For an agent with a ``debug_state()`` (SGoLAM) its map at
the episode's end stands to the right (``eval.agent_map``: unknown grey, free white, occupied
dark, goal cells in their colours, frontier orange, path blue, target a red cross).
"""

from __future__ import annotations

import copy
import math
from typing import Any

import cv2
import numpy as np

from sgolam_cli.eval.pictures.agent_map import AGENT_BGR, FONT, agent_map_panel
from sgolam_cli.eval.runfolder.folder import topdown_name
from sgolam_cli.task.metrics import METRIC_NAMES
from sgolam_cli.task.multion import EpisodeRecord
from sgolam_cli.world.dataset.generator import episode_leg_paths
from sgolam_cli.world.dataset.episodes import Episode
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.nav.navigation import NavigationMap
from sgolam_cli.eval.pictures.topdown import GOAL_BGR, Canvas, draw_episode, draw_layout

TRAJECTORY_BGR = (200, 90, 20)
COLLISION_BGR = (0, 0, 210)
PICTURE_SCALE = 40.0  # [px / m] of topdown/<id>.png
MAP_TITLE_PX = 24  # [px] above the agent's map in a top-down picture
MIN_PICTURE_WIDTH = 520  # [px], so that the legend has room beside a small house


class ScenePictures:
    """Pictures of one scene's episodes; the drawn house is kept per scale, as it takes 0.1-0.5 s.

    Args:
        layout: the scene's layout.
        nav: its navigation map: the navigable region, drawn hatched green, and the legs' paths.
    """

    def __init__(self, layout: Layout, nav: NavigationMap):
        self.layout, self.nav = layout, nav
        self._houses: dict[float, Canvas] = {}

    def canvas(self, episode: Episode, scale: float = PICTURE_SCALE) -> Canvas:
        """A fresh canvas of the house at this scale [px / m] with the episode's start and goals."""
        if scale not in self._houses:
            self._houses[scale] = draw_layout(self.layout, self.nav.region, scale)
        canvas = copy.copy(self._houses[scale])
        canvas.image = canvas.image.copy()
        draw_episode(canvas, episode, episode_leg_paths(self.nav, episode))
        return canvas

    def video_scale(self, height: int, max_width: int) -> float:
        """The scale [px / m] at which the house fits in height x max_width pixels."""
        x0, y0, x1, y1 = self.layout.bounds()
        return min(height / (y1 - y0 + 1.0), max_width / (x1 - x0 + 1.0)) * 0.999

    def topdown(self, episode: Episode, record: EpisodeRecord, agent: str = "",
                agent_state: dict[str, Any] | None = None, map_note: str = "") -> np.ndarray:
        """The BGR picture of a finished (or errored) episode, with the legend above the house
        and, given the agent's ``debug_state()`` at the end, its map beside the house (or, with
        a map_note instead, a grey panel saying why there is none)."""
        canvas = self.canvas(episode)
        draw_record(canvas, episode, record)
        draw_pose(canvas, record.trajectory[-1] if record.trajectory else None)
        image = canvas.image
        if agent_state is not None or map_note:
            image = beside_agent_map(image, agent_state, map_note, episode.start_yaw)
        return with_legend(image, legend_lines(record, agent))

    def topdown_file(self, episode: Episode, record: EpisodeRecord, agent: str = "",
                     agent_state: dict[str, Any] | None = None, map_note: str = "") -> dict[str, bytes]:
        """{"topdown/<episode_id>.png": PNG bytes}."""
        image = self.topdown(episode, record, agent, agent_state, map_note)
        return {topdown_name(episode.episode_id): encode_png(image)}


def beside_agent_map(house: np.ndarray, state: dict[str, Any] | None, note: str = "",
                     start_yaw: float = 0.0) -> np.ndarray:
    """The house picture with the agent's map (or a grey panel with the note) to its right, as
    tall as the house (at least MAP_TITLE_PX + 256 px), titled; both on white. The map is turned
    by the episode's start_yaw, from the agent's start frame to the house's orientation."""
    h, w = house.shape[:2]
    side = max(h - MAP_TITLE_PX, 256)
    panel = agent_map_panel(state, side, note or "no agent map", start_yaw)
    out = np.full((max(h, side + MAP_TITLE_PX), w + 12 + side, 3), 255, np.uint8)
    out[:h, :w] = house
    out[MAP_TITLE_PX:MAP_TITLE_PX + side, w + 12:] = panel
    cv2.putText(out, "the agent's map at the end", (w + 12, 16),
                FONT, 0.42, (60, 60, 60), 1, cv2.LINE_AA)
    return out


def goal_colour(category: str) -> tuple[int, int, int]:
    return GOAL_BGR[category.removeprefix("cylinder_")]


def cross(canvas: Canvas, p, half_px: int, bgr, thickness: int = 1) -> None:
    x, y = (int(v) for v in canvas.px(p)[0])
    cv2.line(canvas.image, (x - half_px, y - half_px), (x + half_px, y + half_px), bgr, thickness, cv2.LINE_AA)
    cv2.line(canvas.image, (x - half_px, y + half_px), (x + half_px, y - half_px), bgr, thickness, cv2.LINE_AA)


def draw_path(canvas: Canvas, trajectory, start: int = 0) -> None:
    """The trajectory [(x, y, yaw)] from index start on, as a polyline."""
    pts = [(x, y) for x, y, _ in trajectory[max(0, start - 1):]]
    canvas.polyline(pts, TRAJECTORY_BGR, 2)


def draw_collision(canvas: Canvas, p) -> None:
    cross(canvas, p, max(3, int(0.08 * canvas.scale)), COLLISION_BGR, 2 if canvas.scale >= 25 else 1)


def draw_found(canvas: Canvas, episode: Episode, record: EpisodeRecord, goal: int) -> None:
    """A ring in goal j's colour, labelled Fj, where FOUND found it (goal: 0-based)."""
    step = record.found_steps[goal]
    x, y, _ = record.trajectory[min(step - 1, len(record.trajectory) - 1)]  # FOUND does not move
    c = tuple(int(v) for v in canvas.px((x, y))[0])
    r = max(4, int(round(0.3 * canvas.scale)))
    colour = goal_colour(episode.goals[goal].category)
    cv2.circle(canvas.image, c, r + 1, (30, 30, 30), 1, cv2.LINE_AA)
    cv2.circle(canvas.image, c, r, colour, max(2, r // 4), cv2.LINE_AA)
    size = 0.4 if canvas.scale >= 25 else 0.3
    cv2.putText(canvas.image, f"F{goal + 1}", (c[0] + r + 2, c[1] - r // 2), FONT, size, (20, 20, 20), 1, cv2.LINE_AA)


def draw_wrong_found(canvas: Canvas, p) -> None:
    cross(canvas, p, max(5, int(0.25 * canvas.scale)), (0, 0, 0), 3)
    x, y = (int(v) for v in canvas.px(p)[0])
    cv2.putText(canvas.image, "wrong FOUND", (x + 8, y + 4), FONT, 0.4, (0, 0, 0), 1, cv2.LINE_AA)


def draw_record(canvas: Canvas, episode: Episode, record: EpisodeRecord) -> None:
    """The whole trajectory, collisions, FOUND calls and a wrong FOUND of a record."""
    draw_path(canvas, record.trajectory)
    for p in record.collision_points:
        draw_collision(canvas, p)
    for goal in range(len(record.found_steps)):
        draw_found(canvas, episode, record, goal)
    if record.end_reason == "wrong_found" and record.trajectory:
        draw_wrong_found(canvas, record.trajectory[-1][:2])


def draw_pose(canvas: Canvas, pose) -> None:
    """The agent: a disc of its radius and an arrow along its heading."""
    if pose is None:
        return
    x, y, yaw = pose
    canvas.disc((x, y), 0.12, AGENT_BGR, outline=(0, 0, 0))
    canvas.arrow((x, y), yaw, 0.45, AGENT_BGR)


def legend_lines(record: EpisodeRecord, agent: str) -> list[str]:
    m = record.metrics
    geodesic = float(sum(record.legs))
    values = {"success": f"{int(m.success)}", "progress": f"{m.progress:.2f}", "spl": f"{m.spl:.2f}",
              "ppl": f"{m.ppl:.2f}"}
    return [
        f"{record.episode_id}  {record.scene_id}  agent {agent}  end: {record.end_reason or 'running'}",
        "  ".join(f"{METRIC_NAMES[k]} {v}" for k, v in values.items()),
        f"steps {record.steps}  path {record.path_length:.1f} m  geodesic {geodesic:.1f} m  "
        f"goals found {len(record.found_at)}/{record.num_goals}  collisions {record.collisions}",
        "orange: start  blue line: trajectory  dashed: shortest path of each leg  indigo: last pose  "
        "x: collision  Fj ring: FOUND of goal j  numbered discs: goals in order",
    ]


def wrap(lines: list[str], width: int, size: float) -> list[str]:
    """Lines broken between their items (separated by two spaces) to fit in width pixels."""
    out = []
    for line in lines:
        current = ""
        for item in line.split("  "):
            trial = f"{current}  {item}" if current else item
            if current and cv2.getTextSize(trial, FONT, size, 1)[0][0] > width:
                out.append(current)
                current = item
            else:
                current = trial
        out.append(current)
    return out


def with_legend(image: np.ndarray, lines: list[str], size: float = 0.45) -> np.ndarray:
    """The image widened to MIN_PICTURE_WIDTH and a white strip above it holding the lines."""
    h, w = image.shape[:2]
    if w < MIN_PICTURE_WIDTH:
        pad = np.full((h, MIN_PICTURE_WIDTH - w, 3), 255, np.uint8)
        image = np.hstack([image, pad])
        w = MIN_PICTURE_WIDTH
    lines = wrap(lines, w - 16, size)
    step = int(math.ceil(22 * size / 0.45))
    strip = np.full((step * len(lines) + 10, w, 3), 255, np.uint8)
    for i, line in enumerate(lines):
        cv2.putText(strip, line, (8, step * (i + 1)), FONT, size, (20, 20, 20), 1, cv2.LINE_AA)
    return np.vstack([strip, image])


def encode_png(image: np.ndarray) -> bytes:
    ok, data = cv2.imencode(".png", image)
    if not ok:
        raise RuntimeError("OpenCV could not encode a PNG")
    return data.tobytes()
