"""The few network layers the learned agents need, in plain numpy (float32), so that running
the shipped weights needs no deep-learning library. Each function computes what the torch
layer of the same name does with the same parameters (``tests/agents/test_learned.py``
compares them where torch is installed)."""

from __future__ import annotations

import numpy as np


def conv2d(x: np.ndarray, weight: np.ndarray, bias: np.ndarray, stride: int) -> np.ndarray:
    """torch.nn.Conv2d without padding: x (C, H, W), weight (O, C, k, k) -> (O, H', W').
    The patches are gathered one kernel offset at a time (k * k strided copies), 1.5-2x faster
    here than one reshape of a sliding-window view."""
    out_channels, channels, k, _ = weight.shape
    h, w = (x.shape[1] - k) // stride + 1, (x.shape[2] - k) // stride + 1
    columns = np.empty((channels, k, k, h, w), np.float32)
    for i in range(k):
        for j in range(k):
            columns[:, i, j] = x[:, i:i + stride * (h - 1) + 1:stride, j:j + stride * (w - 1) + 1:stride]
    out = weight.reshape(out_channels, -1) @ columns.reshape(channels * k * k, h * w) + bias[:, None]
    return out.reshape(out_channels, h, w)


def linear(x: np.ndarray, weight: np.ndarray, bias: np.ndarray) -> np.ndarray:
    """torch.nn.Linear: x (..., I), weight (O, I) -> (..., O)."""
    return x @ weight.T + bias


def relu(x: np.ndarray) -> np.ndarray:
    return np.maximum(x, 0, out=x)


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))  # no overflow for large |x|


def gru_cell(x: np.ndarray, h: np.ndarray, w_ih: np.ndarray, w_hh: np.ndarray,
             b_ih: np.ndarray, b_hh: np.ndarray) -> np.ndarray:
    """One step of torch.nn.GRU (gates in torch's order: reset, update, new): x (I,), h (H,) -> (H,)."""
    gi = w_ih @ x + b_ih
    gh = w_hh @ h + b_hh
    size = h.shape[0]
    reset = _sigmoid(gi[:size] + gh[:size])
    update = _sigmoid(gi[size:2 * size] + gh[size:2 * size])
    new = np.tanh(gi[2 * size:] + reset * gh[2 * size:])
    return (1.0 - update) * new + update * h
