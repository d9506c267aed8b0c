"""The agent's own map as a picture, from the ``debug_state()`` of agents that have one (SGoLAM).

Shown in every frame of an episode's video and, at the episode's end, beside the ground-truth
house in its top-down picture, so that a run gone wrong shows what the agent believed: where it
thought walls and free floor were, which goal cells it had seen, its frontier, path and target.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np

from sgolam_cli.categories import CATEGORY_RGB

FONT = cv2.FONT_HERSHEY_SIMPLEX
AGENT_BGR = (130, 0, 75)  # indigo: no goal has this colour
MAP_PX = 256  # side of the agent-map panel of a video
MAP_UNKNOWN, MAP_FREE, MAP_OCCUPIED = (150, 150, 150), (250, 250, 250), (50, 50, 50)
MAP_FRONTIER, MAP_PATH, MAP_TARGET = (0, 150, 255), (220, 110, 0), (0, 0, 230)


def blank(size: tuple[int, int], label: str) -> np.ndarray:
    """A grey (height, width) panel with a label in the middle."""
    h, w = size
    panel = np.full((h, w, 3), 90, np.uint8)
    (tw, th), _ = cv2.getTextSize(label, FONT, 0.5, 1)
    cv2.putText(panel, label, ((w - tw) // 2, (h + th) // 2), FONT, 0.5, (230, 230, 230), 1, cv2.LINE_AA)
    return panel


def map_window(occupancy: np.ndarray, agent: np.ndarray, path: np.ndarray, margin: int = 6,
               least: int = 24) -> tuple[int, int, int]:
    """(row0, col0, side) of the square of map cells that holds every known cell, the agent and
    the path, with a margin, inside the map."""
    known = occupancy != 0
    rows, cols = np.flatnonzero(known.any(1)), np.flatnonzero(known.any(0))
    r_all = np.concatenate([rows[:1], rows[-1:], agent[:1], path[:, 0]])
    c_all = np.concatenate([cols[:1], cols[-1:], agent[1:], path[:, 1]])
    return square_around(r_all, c_all, margin, least, occupancy.shape[0])


def square_around(rows: np.ndarray, cols: np.ndarray, margin: int, least: int,
                  limit: int) -> tuple[int, int, int]:
    """(row0, col0, side) of the square, at least least and at most limit on a side, centred on
    the box of these (row, col) coordinates grown by margin, shifted to lie inside [0, limit)."""
    r0, r1 = int(rows.min()) - margin, int(math.ceil(rows.max())) + margin + 1
    c0, c1 = int(cols.min()) - margin, int(math.ceil(cols.max())) + margin + 1
    side = min(max(r1 - r0, c1 - c0, least), limit)
    r0, c0 = (r0 + r1 - side) // 2, (c0 + c1 - side) // 2
    return min(max(r0, 0), limit - side), min(max(c0, 0), limit - side), side


def agent_map_panel(state: dict[str, Any] | None, size: int = MAP_PX, missing: str = "no agent map",
                    start_yaw: float = 0.0) -> np.ndarray:
    """The agent's map from ``debug_state()``, cropped to what it has seen, as a size x size image.

    Occupancy (unknown grey, free white, occupied dark), frontier cells orange, goal cells in
    their colours, the planned path blue, the target a red cross, the agent a ring. The agent
    maps in its start frame (GPS and compass are relative to the start pose); start_yaw, the
    episode's start heading, turns the map to the world's orientation so that it matches the
    top-down view of the house beside it.
    """
    if state is None:
        return blank((size, size), missing)
    return turned(start_frame_panel(state, size), start_yaw)


def turned(panel: np.ndarray, angle: float, margin: int = 6) -> np.ndarray:
    """The square panel turned counter-clockwise by angle [rad], cropped again to the square
    around what it shows (anything but unknown grey) and scaled back to its size."""
    if angle == 0.0:
        return panel
    size = panel.shape[0]
    cos, sin = abs(math.cos(angle)), abs(math.sin(angle))
    big = int(math.ceil(size * (cos + sin)))  # holds the whole turned square
    rotation = cv2.getRotationMatrix2D(((size - 1) / 2, (size - 1) / 2), math.degrees(angle), 1.0)
    rotation[:, 2] += (big - size) / 2
    image = cv2.warpAffine(panel, rotation, (big, big), flags=cv2.INTER_LINEAR,
                           borderMode=cv2.BORDER_CONSTANT, borderValue=MAP_UNKNOWN)
    shown = (image != np.array(MAP_UNKNOWN, np.uint8)).any(axis=2)  # never empty: the agent is drawn
    r0, c0, side = square_around(np.flatnonzero(shown.any(1)), np.flatnonzero(shown.any(0)), margin, 1, big)
    return cv2.resize(image[r0:r0 + side, c0:c0 + side], (size, size), interpolation=cv2.INTER_AREA)


def start_frame_panel(state: dict[str, Any], size: int) -> np.ndarray:
    """The map panel in the agent's start frame: forward to the right, left up."""
    occupancy = np.asarray(state["occupancy"])
    m = occupancy.shape[0]
    agent = np.asarray(state.get("agent_cell", (m // 2, m // 2)), float).reshape(2)
    path = np.asarray(state.get("path", np.zeros((0, 2))), float).reshape(-1, 2)
    r0, c0, side = map_window(occupancy, agent, path)
    window = (slice(r0, r0 + side), slice(c0, c0 + side))

    colours = np.array([MAP_UNKNOWN, MAP_FREE, MAP_OCCUPIED], np.uint8)[:, ::-1]
    image = colours[np.clip(occupancy[window], 0, 2)]
    frontier = state.get("frontier")
    factor = int(state.get("downsample", 1))
    if frontier is not None:
        f0r, f0c = r0 // factor, c0 // factor  # the planning cells over the window, then map cells
        coarse = np.asarray(frontier, bool)[f0r:(r0 + side) // factor + 1, f0c:(c0 + side) // factor + 1]
        if coarse.any():
            fine = np.repeat(np.repeat(coarse, factor, 0), factor, 1)
            fine = fine[r0 - f0r * factor:, c0 - f0c * factor:][:image.shape[0], :image.shape[1]]
            image[:fine.shape[0], :fine.shape[1]][fine] = MAP_FRONTIER
    goal_map = state.get("goal_map")
    if goal_map is not None:
        cells = np.asarray(goal_map, bool)[window]
        for category in range(min(cells.shape[-1], len(CATEGORY_RGB))):
            image[cells[..., category]] = CATEGORY_RGB[category][::-1]
    k = size / image.shape[0]
    image = cv2.resize(image, (size, size), interpolation=cv2.INTER_NEAREST)

    def px(cells: np.ndarray) -> np.ndarray:
        cells = np.asarray(cells, float).reshape(-1, 2)
        return np.stack([(cells[:, 1] - c0 + 0.5) * k, (cells[:, 0] - r0 + 0.5) * k], 1).round().astype(np.int32)

    if len(path) > 1:
        cv2.polylines(image, [px(path)], False, MAP_PATH, 2, cv2.LINE_AA)
    target = np.asarray(state.get("target", ()), float)
    if target.size == 2:
        x, y = px(target)[0]
        cv2.drawMarker(image, (int(x), int(y)), MAP_TARGET, cv2.MARKER_CROSS, 12, 2)
    x, y = px(agent)[0]
    cv2.circle(image, (int(x), int(y)), 5, AGENT_BGR, -1, cv2.LINE_AA)
    cv2.circle(image, (int(x), int(y)), 5, (0, 0, 0), 1, cv2.LINE_AA)
    return image
