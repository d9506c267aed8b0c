"""Which goal colours each step's frame shows near the agent: the targets of the training's
auxiliary colour head (train.py --colour-weight).

The learned agents' wrong FOUNDs were mostly at another goal's cylinder: the networks had learnt
"a cylinder is near", not which colour, from FOUND labels alone (one in some 60 steps). These
targets ask the image features, at every step, which of the eight colours stand in view within
each reach, so that the recurrent core finds the colour in them and has only to match it
against the goal. The head is trained and thrown away: the agent's network is unchanged.
Auxiliary tasks on the feature CNN are how the challenge's AuxTaskMap was trained (the SGoLAM
paper, section 4: goal location, visibility and distance estimation, on ProjNeuralMap's
network); NoMap and ProjNeuralMap were trained without them.

A cylinder counts as shown when its centre is ahead within the horizontal field of view and
the frame's depth along its column reaches it (a wall in front hides it). Only training reads
the cylinders' sites; the trained agent sees what any agent sees."""

from __future__ import annotations

import math

import numpy as np

from sgolam_cli.categories import CATEGORIES, CYLINDER_RADIUS
from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.task.spec import MULTION_RULES

# [m] FOUND's success distance, and a reach from which the approach starts
REACHES = (MULTION_RULES.success_distance, 4.0)
DEPTH_SLACK = 0.25  # [m] beyond the cylinder's front: the depth's own 4 x 4 pixel averaging


def colour_targets(poses: np.ndarray, cylinders: np.ndarray, depth: np.ndarray,
                   reaches: tuple[float, ...] = REACHES, camera: CameraSpec = MULTION_CAMERA) -> np.ndarray:
    """(T, len(reaches) * 8) float32: 1 where a cylinder of colour c is shown within reaches[r]
    at step t (column r * 8 + c).

    poses: (T, 3) gps forward, gps left, compass; cylinders: (n, 3) cylinder_sites(), colour
    first; depth: (T, S, S) the network's depth input (depth / max_depth)."""
    size = depth.shape[-1]
    dx = cylinders[None, :, 1] - poses[:, None, 0]
    dy = cylinders[None, :, 2] - poses[:, None, 1]
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    forward, left = c * dx + s * dy, -s * dx + c * dy  # (T, n) in the agent's frame
    half = math.radians(camera.hfov_deg) / 2
    ahead = (forward > 0) & (np.abs(np.arctan2(left, forward)) <= half)
    focal = (size / 2) / math.tan(half)
    column = np.clip(np.floor(size / 2 - np.divide(left, forward, out=np.zeros_like(left), where=forward > 0)
                              * focal), 0, size - 1).astype(int)
    below_horizon = depth[:, size // 2:, :].max(axis=1) * camera.max_depth  # (T, S): the farthest floor-level return
    reached = np.take_along_axis(below_horizon, column, axis=1) >= forward - CYLINDER_RADIUS - DEPTH_SLACK
    shown = ahead & reached
    distance = np.hypot(forward, left)
    colours = cylinders[:, 0].astype(int)
    targets = np.zeros((len(poses), len(reaches), len(CATEGORIES)), np.float32)
    for r, reach in enumerate(reaches):
        for k, colour in enumerate(colours):
            targets[:, r, colour] = np.maximum(targets[:, r, colour], shown[:, k] & (distance[:, k] <= reach))
    return targets.reshape(len(poses), -1)
