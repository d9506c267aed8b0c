"""Which goal cylinders show at least one pixel in the frame the agent was just given.

Pixel-exact and cheap. The segmentation rendering (``SceneRenderer.render_segmentation``) is
the exact answer, but it costs a second render pass, so it runs only when the frame's own depth
buffer leaves a cylinder possible:

1. The pixels whose centre ray meets the cylinder, inflated by ``MARGIN``, and its front depth
   there are computed in closed form (ray against a vertical cylinder). The renderer draws the
   cylinder as a prism inscribed in it and samples each pixel at its centre, so every pixel
   where it is drawn is among these, at a depth no nearer than the inflated front.
2. Where the frame's depth is nearer than that front everywhere, something else is drawn in
   front of it at each such pixel: it is hidden, for certain. Otherwise one segmentation pass
   of the same pose decides, for every cylinder still in question at once.

Nothing of the agent's frame changes: the depth is read from the buffer ``render()`` left, and a
segmentation pass writes only the renderer's scratch image, which ``render()`` copies out of.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sgolam_cli.categories import CYLINDER_HEIGHT
from sgolam_cli.sim.renderer import SceneRenderer

MARGIN = 0.01  # [m] the cylinder grown by this for the closed-form test, so that it covers the drawn prism
DEPTH_SLACK = 1e-3  # [m] a frame depth this much nearer than the inflated front still counts as possible


@dataclass(frozen=True)
class Cylinder:
    """A goal cylinder as drawn: category id (which geom), centre on the floor [m], radius [m]."""

    category_id: int
    x: float
    y: float
    radius: float
    height: float = CYLINDER_HEIGHT


class GoalVisibility:
    """Tests cylinders against the last frame of one renderer, at the pose it was drawn from."""

    def __init__(self, renderer: SceneRenderer):
        self.renderer = renderer
        cam = renderer.camera
        self.width, self.height, self.camera_z = renderer.width, renderer.height, cam.height_m
        self.focal = (self.height / 2) / math.tan(math.radians(cam.fovy_deg()) / 2)  # [px]
        self.segmentation_passes = 0  # how often step 2 was needed (for the benchmark)

    def visible(self, position: Sequence[float], yaw: float, cylinders: Sequence[Cylinder]) -> list[bool]:
        """For each cylinder, whether a pixel of the last frame (drawn at this pose) shows it."""
        possible = [self._possible(position, yaw, c) for c in cylinders]
        if not any(possible):
            return [False] * len(cylinders)
        self.segmentation_passes += 1
        seen = set(np.unique(self.renderer.render_segmentation(position, yaw)).tolist())
        return [p and self.renderer.cylinder_geoms[c.category_id] in seen for p, c in zip(possible, cylinders)]

    def _possible(self, position: Sequence[float], yaw: float, c: Cylinder) -> bool:
        block = self._pixel_block(position, yaw, c)
        if block is None:
            return False
        rows, cols = block
        front = self._front_depth(position, yaw, c, rows, cols)
        hit = np.isfinite(front)
        if not hit.any():
            return False
        depth = self.renderer.last_z_depth(rows, cols)
        return bool(np.any(depth[hit] >= front[hit] - DEPTH_SLACK))

    def _pixel_block(self, position: Sequence[float], yaw: float, c: Cylinder) -> tuple[slice, slice] | None:
        """The rows and columns that can hold the inflated cylinder, or None when it is out of view."""
        dx, dy = c.x - position[0], c.y - position[1]
        forward = dx * math.cos(yaw) + dy * math.sin(yaw)
        right = dx * math.sin(yaw) - dy * math.cos(yaw)
        radius = c.radius + MARGIN
        near = forward - radius  # the nearest forward depth of any of its points
        half_w, half_h = self.width / 2, self.height / 2
        if near <= 1e-6:  # it reaches the camera's plane: any pixel may show it
            if forward + radius <= 0:
                return None
            return slice(0, self.height), slice(0, self.width)
        far = forward + radius
        # Image x and y (per focal length) of the corners of its (right, up, depth) box bound it.
        xs = [(right + side) / t for side in (-radius, radius) for t in (near, far)]
        ys = [(z - self.camera_z) / t for z in (-MARGIN, c.height + MARGIN) for t in (near, far)]
        c0 = max(0, math.floor(half_w + self.focal * min(xs) - 0.5))
        c1 = min(self.width, math.ceil(half_w + self.focal * max(xs) + 0.5))
        r0 = max(0, math.floor(half_h - self.focal * max(ys) - 0.5))
        r1 = min(self.height, math.ceil(half_h - self.focal * min(ys) + 0.5))
        if c0 >= c1 or r0 >= r1:
            return None
        return slice(r0, r1), slice(c0, c1)

    def _front_depth(self, position: Sequence[float], yaw: float, c: Cylinder, rows: slice, cols: slice) -> np.ndarray:
        """The z-depth at which each pixel's centre ray enters the inflated cylinder (inf: it misses)."""
        u = (np.arange(cols.start, cols.stop) + 0.5 - self.width / 2) / self.focal  # right, per unit depth
        v = (self.height / 2 - np.arange(rows.start, rows.stop) - 0.5) / self.focal  # up, per unit depth
        cos, sin = math.cos(yaw), math.sin(yaw)
        # The ray of column u goes (cos + u sin, sin - u cos) horizontally per unit of depth t.
        rx, ry = cos + u * sin, sin - u * cos
        ox, oy = position[0] - c.x, position[1] - c.y
        radius = c.radius + MARGIN
        a = rx * rx + ry * ry
        b = ox * rx + oy * ry
        disc = b * b - a * (ox * ox + oy * oy - radius * radius)
        with np.errstate(invalid="ignore"):
            t_side = (-b - np.sqrt(disc)) / a  # entry through the side, per column
        t_side = np.where(disc >= 0, t_side, np.inf)[None, :]
        z = self.camera_z + t_side * v[:, None]
        bottom, top = -MARGIN, c.height + MARGIN
        front = np.where((t_side > 0) & (z >= bottom) & (z <= top), t_side, np.inf)
        if self.camera_z > top:  # a camera above the top can see the cap
            with np.errstate(divide="ignore"):
                t_cap = np.where(v < 0, (top - self.camera_z) / v, np.inf)[:, None]
            px, py = ox + t_cap * rx[None, :], oy + t_cap * ry[None, :]
            on_cap = (px * px + py * py <= radius * radius) & np.isfinite(t_cap)
            front = np.where(on_cap, np.minimum(front, t_cap), front)
        return front
