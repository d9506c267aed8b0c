"""Top-down pictures of a scene: rooms, obstacles, navigable area, and an episode's start, goals
and the shortest path of each leg (dashed).

A ``Canvas`` maps metres to pixels (y up in the world, down in the image) so that other layers
(trajectories, agent maps) can draw on the same picture.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
from shapely.geometry import Polygon

from sgolam_cli.errors import InputError
from sgolam_cli.world.dataset.episodes import Episode
from sgolam_cli.world.layout import Layout

ROOM_TINTS = {  # BGR, pale so that obstacles and goals stand out
    "living_room": (200, 225, 240), "kitchen": (200, 240, 225), "dining_room": (215, 235, 245),
    "bedroom": (240, 220, 210), "bathroom": (245, 240, 200), "office": (230, 210, 235),
    "hallway": (225, 225, 225), "storage": (210, 215, 220), "laundry": (240, 235, 215),
    "garage": (205, 205, 205), "balcony": (215, 240, 215), "other": (230, 230, 230),
}
GOAL_BGR = {"red": (0, 0, 230), "green": (0, 200, 0), "blue": (230, 0, 0), "cyan": (220, 220, 0),
            "magenta": (220, 0, 220), "yellow": (0, 220, 240), "black": (20, 20, 20),
            "white": (255, 255, 255)}
LEG_BGR = (70, 70, 70)  # the dashed shortest paths of the legs, dark beside the blue trajectory
# A picture is at most 64 Mpx (192 MB of BGR, and as much again for a fill's mask): a 40 x 40 m
# house at 200 px/m is 64 Mpx; a layout of a 2 km square at 40 px/m would be 6,400 Mpx.
MAX_PICTURE_PIXELS = 64 * 10**6
MARGIN_M = 0.5  # [m] of white around the scene


def picture_size(bounds: tuple[float, float, float, float], scale: float, source: str = "scene") -> tuple[int, int]:
    """(width, height) [px] of a picture of ``bounds`` at ``scale`` px/m.

    Raises:
        InputError: the picture would be over MAX_PICTURE_PIXELS.
    """
    x0, y0, x1, y1 = bounds
    w = int(math.ceil((x1 - x0 + 2 * MARGIN_M) * scale))
    h = int(math.ceil((y1 - y0 + 2 * MARGIN_M) * scale))
    if w * h > MAX_PICTURE_PIXELS:
        most = math.sqrt(MAX_PICTURE_PIXELS / ((x1 - x0 + 2 * MARGIN_M) * (y1 - y0 + 2 * MARGIN_M)))
        raise InputError(source, f"a picture of its {x1 - x0:.0f} x {y1 - y0:.0f} m at {scale:g} px/m would be "
                         f"{w} x {h} px, over {MAX_PICTURE_PIXELS // 10**6} Mpx",
                         fix=f"check the layout's size (a house is tens of metres across), or draw it at "
                             f"{math.floor(most * 10) / 10:g} px/m or less")
    return w, h


class Canvas:
    """An image of a rectangle of the world at a fixed scale [px / m]."""

    def __init__(self, bounds: tuple[float, float, float, float], scale: float = 40.0, source: str = "scene"):
        x0, y0, x1, y1 = bounds
        self.x0, self.y1, self.scale = x0 - MARGIN_M, y1 + MARGIN_M, scale
        w, h = picture_size(bounds, scale, source)
        self.image = np.full((h, w, 3), 255, np.uint8)

    def px(self, pts) -> np.ndarray:
        """World points (N, 2) [m] to integer pixel coordinates (N, 2)."""
        pts = np.asarray(pts, float).reshape(-1, 2)
        return np.stack([(pts[:, 0] - self.x0) * self.scale, (self.y1 - pts[:, 1]) * self.scale], 1).round().astype(np.int32)

    def fill(self, geometry, bgr, outline=None) -> None:
        for poly in getattr(geometry, "geoms", [geometry]):
            if poly.is_empty:
                continue
            rings = [self.px(poly.exterior.coords)] + [self.px(r.coords) for r in poly.interiors]
            mask = np.zeros(self.image.shape[:2], np.uint8)
            cv2.fillPoly(mask, [rings[0]], 1)
            for hole in rings[1:]:
                cv2.fillPoly(mask, [hole], 0)
            self.image[mask.astype(bool)] = bgr
            if outline is not None:
                cv2.polylines(self.image, rings, True, outline, 1, cv2.LINE_AA)

    def polyline(self, pts, bgr, thickness: int = 2) -> None:
        if len(pts) > 1:
            cv2.polylines(self.image, [self.px(pts)], False, bgr, thickness, cv2.LINE_AA)

    def dashed(self, pts, bgr, thickness: int = 1, dash_px: float = 7.0, gap_px: float = 5.0) -> None:
        """A polyline drawn in dashes that run on across its corners."""
        for a, b in dash_segments(self.px(pts).astype(float), dash_px, gap_px):
            cv2.line(self.image, tuple(map(int, np.round(a))), tuple(map(int, np.round(b))), bgr, thickness,
                     cv2.LINE_AA)

    def disc(self, p, radius_m: float, bgr, outline=(60, 60, 60)) -> None:
        c = tuple(int(v) for v in self.px(p)[0])
        r = max(2, int(round(radius_m * self.scale)))
        cv2.circle(self.image, c, r, bgr, -1, cv2.LINE_AA)
        cv2.circle(self.image, c, r, outline, 1, cv2.LINE_AA)

    def arrow(self, p, yaw: float, length_m: float, bgr) -> None:
        q = (p[0] + length_m * math.cos(yaw), p[1] + length_m * math.sin(yaw))
        a, b = self.px([p, q])
        cv2.arrowedLine(self.image, tuple(map(int, a)), tuple(map(int, b)), bgr, 2, cv2.LINE_AA, tipLength=0.35)

    def text(self, p, label: str, bgr=(40, 40, 40), size: float = 0.4, center: bool = False) -> None:
        x, y = (int(v) for v in self.px(p)[0])
        if center:
            (w, h), _ = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, size, 1)
            x, y = x - w // 2, y + h // 2
        cv2.putText(self.image, label, (x, y), cv2.FONT_HERSHEY_SIMPLEX, size, bgr, 1, cv2.LINE_AA)

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        if not cv2.imwrite(str(path), self.image):
            raise OSError(f"could not write {path}")
        return path


def dash_segments(pts: np.ndarray, dash: float, gap: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """The dashes (start, end) of a polyline (N, 2): dash long, gap apart, measured along it."""
    dashes, period, travelled = [], dash + gap, 0.0  # travelled: distance along the line so far
    for a, b in zip(pts, pts[1:]):
        length = float(np.hypot(*(b - a)))
        if length == 0:
            continue
        t = 0.0  # distance along this segment
        while t < length:
            phase = (travelled + t) % period
            step = min(length - t, (dash - phase) if phase < dash else (period - phase))
            if phase < dash:
                dashes.append((a + (b - a) * (t / length), a + (b - a) * ((t + step) / length)))
            t += step
        travelled += length
    return dashes


def draw_layout(layout: Layout, navigable=None, scale: float = 40.0) -> Canvas:
    """Rooms (tinted, labelled), navigable area (hatched green), walls and furniture (dark: the
    parts that block the agent, so a rug or a picture above its head is not drawn)."""
    canvas = Canvas(layout.bounds(), scale, layout.id)
    for room in layout.rooms:
        canvas.fill(Polygon(room.polygon).intersection(layout.floor()), ROOM_TINTS.get(room.type, (230,) * 3))
    if navigable is not None:
        overlay = canvas.image.copy()
        canvas.fill(navigable, (170, 225, 170))
        canvas.image = cv2.addWeighted(canvas.image, 0.55, overlay, 0.45, 0)
    canvas.fill(layout.outer_shell(), (70, 70, 70))
    for wall in layout.wall_footprints():
        canvas.fill(wall, (70, 70, 70))
    for piece in layout.furniture:
        shade = tuple(int(255 * c * 0.8) for c in piece.color[::-1])
        canvas.fill(piece.band_footprint(), shade, outline=(30, 30, 30))
    for room in layout.rooms:
        c = Polygon(room.polygon).intersection(layout.floor()).representative_point()
        canvas.text((c.x, c.y), room.type.replace("_", " "), (90, 90, 90), 0.35, center=True)
    return canvas


def draw_episode(canvas: Canvas, episode: Episode, legs: list[np.ndarray]) -> None:
    """Start (arrow), goals numbered in visiting order, distractors as plain discs, and the
    shortest path of each leg dashed (``world.episode_generator.episode_leg_paths``)."""
    for d in episode.distractors:
        colour = d.category.removeprefix("cylinder_")
        canvas.disc(d.position[:2], d.radius, GOAL_BGR[colour], outline=(150, 150, 150))
    for path in legs:
        canvas.dashed(path, LEG_BGR, 2 if canvas.scale >= 25 else 1)
    for i, g in enumerate(episode.goals, 1):
        colour = g.category.removeprefix("cylinder_")
        canvas.disc(g.position[:2], max(g.radius, 0.22), GOAL_BGR[colour], outline=(0, 0, 0))
        dark = colour in ("white", "yellow", "cyan")
        canvas.text(g.position[:2], str(i), (0, 0, 0) if dark else (255, 255, 255), 0.45, center=True)
    canvas.disc(episode.start_position[:2], 0.12, (0, 140, 255), outline=(0, 0, 0))
    canvas.arrow(episode.start_position[:2], episode.start_yaw, 0.6, (0, 100, 230))


def legend(canvas: Canvas, lines: list[str]) -> None:
    for i, line in enumerate(lines):
        cv2.putText(canvas.image, line, (8, 16 + 16 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (20, 20, 20), 1, cv2.LINE_AA)

