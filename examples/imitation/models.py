"""The torch twins of the learned agents' numpy networks (``sgolam_cli/agents/learned/networks.py``
says what each is and where MultiON has it): same parameter names, so a state dict saved as
.npz is the agent's weights. They run whole episodes at once (batch, time), padded."""

from __future__ import annotations

import warnings

import torch
from torch import nn

from sgolam_cli.agents.learned.networks import START_ACTION

ACTIONS = 4
warnings.filterwarnings("ignore", "index_reduce", UserWarning)  # torch calls it beta; its amax is what the map needs


def conv_stack(channels: list[int], kernels: list[int], strides: list[int], last_relu: bool) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (k, s) in enumerate(zip(kernels, strides)):
        layers.append(nn.Conv2d(channels[i], channels[i + 1], k, stride=s))
        if i < len(kernels) - 1 or last_relu:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


def conv_output(size: int, kernels: list[int], strides: list[int]) -> int:
    for k, s in zip(kernels, strides):
        size = (size - k) // s + 1
    return size


class RecurrentCore(nn.Module):
    """Goal and previous-action embeddings beside the step's features, a GRU, the action head."""

    def __init__(self, config: dict, feature_size: int):
        super().__init__()
        self.goal_embedding = nn.Embedding(8, config["embedding"])
        self.action_embedding = nn.Embedding(ACTIONS + 1, config["embedding"])  # + START_ACTION
        self.gru = nn.GRU(feature_size + 2 * config["embedding"], config["hidden"], batch_first=True)
        self.head = nn.Linear(config["hidden"], ACTIONS)

    def core(self, features: torch.Tensor, goals: torch.Tensor, previous: torch.Tensor) -> torch.Tensor:
        x = torch.cat([features, self.goal_embedding(goals), self.action_embedding(previous)], dim=2)
        out, _ = self.gru(x)
        return self.head(out)

    def forward(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """Logits (B, T, 4) of a batch of images (B, T, 4, S, S), goals and previous actions (B, T)."""
        return self.core(self.features(batch), batch["goals"], batch["previous"])


class NoMap(RecurrentCore):
    def __init__(self, config: dict):
        c = config
        grid = conv_output(c["image_size"], c["cnn_kernels"], c["cnn_strides"])
        super().__init__(config, c["visual"])
        self.cnn = conv_stack([4] + c["cnn_channels"], c["cnn_kernels"], c["cnn_strides"], last_relu=False)
        self.visual_fc = nn.Linear(c["cnn_channels"][-1] * grid * grid, c["visual"])

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        """The step's features (B, T, F), which do not depend on the goal."""
        b, t = batch["goals"].shape
        grid = self.cnn(batch["images"].flatten(0, 1))
        return torch.relu(self.visual_fc(grid.flatten(1))).view(b, t, -1)


class ProjNeural(RecurrentCore):
    def __init__(self, config: dict):
        c = config
        grid = conv_output(c["image_size"], c["cnn_kernels"], c["cnn_strides"])
        crop = c["map"]["crop_cells"]
        map_grid = conv_output(crop, c["map_cnn_kernels"], c["map_cnn_strides"])
        super().__init__(config, c["visual"] + c["map_features"])
        self.cnn = conv_stack([4] + c["cnn_channels"], c["cnn_kernels"], c["cnn_strides"], last_relu=True)
        self.visual_fc = nn.Linear(c["cnn_channels"][-1] * grid * grid, c["visual"])
        self.map_cnn = conv_stack([c["cnn_channels"][-1]] + c["map_cnn_channels"], c["map_cnn_kernels"],
                                  c["map_cnn_strides"], last_relu=True)
        self.map_fc = nn.Linear(c["map_cnn_channels"][-1] * map_grid * map_grid, c["map_features"])
        self.map_size = c["map"]["map_cells"] ** 2 + 2  # + the dump rows (inputs.MapGeometry)

    def crops(self, grid: torch.Tensor, writes: torch.Tensor, reads: torch.Tensor) -> torch.Tensor:
        """The egocentric map crops of one episode (T, C, r, r), from its feature grids (T, C, n, n),
        write cells (T, n*n) and crop cells (T, r*r): the map of element-wise maxima, step by step.

        The gradient reaches each crop cell's maximum, the feature that set it: the loop finds
        which write that is without a graph, and one gather takes it from the grids."""
        t_len, channels = grid.shape[:2]
        features = grid.flatten(2).transpose(1, 2).reshape(-1, channels)  # (T * n*n, C), write w
        with torch.no_grad():
            values = torch.zeros(self.map_size, channels)
            argmax = torch.full((self.map_size, channels), -1, dtype=torch.long)
            per_step = writes.shape[1]
            chosen = torch.empty(t_len, reads.shape[1], channels, dtype=torch.long)
            for t in range(t_len):
                ids = torch.arange(t * per_step, (t + 1) * per_step)
                cells, inverse = torch.unique(writes[t], return_inverse=True)
                f = features[ids]
                best = values[cells].index_reduce_(0, inverse, f, "amax")
                new = (best[inverse] == f) & (f > values[cells][inverse])  # a write that holds its cell's new maximum
                rows, cols = new.nonzero(as_tuple=True)
                argmax[writes[t][rows], cols] = ids[rows]
                values[cells] = best
                chosen[t] = argmax[reads[t]]
        padded = torch.cat([features, torch.zeros(1, channels)])  # index -1: a cell never written
        crop = padded[chosen, torch.arange(channels)]  # (T, r*r, C)
        r = int(reads.shape[1] ** 0.5)
        return crop.transpose(1, 2).reshape(t_len, channels, r, r)

    def features(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        b, t = batch["goals"].shape
        grid = self.cnn(batch["images"].flatten(0, 1))
        visual = self.visual_fc(grid.flatten(1)).view(b, t, -1)
        grids = grid.view(b, t, *grid.shape[1:])
        crops = torch.cat([self.crops(grids[i], batch["writes"][i], batch["reads"][i]) for i in range(b)])
        map_features = torch.relu(self.map_fc(self.map_cnn(crops).flatten(1))).view(b, t, -1)
        return torch.cat([visual, map_features], dim=2)


MODELS = {"nomap": NoMap, "projneural": ProjNeural}


def first_previous(actions: torch.Tensor) -> torch.Tensor:
    """The previous-action ids of episodes' actions (B, T): START_ACTION, then each action."""
    return torch.cat([torch.full_like(actions[:, :1], START_ACTION), actions[:, :-1]], dim=1)
