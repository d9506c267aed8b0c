"""The two networks' sizes (``sgolam_cli/agents/learned/networks.py`` says where each comes
from in MultiON and what is smaller here). Saved into every weights file."""

from __future__ import annotations

from sgolam_cli.embodiment import MULTION_CAMERA

IMAGE = 64  # [px]: the eval's 256 px frame, averaged down 4 x 4

NOMAP = {
    "network": "nomap", "image_size": IMAGE,
    "sampling": "sample", "found_threshold": 0.5,  # MultiON samples at evaluation (ppo_trainer.py,
    # deterministic=False); FOUND only when at least this likely (agent.LearnedAgent)
    "cnn_channels": [32, 64, 32], "cnn_kernels": [8, 4, 3], "cnn_strides": [4, 2, 1],
    "visual": 256, "embedding": 32, "hidden": 256,
}

PROJNEURAL = {
    **NOMAP, "network": "projneural",
    "cnn_strides": [2, 2, 1],  # an 11 x 11 feature grid at 64 px
    "cnn_channels": [16, 32, 32],  # the first two halved: 4x NoMap's image positions to convolve
    "map_features": 256,
    "map_cnn_channels": [16, 32, 32], "map_cnn_kernels": [4, 3, 2], "map_cnn_strides": [2, 2, 1],
    "map": {
        "cell_m": 0.5, "map_cells": 160, "crop_cells": 32, "image_size": IMAGE,
        "feature_size": 11, "feature_stride": 4.0, "feature_offset": 10.5,  # conv k8 s2, k4 s2, k3 s1
        "hfov_deg": MULTION_CAMERA.hfov_deg, "camera_height": MULTION_CAMERA.height_m,
        "max_height": 2.0, "max_depth": MULTION_CAMERA.max_depth,
    },
}

CONFIGS = {"nomap": NOMAP, "projneural": PROJNEURAL}
