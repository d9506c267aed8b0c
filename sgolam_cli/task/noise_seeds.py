"""One random stream per episode, step and noise model, so a noisy run replays byte-identically
whatever the worker count or the order episodes run in, and each model's draws are the same
whether the other models are on or off.

The per-pixel streams draw tens of thousands of raw 64-bit words a frame (RGB 49,152): they use numpy's
SFC64 (Chris Doty-Humphrey's Small Fast Chaotic generator), the fastest of numpy's bit
generators at raw words, about a fifth faster than the default PCG64 on this machine.
The actuation's few draws a step keep numpy's default generator, so its motions are unchanged.

The streams are seeded from the episode's seed through the evaluator's noise key
(``noise_seed``: HMAC-SHA256), never from the episode's seed alone; and the seed an agent is
handed (``TaskInfo.seed``) is not the episode's seed but a one-way function of it
(``agent_seed``), so that an agent cannot go back from its seed to the episode's, nor on to the
noise's. With the episode's seed and the default key, which is public so that reruns stay
byte-identical, anyone could draw the same noise and take it off the observations: the
sandbox keeps episode files away from plug-ins, and a leaderboard host sets a key of its own
(``sgolam eval --noise-key``); run.json records the key's hash, never the key.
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


AGENT_SEED_DOMAIN = b"sgolam agent seed 1\x00"  # apart from any other use of the episode's seed
AGENT_SEED_RULE = "sha256 1"  # run.json's name for agent_seed; runs of an older sgolam told the episode's seed
EPISODE_SEED_RULE = "episode seed"  # what a run.json without the name did


def agent_seed(episode_seed: int) -> int:
    """The seed an agent is told of an episode (``TaskInfo.seed``): SHA-256 of the episode's seed,
    cut to 63 bits (what any random generator takes). One-way: it gives neither the episode's
    seed nor the noise's."""
    digest = hashlib.sha256(AGENT_SEED_DOMAIN + str(episode_seed).encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def key_sha256(key: str) -> str:
    """What run.json records of a noise key: its hash, which tells keys apart and gives none away."""
    return hashlib.sha256(key.encode()).hexdigest()


def noise_rng(seed: int, step: int, stream: int) -> np.random.Generator:
    """The generator of one noise model at one step of an episode whose noise seed is ``seed``."""
    seed = np.random.SeedSequence([seed, step, stream])
    return np.random.Generator(np.random.SFC64(seed)) if stream in PIXEL_STREAMS else np.random.default_rng(seed)
