"""One random stream per episode, step and noise model, so a noisy run replays byte-identically
whatever the worker count or the order episodes run in, and each model's draws are the same
whether the other models are on or off.

The per-pixel streams draw tens of thousands of raw 64-bit words a frame (RGB 49,152): they use numpy's
SFC64 (Chris Doty-Humphrey's Small Fast Chaotic generator), the fastest of numpy's bit
generators at raw words, about a fifth faster than the default PCG64 on this machine.
The actuation's few draws a step keep numpy's default generator, so its motions are unchanged.
"""

from __future__ import annotations

import numpy as np

RGB_STREAM, DEPTH_STREAM, ACTUATION_STREAM = 0, 1, 2
PIXEL_STREAMS = (RGB_STREAM, DEPTH_STREAM)


def noise_rng(episode_seed: int, step: int, stream: int) -> np.random.Generator:
    """The generator of one noise model at one step of one episode."""
    seed = np.random.SeedSequence([episode_seed, step, stream])
    return np.random.Generator(np.random.SFC64(seed)) if stream in PIXEL_STREAMS else np.random.default_rng(seed)
