"""The level pinhole camera and the agent's pose: pixels -> agent frame -> start frame.

SGoLAM (Kim et al. 2021, Mapping) back-projects depth with the camera intrinsics and registers it
with the noiseless GPS and compass. Conventions (agents/base.py):
    image: row 0 at the top, column 0 at the left; depth is z-depth along the optical axis [m];
    agent frame: forward, left, up [m], the camera at (0, 0, camera_height) looking along forward;
    start frame: x forward and y left of the start pose, yaw counter-clockwise from x [rad].
Intrinsics come from the horizontal FOV: fx = fy = (W/2) / tan(HFOV/2), cx = W/2, cy = H/2, and a
pixel (row v, column u) is sampled at its centre (u + 0.5, v + 0.5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sgolam_cli.agents.base import TaskInfo


@dataclass(frozen=True)
class PinholeCamera:
    """A level camera at a fixed height.

    Args:
        width, height: image size [px].
        focal: fx = fy [px].
        camera_height: optical centre above the floor [m].
        max_depth: depth clip; a reading at it means no return [m].
    """

    width: int
    height: int
    focal: float
    camera_height: float
    max_depth: float

    @classmethod
    def from_task(cls, task: TaskInfo) -> PinholeCamera:
        """Returns the camera described by a TaskInfo."""
        height, width = task.image_size
        focal = (width / 2) / math.tan(math.radians(task.hfov_deg) / 2)
        return cls(width, height, focal, task.camera_height, task.max_depth)

    @property
    def right_per_depth(self) -> np.ndarray:
        """(W,) rightward offset per metre of depth of each column's pixel centres."""
        return (np.arange(self.width) + 0.5 - self.width / 2) / self.focal

    @property
    def up_per_depth(self) -> np.ndarray:
        """(H,) upward offset per metre of depth of each row's pixel centres."""
        return (self.height / 2 - (np.arange(self.height) + 0.5)) / self.focal

    def valid(self, depth: np.ndarray) -> np.ndarray:
        """Returns where the depth is a real return (not 0, not at the clip)."""
        return (depth > 0) & (depth < self.max_depth)


@dataclass(frozen=True)
class Pose:
    """The agent in the start frame: x, y [m] and yaw [rad, counter-clockwise]."""

    x: float
    y: float
    yaw: float

    @classmethod
    def from_observation(cls, observations: dict[str, Any]) -> Pose:
        """Returns the pose from the gps (forward, left) and compass readings."""
        gps = observations["gps"]
        return cls(float(gps[0]), float(gps[1]), float(np.asarray(observations["compass"]).reshape(-1)[0]))

    def to_start_frame(self, forward: np.ndarray, left: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Returns start-frame (x, y) [m] of agent-frame points (forward, left) [m]."""
        cos, sin = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + cos * forward - sin * left, self.y + sin * forward + cos * left

    def distance_to(self, x: float, y: float) -> float:
        """Returns the Euclidean distance from the agent to (x, y) [m]."""
        return math.hypot(x - self.x, y - self.y)

    def bearing_error(self, x: float, y: float) -> float:
        """Returns the heading change that faces (x, y), wrapped to (-pi, pi] [rad, CCW]."""
        error = math.atan2(y - self.y, x - self.x) - self.yaw
        return math.pi - (math.pi - error) % (2 * math.pi)
