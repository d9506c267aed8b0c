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

Each noise draw is scaled by the multiplier; the normals come from noise_normal.py, and the
jitter, which moves a pixel only when |0.25 N| rounds to a pixel, is drawn as that event
directly. Left out: Habitat's per-pixel depth *distortion*
table (``redwood-depth-dist-model.npy``, a measured data file we do not have); without it the
model is the undistorted sensor. Depth 0 (a hole) stays 0; the result is clipped to the
camera's max_depth.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr

from sgolam_cli.task.noise_normal import QUANTILES, normal_quantiles, quantile_indices

FOCAL_BASELINE = 35.130  # disparity units x m: disparity = FOCAL_BASELINE / depth
DISPARITY_SIGMA = 0.027778  # (1/36) disparity units
SUBPIXEL = 8.0  # disparity is quantised to 1/8
JITTER_SIGMA = 0.25  # [px]
NO_RETURN = 10.0  # [m] the sensor returns nothing at or beyond it


@dataclass(frozen=True)
class RedwoodDepthNoise:
    multiplier: float = 1.0

    @functools.cached_property
    def jitter_odds(self) -> int:
        """Of 2^16, how many draws move a pixel one row (or column) either way: |0.25 m N| >= 0.5
        rounds to one pixel, P(N >= 2 / m) each side; two pixels (N >= 6 / m) are not drawn."""
        return round(QUANTILES * float(ndtr(-0.5 / (JITTER_SIGMA * self.multiplier))))

    @functools.cached_property
    def disparity_noise(self) -> np.ndarray:
        """float32 disparity noise per normal quantile."""
        return (normal_quantiles() * (DISPARITY_SIGMA * self.multiplier)).astype(np.float32)

    def apply(self, depth: np.ndarray, max_depth: float, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of an (H, W) float32 depth image [m]."""
        h, w = depth.shape
        draws = quantile_indices(rng, (3, h, w))
        odds = self.jitter_odds
        shift = (draws[:2] >= QUANTILES - odds).astype(np.int32) - (draws[:2] < odds)
        y = np.clip(np.arange(h, dtype=np.int32)[:, None] + shift[0], 0, h - 1) & ~1  # down-sampled 2:1
        x = np.clip(np.arange(w, dtype=np.int32)[None, :] + shift[1], 0, w - 1) & ~1
        d = np.take(depth, y * w + x, mode="wrap")  # in range: mode="wrap" only skips the bounds checks
        noise = np.take(self.disparity_noise, draws[2], mode="wrap")
        with np.errstate(divide="ignore", invalid="ignore"):
            disparity = np.round((np.float32(FOCAL_BASELINE) / d + noise) * np.float32(SUBPIXEL))
            noisy = np.float32(FOCAL_BASELINE * SUBPIXEL) / disparity
        noisy[(disparity <= 1e-5) | (d >= NO_RETURN) | (d <= 0)] = 0.0
        return np.clip(noisy, 0.0, max_depth, out=noisy)
