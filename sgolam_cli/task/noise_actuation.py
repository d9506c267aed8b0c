"""LoCoBot actuation noise (PyRobot's measurements as habitat-sim publishes them): the
Proportional controller's tables of facebookresearch/habitat-sim,
habitat_sim/agent/controls/pyrobot_noisy_controls.py (``pyrobot_noise_models["LoCoBot"]
.Proportional``), run by the Habitat 2020 PointNav challenge at multiplier 0.5
(facebookresearch/habitat-challenge, configs/challenge_pointnav2020.local.rgbd.yaml).

Each action draws, from Gaussians truncated at 3 standard deviations, a translation error
(along the heading, to the right) [m] and a rotation error [rad], and scales them by the
multiplier. A move's own error along the heading is also truncated below at -0.95 of the move,
and a turn's rotation error at -0.95 of the turn, so a commanded move always moves; both errors
overshoot (they take the sign of the command). The tables give means and *variances* (the
standard deviation is their square root). Please cite PyRobot (Murali et al., 2019) with them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr, ndtri

TRUNCATION = 3.0  # standard deviations, either side
MOVE_FLOOR = -0.95  # of the commanded amount: the lower truncation of the error along it


@dataclass(frozen=True)
class TruncatedGaussian:
    mean: float
    variance: float

    def sample(self, rng: np.random.Generator, lower: float | None = None) -> float:
        """One draw within 3 standard deviations of the mean and above ``lower`` (inverse CDF)."""
        std = math.sqrt(self.variance)
        a, b = -TRUNCATION, TRUNCATION
        if lower is not None:
            a = max(a, (lower - self.mean) / std)
        lo, hi = ndtr(a), ndtr(b)
        return float(self.mean + std * ndtri(lo + rng.random() * (hi - lo)))


@dataclass(frozen=True)
class MotionNoise:
    """One kind of motion's errors: along the heading and to the right [m], and the rotation [rad]."""

    along: TruncatedGaussian
    right: TruncatedGaussian
    rotation: TruncatedGaussian


# LoCoBot, Proportional controller: linear_motion for MOVE_FORWARD, rotational_motion for turns.
LOCOBOT_LINEAR = MotionNoise(TruncatedGaussian(0.017, 0.007), TruncatedGaussian(0.042, 0.023),
                             TruncatedGaussian(0.031, 0.026))
LOCOBOT_ROTATIONAL = MotionNoise(TruncatedGaussian(0.001, 0.001), TruncatedGaussian(0.005, 0.004),
                                 TruncatedGaussian(0.043, 0.017))


@dataclass(frozen=True)
class Motion:
    """What one action really does, in the agent's frame before it: a translation along the
    heading and to the right [m], then a rotation (counter-clockwise) [rad]."""

    along: float
    right: float
    rotation: float


@dataclass(frozen=True)
class LoCoBotActuationNoise:
    multiplier: float

    def forward(self, step: float, rng: np.random.Generator) -> Motion:
        """A MOVE_FORWARD of ``step`` metres."""
        m = self.multiplier
        along = LOCOBOT_LINEAR.along.sample(rng, lower=MOVE_FLOOR * step)
        right = LOCOBOT_LINEAR.right.sample(rng)
        rotation = LOCOBOT_LINEAR.rotation.sample(rng)
        return Motion(step + m * along, m * right, m * rotation)

    def turn(self, angle: float, rng: np.random.Generator) -> Motion:
        """A turn of ``angle`` radians (positive: left); its error overshoots in the turn's direction."""
        m = self.multiplier
        along = LOCOBOT_ROTATIONAL.along.sample(rng)
        right = LOCOBOT_ROTATIONAL.right.sample(rng)
        rotation = LOCOBOT_ROTATIONAL.rotation.sample(rng, lower=MOVE_FLOOR * abs(angle))
        return Motion(m * along, m * right, angle + math.copysign(1.0, angle) * m * rotation)
