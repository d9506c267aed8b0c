"""Redwood-style depth noise, written from the published description of the Redwood/CLAMS
structured-light model (Choi, Zhou, Koltun, "Robust Reconstruction of Indoor Scenes", CVPR 2015;
http://redwood-data.org/indoor/ ; Teichman et al., CLAMS) with the constants habitat-sim's
``RedwoodDepthNoiseModel`` uses (facebookresearch/habitat-sim,
habitat_sim/sensors/noise_models/redwood_depth_noise_model.py):

- pixel jitter: each pixel reads the depth at its position moved by N(0, 0.25 px) in x and y,
  rounded to a pixel, on the image down-sampled 2:1 (even rows and columns);
- a reading at or beyond 10 m returns nothing (0);
- disparity quantisation: depth d becomes 35.130 * 8 / round((35.130 / d + N(0, 1/36)) * 8),
  i.e. disparity (35.130 / d, focal length times baseline over depth) gets Gaussian noise and is
  quantised to 1/8 of a disparity unit; a non-positive disparity returns 0.

Each noise draw is scaled by the multiplier. Left out: Habitat's per-pixel depth *distortion*
table (``redwood-depth-dist-model.npy``, a measured data file we do not have); without it the
model is the undistorted sensor. Depth 0 (a hole) stays 0; the result is clipped to the
camera's max_depth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FOCAL_BASELINE = 35.130  # disparity units x m: disparity = FOCAL_BASELINE / depth
DISPARITY_SIGMA = 0.027778  # (1/36) disparity units
SUBPIXEL = 8.0  # disparity is quantised to 1/8
JITTER_SIGMA = 0.25  # [px]
NO_RETURN = 10.0  # [m] the sensor returns nothing at or beyond it


@dataclass(frozen=True)
class RedwoodDepthNoise:
    multiplier: float = 1.0

    def apply(self, depth: np.ndarray, max_depth: float, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of an (H, W) float32 depth image [m]."""
        h, w = depth.shape
        n = rng.standard_normal((3, h, w), dtype=np.float32)
        m = np.float32(self.multiplier)
        rows = np.arange(h, dtype=np.float32)[:, None]
        cols = np.arange(w, dtype=np.float32)[None, :]
        y = (np.clip(rows + n[0] * (JITTER_SIGMA * m), 0, h - 1) + 0.5).astype(np.intp)
        x = (np.clip(cols + n[1] * (JITTER_SIGMA * m), 0, w - 1) + 0.5).astype(np.intp)
        d = depth[y - y % 2, x - x % 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            disparity = np.round((FOCAL_BASELINE / d + n[2] * (DISPARITY_SIGMA * m)) * SUBPIXEL)
            noisy = np.where(disparity > 1e-5, FOCAL_BASELINE * SUBPIXEL / disparity, 0.0)
        noisy[(d >= NO_RETURN) | (d <= 0)] = 0.0
        return np.clip(noisy, 0.0, max_depth).astype(np.float32)
