"""Gaussian RGB noise, as habitat-sim's ``GaussianNoiseModel`` defines it
(facebookresearch/habitat-sim, habitat_sim/sensors/noise_models/gaussian_noise_model.py): each
channel of each pixel, scaled to [0, 1], gets ``(N(0, 1) * sigma + mean) * intensity``, is
clipped to [0, 1] and scaled back to 0..255, the fraction dropped. The Habitat 2020 PointNav
challenge ran it with intensity 0.1 (facebookresearch/habitat-challenge,
configs/challenge_pointnav2020.local.rgbd.yaml); sigma 1 and mean 0 are the model's defaults.

For an integer value v, floor(clip(v + 255 x)) = clip(v + floor(255 x)), so the noise is one
table of integer offsets floor(255 x) over the normal quantiles (noise_normal.py): the offsets are
looked up, the image added to them in place and the sum clipped in place, then narrowed to uint8
(one int16 array, no other temporaries).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from sgolam_cli.task.noise_normal import look_up, normal_quantiles, quantile_indices


@dataclass(frozen=True)
class GaussianRGBNoise:
    intensity: float
    mean: float = 0.0
    sigma: float = 1.0

    @functools.cached_property
    def offsets(self) -> np.ndarray:
        """int16 offset of a 0..255 value per normal quantile."""
        x = (normal_quantiles() * self.sigma + self.mean) * self.intensity
        return np.floor(255.0 * x).astype(np.int16)

    def apply(self, rgb: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of an (H, W, 3) uint8 image."""
        noisy = look_up(self.offsets, quantile_indices(rng, rgb.shape))
        noisy += rgb
        return np.clip(noisy, 0, 255, out=noisy).astype(np.uint8)
