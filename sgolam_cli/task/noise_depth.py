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

Each noise draw is scaled by the multiplier; the normals come from noise_normal.py. Left out:
Habitat's per-pixel depth *distortion* table (``redwood-depth-dist-model.npy``, a measured data
file we do not have); without it the model is the undistorted sensor. Depth 0 (a hole) stays 0;
the result is clipped to the camera's max_depth.

How it is computed (the numbers of the formulas above to the last bit, in fewer passes; the
tests check it): the disparity in 1/8 units, 8 x 35.130 / d (x 8 is exact in float32), is
computed once per 2:1 block, a no-return reading made a hole first and a hole's disparity
infinite, so that both end as depth 0 without a mask; the block image is up-sampled. A one-pixel
move changes the block a pixel reads only towards one side (an even row's upwards, an odd row's
downwards; the same for columns), with probability P(0.25 m N <= -0.5) = Phi(-2 / m), 2.3 % at
multiplier 1 (to 2^-16). Those pixels are drawn directly, per axis: a binomial count, then that
many distinct pixels, uniformly, the law of one independent draw per pixel at a few percent of
its cost; only they are read again, from the neighbouring block. A move of two pixels
(N >= 6 / m) is not drawn.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.special import ndtr

from sgolam_cli.task.noise_normal import QUANTILES, look_up, normal_quantiles, quantile_indices

FOCAL_BASELINE = 35.130  # disparity units x m: disparity = FOCAL_BASELINE / depth
DISPARITY_SIGMA = 0.027778  # (1/36) disparity units
SUBPIXEL = 8.0  # disparity is quantised to 1/8
JITTER_SIGMA = 0.25  # [px]
NO_RETURN = 10.0  # [m] the sensor returns nothing at or beyond it
BELOW_NO_RETURN = float(np.nextafter(np.float32(NO_RETURN), np.float32(0)))  # float32 d >= 10 is d > this


@dataclass(frozen=True)
class RedwoodDepthNoise:
    multiplier: float = 1.0

    @functools.cached_property
    def jitter_odds(self) -> int:
        """Of 2^16, the odds that a pixel moves one row (or column) a given way: |0.25 m N| >= 0.5
        rounds to one pixel, P(N >= 2 / m) each side; two pixels (N >= 6 / m) are not drawn."""
        return round(QUANTILES * float(ndtr(-0.5 / (JITTER_SIGMA * self.multiplier))))

    @functools.cached_property
    def disparity_noise(self) -> np.ndarray:
        """float32 disparity noise per normal quantile, in 1/8 disparity units."""
        return (normal_quantiles() * (DISPARITY_SIGMA * self.multiplier)).astype(np.float32) * np.float32(SUBPIXEL)

    def crossings(self, rng: np.random.Generator, count: int) -> np.ndarray:
        """Flat indices of the pixels, of ``count``, whose jitter along one axis crosses their
        block's edge: each independently with probability jitter_odds / 2^16, drawn as a
        binomial count of them and then that many distinct pixels, uniformly (the same law)."""
        moved = rng.binomial(count, self.jitter_odds / QUANTILES)
        return rng.choice(count, moved, replace=False, shuffle=False)

    def apply(self, depth: np.ndarray, max_depth: float, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of an (H, W) float32 depth image [m]."""
        h, w = depth.shape
        noise = look_up(self.disparity_noise, quantile_indices(rng, (h, w)))
        moved_rows, moved_columns = self.crossings(rng, h * w), self.crossings(rng, h * w)
        # a no-return reading (>= 10 m) becomes a hole, and a hole's disparity is infinite
        blocks = cv2.threshold(np.ascontiguousarray(depth[::2, ::2]), BELOW_NO_RETURN, 0.0, cv2.THRESH_TOZERO_INV)[1]
        with np.errstate(divide="ignore"):
            units = np.divide(np.float32(FOCAL_BASELINE * SUBPIXEL), blocks)
        disparity = np.ascontiguousarray(cv2.resize(units, (2 * units.shape[1], 2 * units.shape[0]),
                                                    interpolation=cv2.INTER_NEAREST)[:h, :w])
        row_steps, column_steps = crossing_steps(h), crossing_steps(w)
        r, c = np.divmod(moved_rows, w)
        disparity.ravel()[moved_rows] = units[(r >> 1) + row_steps[r], c >> 1]
        crossed_row = np.zeros(h * w, bool)
        crossed_row[moved_rows] = True
        r, c = np.divmod(moved_columns, w)  # these read the diagonal block where their row crossed too
        disparity.ravel()[moved_columns] = units[(r >> 1) + row_steps[r] * crossed_row[moved_columns],
                                                 (c >> 1) + column_steps[c]]
        disparity += noise
        np.rint(disparity, out=disparity)
        noisy = np.divide(np.float32(FOCAL_BASELINE * SUBPIXEL), disparity, out=disparity)  # disparity >= 28 below 10 m
        return np.clip(noisy, 0.0, max_depth, out=noisy)


@functools.cache
def crossing_steps(n: int) -> np.ndarray:
    """Per row (or column) of n: how far, in blocks, the 2:1 block it reads moves when its jitter
    crosses the block's edge: an even one's upwards (-1), an odd one's downwards (+1), 0 where
    the image ends (read-only)."""
    i = np.arange(n)
    steps = (np.clip(i + np.where(i % 2 == 1, 1, -1), 0, n - 1) >> 1) - (i >> 1)
    steps.flags.writeable = False
    return steps
