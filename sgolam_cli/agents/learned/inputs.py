"""What the learned agents make of an observation before their network sees it: the image
shrunk to the network's size, the goal as the row of its goal embedding, and for ProjNeuralMap
where each image feature lands on the top-down map and which map cells the agent's egocentric
crop reads. Training and the agent both call these, so the network learns on exactly the inputs
it gets at evaluation."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from sgolam_cli.agents.base import category_id


def goal_input(observations: Mapping[str, Any]) -> int:
    """The network's goal input: our category id (the embedding's rows are in our colour order,
    as the shipped weights were trained) of the current goal, which the observations give in
    MultiON's ids (``multiobjectgoal``)."""
    return category_id(int(observations["multiobjectgoal"]))


def image_input(rgb: np.ndarray, depth: np.ndarray, size: int, max_depth: float) -> np.ndarray:
    """RGB-D as the network's input, (4, size, size) float32: the frame averaged down to size
    (area interpolation; a 256 px frame becomes 4 x 4 pixel means at 64), RGB in [0, 1], depth
    divided by max_depth (a hole stays 0, as MultiON's depth sensor normalises it)."""
    stack = np.concatenate([rgb.astype(np.float32) * (1 / 255), (depth.astype(np.float32) / max_depth)[..., None]], 2)
    if stack.shape[:2] != (size, size):
        stack = cv2.resize(stack, (size, size), interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(stack.transpose(2, 0, 1))


@dataclass(frozen=True)
class MapGeometry:
    """ProjNeuralMap's top-down map: map_cells x map_cells cells of cell_m metres in the start
    frame, centred on the start, and an egocentric crop of crop_cells x crop_cells around the
    agent, its heading up. feature_rows/feature_cols: the image features' grid, each at the pixel
    feature_pixel(i) of the network's image (the centre of its receptive field)."""

    cell_m: float
    map_cells: int
    crop_cells: int
    image_size: int
    feature_size: int
    feature_stride: float
    feature_offset: float
    hfov_deg: float
    camera_height: float
    max_height: float  # [m] above the floor: points higher (ceilings) are not written
    max_depth: float  # [m] the depth clip: a reading there has no return

    @property
    def dump(self) -> int:
        """The flat index that writes nothing: one past the map, a row kept at zero."""
        return self.map_cells * self.map_cells

    def feature_pixel(self, i: np.ndarray) -> np.ndarray:
        return self.feature_offset + self.feature_stride * i

    def _flat(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Flat map indices of start-frame points (x forward, y left) [m]; dump outside the map."""
        half = self.map_cells // 2
        ix = np.floor(x / self.cell_m).astype(np.int64) + half
        iy = np.floor(y / self.cell_m).astype(np.int64) + half
        inside = (ix >= 0) & (ix < self.map_cells) & (iy >= 0) & (iy < self.map_cells)
        return np.where(inside, ix * self.map_cells + iy, self.dump)

    def write_cells(self, depth_input: np.ndarray, gps: np.ndarray, compass: float) -> np.ndarray:
        """The map cell each image feature is written to, (feature_size**2,) flat indices (dump
        where the depth has no return, a hole or a point above max_height), from the network's
        depth input (depth / max_depth, image_size square) and the pose reading."""
        n = self.feature_size
        pixels = np.clip(np.round(self.feature_pixel(np.arange(n))).astype(int), 0, self.image_size - 1)
        z = depth_input[np.ix_(pixels, pixels)] * self.max_depth  # (rows, cols) forward distance [m]
        focal = (self.image_size / 2) / math.tan(math.radians(self.hfov_deg) / 2)
        centres = self.feature_pixel(np.arange(n)) + 0.5 - self.image_size / 2
        right = centres[None, :] / focal * z
        height = self.camera_height - centres[:, None] / focal * z
        valid = (z > 0) & (z < self.max_depth * 0.999) & (height < self.max_height)
        forward, left = z, -right
        c, s = math.cos(compass), math.sin(compass)
        x = gps[0] + c * forward - s * left
        y = gps[1] + s * forward + c * left
        return np.where(valid, self._flat(x, y), self.dump).reshape(-1)

    def crop_cells_of(self, gps: np.ndarray, compass: float) -> np.ndarray:
        """The map cells of the egocentric crop, (crop_cells**2,) flat indices in row order
        (row 0 farthest ahead, column 0 farthest left); dump + 1 (always zero) outside the map."""
        r = self.crop_cells
        offsets = (r / 2 - np.arange(r) - 0.5) * self.cell_m
        forward, left = offsets[:, None], offsets[None, :]
        c, s = math.cos(compass), math.sin(compass)
        x = gps[0] + c * forward - s * left
        y = gps[1] + s * forward + c * left
        flat = self._flat(x, y)
        return np.where(flat == self.dump, self.dump + 1, flat).reshape(-1)
