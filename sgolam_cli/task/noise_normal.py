"""Fast standard normal draws for per-pixel noise: one uint16 random number per pixel picks one of
2^16 equally likely quantiles of N(0, 1) (inverse-CDF sampling on a grid). Drawing 200,000
normals directly costs more than rendering a frame; this costs a few uint16 draws and one table
look-up. The draws' mean is 0 and their variance 0.9998 (tails beyond 4.2 sigma, probability
3e-5, are folded onto the last quantiles)."""

from __future__ import annotations

import functools

import numpy as np
from scipy.special import ndtri

QUANTILES = 1 << 16
CHUNK = 1 << 15  # indices per np.take: its intp copy of them (256 KiB) stays in the core's cache


@functools.cache
def normal_quantiles() -> np.ndarray:
    """The 2^16 midpoint quantiles of N(0, 1), float64, read-only."""
    table = ndtri((np.arange(QUANTILES) + 0.5) / QUANTILES)
    table.flags.writeable = False
    return table


def quantile_indices(rng: np.random.Generator, shape) -> np.ndarray:
    """One quantile index (uint16) per element: index a table made from normal_quantiles().
    Each raw 64-bit word of the generator gives four (the fastest way to uniform uint16)."""
    count = int(np.prod(shape))
    return rng.bit_generator.random_raw(-(-count // 4)).view(np.uint16)[:count].reshape(shape)


def look_up(table: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """table[indices] for uint16 indices (a new array of the table's dtype), in chunks: np.take
    copies its indices to intp first, and a whole frame's copy (1.5 MiB for RGB) costs more in
    cache misses, right after a render has filled the cache, than the look-up itself."""
    out = np.empty(indices.shape, table.dtype)
    flat_indices, flat_out = indices.ravel(), out.ravel()
    for start in range(0, flat_indices.size, CHUNK):
        # mode="wrap" skips the bounds checks: a uint16 index is always in range of 2^16 quantiles
        np.take(table, flat_indices[start:start + CHUNK], mode="wrap", out=flat_out[start:start + CHUNK])
    return out
