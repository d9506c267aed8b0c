"""One random stream per episode, step and noise model, so a noisy run replays byte-identically
whatever the worker count or the order episodes run in."""

from __future__ import annotations

import numpy as np

RGB_STREAM, DEPTH_STREAM, ACTUATION_STREAM = 0, 1, 2


def noise_rng(episode_seed: int, step: int, stream: int) -> np.random.Generator:
    """The generator of one noise model at one step of one episode."""
    return np.random.default_rng(np.random.SeedSequence([episode_seed, step, stream]))
