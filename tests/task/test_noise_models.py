"""The noise models against their published parameters: sample means and variances of the
LoCoBot tables (truncated at 3 sigma), the Gaussian RGB model's spread, the Redwood-style depth
model's quantisation and jitter; and one stream per episode, step and model."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import norm, truncnorm

from sgolam_cli.task.noise_actuation import LOCOBOT_LINEAR, LOCOBOT_ROTATIONAL, LoCoBotActuationNoise
from sgolam_cli.task.noise_depth import FOCAL_BASELINE, SUBPIXEL, RedwoodDepthNoise
from sgolam_cli.task.noise_rgb import GaussianRGBNoise
from sgolam_cli.task.noise_seeds import ACTUATION_STREAM, DEPTH_STREAM, noise_rng

DRAWS = 4000
STEP, TURN = 0.25, math.radians(30)


def truncated_moments(mean: float, variance: float) -> tuple[float, float]:
    """Mean and variance of the published Gaussian truncated at 3 sigma (scipy's closed form)."""
    std = math.sqrt(variance)
    return float(truncnorm.mean(-3, 3, mean, std)), float(truncnorm.var(-3, 3, mean, std))


def check_sample(values: np.ndarray, mean: float, variance: float, scale: float) -> None:
    want_mean, want_var = truncated_moments(mean, variance)
    sd = math.sqrt(want_var) * scale
    assert values.mean() == pytest.approx(want_mean * scale, abs=4 * sd / math.sqrt(len(values)))
    assert values.var() == pytest.approx(want_var * scale**2, rel=0.1)
    assert np.all(np.abs(values - mean * scale) <= 3 * math.sqrt(variance) * scale + 1e-12)


@pytest.mark.parametrize("multiplier", [1.0, 0.5])
def test_forward_errors_follow_the_locobot_proportional_table(multiplier):
    noise = LoCoBotActuationNoise(multiplier)
    motions = [noise.forward(STEP, noise_rng(7, i, ACTUATION_STREAM)) for i in range(DRAWS)]
    check_sample(np.array([m.along - STEP for m in motions]), 0.017, 0.007, multiplier)
    check_sample(np.array([m.right for m in motions]), 0.042, 0.023, multiplier)
    check_sample(np.array([m.rotation for m in motions]), 0.031, 0.026, multiplier)


def test_turn_errors_follow_the_table_and_overshoot_either_way():
    noise = LoCoBotActuationNoise(1.0)
    left = [noise.turn(TURN, noise_rng(3, i, ACTUATION_STREAM)) for i in range(DRAWS)]
    right = [noise.turn(-TURN, noise_rng(3, i, ACTUATION_STREAM)) for i in range(DRAWS)]
    check_sample(np.array([m.rotation - TURN for m in left]), 0.043, 0.017, 1.0)
    check_sample(np.array([m.along for m in left]), 0.001, 0.001, 1.0)
    check_sample(np.array([m.right for m in left]), 0.005, 0.004, 1.0)
    assert [m.rotation for m in right] == [-m.rotation for m in left]  # the same draw, mirrored


def test_the_published_tables_are_the_proportional_controllers():
    # habitat-sim pyrobot_noisy_controls.py, LoCoBot, Proportional: (means, variances)
    assert (LOCOBOT_LINEAR.along.mean, LOCOBOT_LINEAR.right.mean, LOCOBOT_LINEAR.rotation.mean) == (0.017, 0.042, 0.031)
    assert (LOCOBOT_LINEAR.along.variance, LOCOBOT_LINEAR.right.variance) == (0.007, 0.023)
    assert (LOCOBOT_ROTATIONAL.rotation.mean, LOCOBOT_ROTATIONAL.rotation.variance) == (0.043, 0.017)


def test_gaussian_rgb_noise_has_the_intensity_as_its_spread():
    image = np.full((64, 64, 3), 128, np.uint8)
    noisy = GaussianRGBNoise(0.1).apply(image, np.random.default_rng(0)).astype(float)
    # clip(128/255 + 0.1 N) * 255, the fraction dropped: mean about 128 - 0.5, spread 25.5
    assert noisy.mean() == pytest.approx(127.5, abs=0.5)
    assert noisy.std() == pytest.approx(25.5, rel=0.03)
    assert GaussianRGBNoise(0.1).apply(image, np.random.default_rng(0)).dtype == np.uint8


def test_redwood_depth_is_quantised_in_disparity_and_keeps_holes():
    depth = np.full((64, 64), 2.0, np.float32)
    depth[:8] = 0.0  # a hole
    depth[8:16] = 10.0  # no return within 10 m
    noisy = RedwoodDepthNoise(1.0).apply(depth, 10.0, np.random.default_rng(0))
    assert np.all(noisy[:6] == 0) and np.all(noisy[10:14] == 0)  # away from the jittered edges
    body = noisy[20:]
    units = FOCAL_BASELINE * SUBPIXEL / body
    assert np.allclose(units, np.round(units), atol=1e-3)  # every reading is a quantised disparity
    # The described model by hand: disparity 35.13 / 2 m plus N(0, 1/36), rounded to 1/8, so
    # 8 * disparity is the integer k with probability Phi((k + 0.5 - mu) / s) - Phi((k - 0.5 - mu) / s).
    mu, s = SUBPIXEL * FOCAL_BASELINE / 2.0, SUBPIXEL * 0.027778
    k = np.arange(math.floor(mu) - 5, math.ceil(mu) + 6)
    p = norm.cdf((k + 0.5 - mu) / s) - norm.cdf((k - 0.5 - mu) / s)
    values = FOCAL_BASELINE * SUBPIXEL / k
    mean = float(p @ values)
    assert body.mean() == pytest.approx(mean, abs=4e-4)
    assert body.var() == pytest.approx(float(p @ (values - mean) ** 2), rel=0.1)


def test_each_episode_step_and_model_has_its_own_stream():
    depth = np.linspace(0.5, 5, 32 * 32, dtype=np.float32).reshape(32, 32)
    model = RedwoodDepthNoise(1.0)
    again = [model.apply(depth, 10.0, noise_rng(5, 9, DEPTH_STREAM)) for _ in range(2)]
    assert np.array_equal(*again)
    assert not np.array_equal(again[0], model.apply(depth, 10.0, noise_rng(5, 10, DEPTH_STREAM)))
    assert noise_rng(5, 9, DEPTH_STREAM).random() != noise_rng(5, 9, ACTUATION_STREAM).random()
