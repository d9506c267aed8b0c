"""MultiON's two learned baselines without a map oracle, as numpy forward passes over weights
saved from training (parameter names are the torch modules' state-dict keys).

Read from MultiON's code (Wani et al. 2020, github.com/saimwani/multiON):
- NoMap (RNN), ``habitat_baselines/rl/ppo/policy.py`` ``BaselineNetOracle`` with agent_type
  "no-map": ``RGBCNNOracle`` (``rl/models/simple_cnn.py``: three convolutions, kernels 8/4/3,
  strides 4/2/1, ReLU after the first two, then a linear layer and ReLU) over RGB/255 and
  depth, the current goal's embedding (``nn.Embedding(8, 32)``) and the previous action's
  (``nn.Embedding(4, 32)``) into a GRU (``rl/models/rnn_state_encoder.py``), then a linear
  layer to the 4 actions (``CategoricalNet``).
- ProjNeuralMap, ``BaselineNetNonOracle``: ``RGBCNNNonOracle`` (the same three convolutions,
  ReLU after each) gives a feature grid; ``rl/models/projection.py`` projects each feature to the
  ground plane with the depth at its pixel, the map is registered with GPS+compass and kept by
  element-wise max, the egocentric crop around the agent goes through ``MapCNN`` (three
  convolutions and a linear layer to 256), beside the image features' linear layer, the goal
  and the previous action, into the GRU.
What differs here, for a CPU: a 64 px image (ProjNeuralMap's first stride 2 instead of 4, so
its feature grid is 11 x 11 as MultiON's is 28 x 28 at 256 px, and its first two convolutions
of 16 and 32 channels instead of 32 and 64), a GRU of 256 instead of 768, a fifth
previous-action entry for the first step, and for ProjNeuralMap the map's cells of 0.5 m
(MultiON: 0.8 m) with a 32-cell crop through MapCNN's kernels 4/3/2 at strides 2/2/1 (its
first two of 16 and 32 channels). The sizes are the weights file's config
(examples/imitation/networks_config.py).
"""

from __future__ import annotations

import numpy as np

from sgolam_cli.agents.learned.inputs import MapGeometry
from sgolam_cli.agents.learned.layers import conv2d, gru_cell, linear, relu

START_ACTION = 4  # the previous-action id of an episode's first step


class Weights:
    """A parameter dict (name -> float32 array) and the network's config (a dict)."""

    def __init__(self, params: dict[str, np.ndarray], config: dict):
        self.params, self.config = params, config

    def conv_stack(self, prefix: str, x: np.ndarray, strides: list[int], last_relu: bool) -> np.ndarray:
        """The convolutions prefix.0, prefix.2, ... (a torch Sequential of Conv2d and ReLU)."""
        for i, stride in enumerate(strides):
            x = conv2d(x, self.params[f"{prefix}.{2 * i}.weight"], self.params[f"{prefix}.{2 * i}.bias"], stride)
            if i < len(strides) - 1 or last_relu:
                x = relu(x)
        return x

    def linear(self, name: str, x: np.ndarray) -> np.ndarray:
        return linear(x, self.params[f"{name}.weight"], self.params[f"{name}.bias"])


class RecurrentPolicy:
    """The recurrent core shared by both networks: the step's embedding, the goal's and the
    previous action's, through the GRU to the action logits."""

    def __init__(self, weights: Weights):
        self.w = weights
        p = weights.params
        self.gru = (p["gru.weight_ih_l0"], p["gru.weight_hh_l0"], p["gru.bias_ih_l0"], p["gru.bias_hh_l0"])
        self.hidden = np.zeros(p["gru.weight_hh_l0"].shape[1], np.float32)

    def reset(self) -> None:
        self.hidden[:] = 0

    def logits(self, features: list[np.ndarray], goal: int, previous_action: int) -> np.ndarray:
        p = self.w.params
        x = np.concatenate(features + [p["goal_embedding.weight"][goal], p["action_embedding.weight"][previous_action]])
        self.hidden = gru_cell(x, self.hidden, *self.gru).astype(np.float32)
        return self.w.linear("head", self.hidden)


class NoMapNet(RecurrentPolicy):
    def step(self, image: np.ndarray, goal: int, previous_action: int, pose: tuple) -> np.ndarray:
        cfg = self.w.config
        features = self.w.conv_stack("cnn", image, cfg["cnn_strides"], last_relu=False).reshape(-1)
        visual = relu(self.w.linear("visual_fc", features))
        return self.logits([visual], goal, previous_action)


class ProjNeuralNet(RecurrentPolicy):
    def __init__(self, weights: Weights):
        super().__init__(weights)
        self.geometry = MapGeometry(**weights.config["map"])
        channels = weights.params["cnn.4.weight"].shape[0]
        self.map = np.zeros((self.geometry.dump + 2, channels), np.float32)  # + the dump rows

    def reset(self) -> None:
        super().reset()
        self.map[:] = 0

    def step(self, image: np.ndarray, goal: int, previous_action: int, pose: tuple) -> np.ndarray:
        cfg, geometry = self.w.config, self.geometry
        grid = self.w.conv_stack("cnn", image, cfg["cnn_strides"], last_relu=True)  # (C, n, n), >= 0
        gps, compass = pose
        cells = geometry.write_cells(image[3], gps, compass)
        np.maximum.at(self.map, cells, grid.reshape(grid.shape[0], -1).T)  # the dump row is never read
        crop = self.map[geometry.crop_cells_of(gps, compass)]
        r = geometry.crop_cells
        map_grid = self.w.conv_stack("map_cnn", np.ascontiguousarray(crop.T).reshape(-1, r, r),
                                     cfg["map_cnn_strides"], last_relu=True)
        map_features = relu(self.w.linear("map_fc", map_grid.reshape(-1)))
        visual = self.w.linear("visual_fc", grid.reshape(-1))
        return self.logits([visual, map_features], goal, previous_action)


NETWORKS = {"nomap": NoMapNet, "projneural": ProjNeuralNet}
