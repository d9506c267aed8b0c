"""The noise models against their published parameters: sample means and variances of the
LoCoBot tables (truncated at 3 sigma), the Gaussian RGB model's spread, the Redwood-style depth
model's quantisation and jitter; and one stream per episode, step and model."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import norm, truncnorm

from sgolam_cli.task.noise_actuation import LOCOBOT_LINEAR, LOCOBOT_ROTATIONAL, LoCoBotActuationNoise
from sgolam_cli.task.noise_depth import DISPARITY_SIGMA, FOCAL_BASELINE, NO_RETURN, SUBPIXEL, RedwoodDepthNoise
from sgolam_cli.task.noise_normal import QUANTILES, normal_quantiles, quantile_indices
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


def test_gaussian_rgb_noise_is_the_formula_on_its_draws():
    image = np.random.default_rng(1).integers(0, 256, (9, 7, 3), dtype=np.uint8)
    noisy = GaussianRGBNoise(0.1).apply(image, np.random.default_rng(2))
    draws = quantile_indices(np.random.default_rng(2), image.shape)
    x = normal_quantiles()[draws] * 0.1  # (N(0, 1) * sigma + mean) * intensity
    assert np.array_equal(noisy, np.floor(np.clip(image + 255.0 * x, 0, 255)))


def redwood_by_the_formulas(depth: np.ndarray, max_depth: float, multiplier: float,
                            rng: np.random.Generator) -> np.ndarray:
    """The module docstring's model written plainly on whole images, in float32, from the model's
    draws in its order: the disparity noise's quantiles, then the pixels whose row jitter and
    whose column jitter cross their 2:1 block's edge (each moved one pixel to that side)."""
    h, w = depth.shape
    model = RedwoodDepthNoise(multiplier)
    quantiles = quantile_indices(rng, (h, w))
    r, c = np.indices((h, w))
    shift = np.zeros((2, h * w), int)
    for axis, index in enumerate((r, c)):
        moved = model.crossings(rng, h * w)
        shift[axis, moved] = np.where(index.ravel()[moved] % 2 == 1, 1, -1)
    y = np.clip(r + shift[0].reshape(h, w), 0, h - 1) & ~1
    x = np.clip(c + shift[1].reshape(h, w), 0, w - 1) & ~1
    d = depth[y, x]
    noise = (normal_quantiles() * (DISPARITY_SIGMA * multiplier)).astype(np.float32)[quantiles]
    with np.errstate(divide="ignore", invalid="ignore"):
        disparity = np.round((np.float32(FOCAL_BASELINE) / d + noise) * np.float32(SUBPIXEL))
        noisy = np.float32(FOCAL_BASELINE * SUBPIXEL) / disparity
    noisy[(disparity <= 0) | (d >= NO_RETURN) | (d <= 0)] = 0.0
    return np.clip(noisy, 0.0, max_depth)


@pytest.mark.parametrize("shape", [(48, 64), (7, 9), (1, 2)])
@pytest.mark.parametrize("multiplier", [1.0, 0.5, 3.0])
def test_redwood_depth_noise_is_the_formulas_to_the_bit(shape, multiplier):
    rng = np.random.default_rng(shape[0] * 10 + shape[1])
    depth = rng.uniform(0.1, 10.0, shape).astype(np.float32)
    depth[rng.random(shape) < 0.1] = 0.0  # holes
    depth[rng.random(shape) < 0.2] = 10.0  # no return
    noisy = RedwoodDepthNoise(multiplier).apply(depth, 10.0, np.random.default_rng(3))
    want = redwood_by_the_formulas(depth, 10.0, multiplier, np.random.default_rng(3))
    assert noisy.dtype == np.float32 and noisy.tobytes() == want.tobytes()


def test_jitter_crossings_are_independent_per_pixel_at_the_gaussian_rate():
    model = RedwoodDepthNoise(1.0)
    p = model.jitter_odds / QUANTILES
    assert p == pytest.approx(norm.cdf(-0.5 / 0.25), abs=1 / QUANTILES)  # 0.25 N rounds to one pixel that way
    rng = np.random.default_rng(0)
    n, rounds = 4096, 400
    draws = [model.crossings(rng, n) for _ in range(rounds)]
    assert all(len(np.unique(d)) == len(d) and 0 <= d.min() and d.max() < n for d in draws)
    counts = np.array([len(d) for d in draws])  # Binomial(n, p)
    assert counts.mean() == pytest.approx(n * p, abs=4 * math.sqrt(n * p * (1 - p) / rounds))
    assert counts.var() == pytest.approx(n * p * (1 - p), rel=0.2)
    hits = np.bincount(np.concatenate(draws), minlength=n)  # each pixel alike and on its own: Binomial(rounds, p)
    assert hits.mean() == pytest.approx(rounds * p, rel=0.05)
    assert hits.var() == pytest.approx(rounds * p * (1 - p), rel=0.1)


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
