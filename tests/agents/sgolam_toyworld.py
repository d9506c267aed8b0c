"""A toy 2D house for testing the SGoLAM agent without the simulator (tests only).

The house is a height grid (metres; 0 = floor) with a colour per cell: walls reach the ceiling,
cylinders are 1 m tall discs of an exact category colour. A level pinhole camera is ray cast per
image column along the ground (2 cm samples); a pixel hits the first sample whose obstacle top is
above the ray there, else the floor or the ceiling. Motion is kinematic: MOVE_FORWARD stops at the
last position where the agent's disc touches no obstacle cell.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sgolam_cli.agents.base import CATEGORY_RGB, FOUND, MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, TaskInfo
from sgolam_cli.categories import multion_id

CEILING = 2.5
WALL_RGB = (196, 186, 170)
FLOOR_RGB = (112, 92, 74)
CEILING_RGB = (236, 234, 228)
_SAMPLE = 0.02


@dataclass
class ToyWorld:
    """A grid house: heights (rows = y, cols = x) with cell size [m] and per-cell colours."""

    heights: np.ndarray
    colours: np.ndarray
    cell: float
    goals: list[tuple[int, float, float]] = field(default_factory=list)  # (category, x, y)

    @classmethod
    def room(cls, width: float, depth: float, cell: float = 0.02) -> ToyWorld:
        """Returns an empty room [m] with 10 cm outer walls."""
        rows, cols = int(round(depth / cell)), int(round(width / cell))
        heights = np.zeros((rows, cols))
        colours = np.zeros((rows, cols, 3), np.uint8)
        world = cls(heights, colours, cell)
        world.wall(0, 0, width, 0.1)
        world.wall(0, depth - 0.1, width, depth)
        world.wall(0, 0, 0.1, depth)
        world.wall(width - 0.1, 0, width, depth)
        return world

    def _cells(self, x0: float, y0: float, x1: float, y1: float) -> tuple[slice, slice]:
        return (slice(int(round(y0 / self.cell)), int(round(y1 / self.cell))),
                slice(int(round(x0 / self.cell)), int(round(x1 / self.cell))))

    def wall(self, x0: float, y0: float, x1: float, y1: float, height: float = CEILING) -> None:
        """Fills a box [m] with an obstacle of a height [m]."""
        rows, cols = self._cells(x0, y0, x1, y1)
        self.heights[rows, cols] = height
        self.colours[rows, cols] = WALL_RGB

    def opening(self, x0: float, y0: float, x1: float, y1: float) -> None:
        """Clears a box [m] (a door)."""
        rows, cols = self._cells(x0, y0, x1, y1)
        self.heights[rows, cols] = 0.0

    def cylinder(self, category: int, x: float, y: float, radius: float = 0.15, height: float = 1.0) -> None:
        """Places a goal cylinder of a category's exact colour at (x, y) [m]."""
        ys, xs = np.mgrid[:self.heights.shape[0], :self.heights.shape[1]]
        disc = np.hypot((xs + 0.5) * self.cell - x, (ys + 0.5) * self.cell - y) <= radius
        self.heights[disc] = height
        self.colours[disc] = CATEGORY_RGB[category]
        self.goals.append((category, x, y))

    def lookup(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns (height, flat cell index) at points [m]; outside the grid is a wall."""
        rows, cols = np.floor(y / self.cell).astype(int), np.floor(x / self.cell).astype(int)
        inside = (rows >= 0) & (rows < self.heights.shape[0]) & (cols >= 0) & (cols < self.heights.shape[1])
        flat = np.where(inside, rows * self.heights.shape[1] + cols, 0)
        return np.where(inside, self.heights.ravel()[flat], CEILING), flat

    def render(self, x: float, y: float, yaw: float, task: TaskInfo) -> tuple[np.ndarray, np.ndarray]:
        """Returns (rgb uint8, depth float32 z-depth clipped to max_depth) seen from a pose."""
        height, width = task.image_size
        focal = (width / 2) / math.tan(math.radians(task.hfov_deg) / 2)
        right = (np.arange(width) + 0.5 - width / 2) / focal
        up = (height / 2 - (np.arange(height) + 0.5)) / focal
        stretch = np.sqrt(1 + right ** 2)  # ground metres per metre of z
        z = np.arange(1, int(task.max_depth * stretch.max() / _SAMPLE) + 2) * _SAMPLE  # (S,) z samples
        bearing = yaw + np.arctan2(-right, 1.0)  # (W,)
        ground = z[None, :] * stretch[:, None]
        heights, flat = self.lookup(x + ground * np.cos(bearing)[:, None], y + ground * np.sin(bearing)[:, None])
        depth = np.full((height, width), np.inf)
        hit_cell = np.full((height, width), -1)
        ray = task.camera_height + up[:, None] * z[None, :]  # (H, S) ray heights
        for column in range(width):
            top = heights[column]
            hits = (ray <= top[None, :]) & (ray >= 0) & (top[None, :] > 0)
            first = hits.argmax(axis=1)
            any_hit = hits[np.arange(height), first]
            depth[any_hit, column] = z[first[any_hit]]
            hit_cell[any_hit, column] = flat[column, first[any_hit]]
        with np.errstate(divide="ignore"):
            floor_z = np.where(up < 0, task.camera_height / -up, np.inf)[:, None]
            ceiling_z = np.where(up > 0, (CEILING - task.camera_height) / up, np.inf)[:, None]
        surface_z = np.minimum(floor_z, ceiling_z) * np.ones((1, width))
        on_surface = surface_z < depth
        depth = np.where(on_surface, surface_z, depth)
        rgb = self.colours.reshape(-1, 3)[np.maximum(hit_cell, 0)]
        surface_rgb = np.where((up < 0)[:, None, None], np.array(FLOOR_RGB), np.array(CEILING_RGB))
        rgb = np.where(on_surface[..., None], surface_rgb, rgb).astype(np.uint8)
        return rgb, np.minimum(depth, task.max_depth).astype(np.float32)

    def free_at(self, x: float, y: float, radius: float) -> bool:
        """Returns whether a disc of radius [m] at (x, y) touches no obstacle cell."""
        reach = int(math.ceil(radius / self.cell)) + 1
        row, col = int(y / self.cell), int(x / self.cell)
        rows = np.arange(row - reach, row + reach + 1)
        cols = np.arange(col - reach, col + reach + 1)
        cy, cx = (rows + 0.5) * self.cell, (cols + 0.5) * self.cell
        # Distance from the centre to each cell's square, not to its centre.
        dy = np.maximum(np.abs(cy - y) - self.cell / 2, 0)[:, None]
        dx = np.maximum(np.abs(cx - x) - self.cell / 2, 0)[None, :]
        touching = np.hypot(dy, dx) < radius
        heights, _ = self.lookup(cx[None, :] * np.ones((len(rows), 1)), cy[:, None] * np.ones((1, len(cols))))
        return not bool((touching & (heights > 0)).any())


@dataclass
class ToyEpisode:
    """Runs an agent in a ToyWorld with MultiON rules (FOUND within success_distance, Euclidean)."""

    world: ToyWorld
    task: TaskInfo
    start: tuple[float, float, float]  # x, y, yaw [m, rad]
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0)
    found: int = 0
    collided: bool = False
    wrong_found: bool = False
    steps: int = 0
    path_length: float = 0.0
    found_at: list[tuple[int, float]] = field(default_factory=list)  # (step, distance to goal)

    def __post_init__(self) -> None:
        self.pose = self.start

    @property
    def done(self) -> bool:
        return self.wrong_found or self.found == len(self.task.goals) or self.steps >= self.task.max_steps

    def goal_position(self) -> tuple[float, float]:
        category = self.task.goals[self.found]
        return next((x, y) for c, x, y in self.world.goals if c == category)

    def observe(self) -> dict:
        x, y, yaw = self.pose
        x0, y0, yaw0 = self.start
        rgb, depth = self.world.render(x, y, yaw, self.task)
        dx, dy = x - x0, y - y0
        gps = np.array([math.cos(yaw0) * dx + math.sin(yaw0) * dy, -math.sin(yaw0) * dx + math.cos(yaw0) * dy],
                       np.float32)
        compass = math.pi - (math.pi - (yaw - yaw0)) % (2 * math.pi)
        return {"rgb": rgb, "depth": depth, "gps": gps, "compass": compass,
                "multiobjectgoal": multion_id(self.task.goals[min(self.found, len(self.task.goals) - 1)]),
                "collided": self.collided}

    def step(self, action: int) -> None:
        x, y, yaw = self.pose
        self.collided = False
        if action == FOUND:
            gx, gy = self.goal_position()
            distance = math.hypot(gx - x, gy - y)
            self.found_at.append((self.steps, distance))
            if distance <= self.task.success_distance:
                self.found += 1
            else:
                self.wrong_found = True
        elif action == MOVE_FORWARD:
            moved = 0.0
            for _ in range(int(round(self.task.forward_step / 0.01))):
                nx, ny = x + 0.01 * math.cos(yaw), y + 0.01 * math.sin(yaw)
                if not self.world.free_at(nx, ny, self.task.agent_radius):
                    self.collided = True
                    break
                x, y, moved = nx, ny, moved + 0.01
            self.path_length += moved
        elif action in (TURN_LEFT, TURN_RIGHT):
            turn = math.radians(self.task.turn_angle_deg) * (1 if action == TURN_LEFT else -1)
            yaw = math.pi - (math.pi - (yaw + turn)) % (2 * math.pi)
        else:
            raise ValueError(f"unknown action {action}")
        self.pose = (x, y, yaw)
        self.steps += 1

    def run(self, agent) -> ToyEpisode:
        agent.reset(self.task)
        while not self.done:
            self.step(agent.act(self.observe()))
        return self
