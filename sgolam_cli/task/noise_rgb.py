"""Gaussian RGB noise, as habitat-sim's ``GaussianNoiseModel`` defines it
(facebookresearch/habitat-sim, habitat_sim/sensors/noise_models/gaussian_noise_model.py): each
channel of each pixel, scaled to [0, 1], gets ``(N(0, 1) * sigma + mean) * intensity``, is
clipped to [0, 1] and scaled back to 0..255, the fraction dropped. The Habitat 2020 PointNav
challenge ran it with intensity 0.1 (facebookresearch/habitat-challenge,
configs/challenge_pointnav2020.local.rgbd.yaml); sigma 1 and mean 0 are the model's defaults.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class GaussianRGBNoise:
    intensity: float
    mean: float = 0.0
    sigma: float = 1.0

    def apply(self, rgb: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """A noisy copy of an (H, W, 3) uint8 image."""
        noise = rng.standard_normal(rgb.shape, dtype=np.float32)
        noise = (noise * np.float32(self.sigma) + np.float32(self.mean)) * np.float32(self.intensity)
        noisy = np.clip(rgb.astype(np.float32) / np.float32(255.0) + noise, 0.0, 1.0)
        return (noisy * np.float32(255.0)).astype(np.uint8)
