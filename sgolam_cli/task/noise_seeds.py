"""One random stream per episode, step and noise model, so a noisy run replays byte-identically
whatever the worker count or the order episodes run in, and each model's draws are the same
whether the other models are on or off.

The per-pixel streams draw tens of thousands of raw 64-bit words a frame (RGB 49,152): they use numpy's
SFC64 (Chris Doty-Humphrey's Small Fast Chaotic generator), the fastest of numpy's bit
generators at raw words, about a fifth faster than the default PCG64 on this machine.
The actuation's few draws a step keep numpy's default generator, so its motions are unchanged.

The streams are seeded from the episode's seed through the evaluator's noise key
(``noise_seed``: HMAC-SHA256), never from the episode's seed alone. Episode files are public, and
so is the seed an agent is handed (``TaskInfo.seed``); with the seed alone an agent could draw
the same noise and take it off its observations. With the default key, which is public so that
reruns stay byte-identical, it still can; a leaderboard host sets a key of its own
(``sgolam eval --noise-key``), and run.json records the key's hash, never the key.
"""

from __future__ import annotations

import hashlib
import hmac

import numpy as np

RGB_STREAM, DEPTH_STREAM, ACTUATION_STREAM = 0, 1, 2
PIXEL_STREAMS = (RGB_STREAM, DEPTH_STREAM)


DEFAULT_NOISE_KEY = "sgolam public noise key 1"  # fixed and public: the same run, the same draws


def noise_seed(key: str, episode_seed: int) -> int:
    """The seed an episode's noise is drawn from: a keyed one-way function of its seed (256 bits)."""
    return int.from_bytes(hmac.new(key.encode(), str(episode_seed).encode(), hashlib.sha256).digest(), "big")


def key_sha256(key: str) -> str:
    """What run.json records of a noise key: its hash, which tells keys apart and gives none away."""
    return hashlib.sha256(key.encode()).hexdigest()


def noise_rng(seed: int, step: int, stream: int) -> np.random.Generator:
    """The generator of one noise model at one step of an episode whose noise seed is ``seed``."""
    seed = np.random.SeedSequence([seed, step, stream])
    return np.random.Generator(np.random.SFC64(seed)) if stream in PIXEL_STREAMS else np.random.default_rng(seed)
