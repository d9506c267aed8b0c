"""The learned agents (NoMap, ProjNeuralMap) as benchmark agents: shipped weights, a numpy
forward pass per step, observations only."""

from __future__ import annotations

import hashlib
import io
import json
import tomllib
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from sgolam_cli.agents.base import FOUND, MOVE_FORWARD, TaskInfo
from sgolam_cli.agents.learned.blas import one_blas_thread
from sgolam_cli.agents.learned.inputs import goal_input, image_input
from sgolam_cli.agents.learned.networks import NETWORKS, START_ACTION, Weights
from sgolam_cli.errors import InputError
from sgolam_cli.user_files import MAX_CONFIG_BYTES, read_capped

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"


class WeightsError(ValueError):
    """A weights file that is not one (the registry turns it into one line of bad input)."""


def load_weights(path: str | Path) -> Weights:
    """The parameters and config of a weights file (.npz: float32 arrays by parameter name, the
    config as JSON under "config"); nothing in it runs (no pickles)."""
    try:
        with np.load(io.BytesIO(read_capped(path)), allow_pickle=False) as data:
            config = json.loads(str(data["config"]))
            params = {k: data[k].astype(np.float32) for k in data.files if k != "config"}
    except (OSError, ValueError, KeyError, zipfile.BadZipFile) as e:
        raise WeightsError(f"is not a readable weights file ({type(e).__name__}: {e})") from None
    if not isinstance(config, dict) or config.get("network") not in NETWORKS:
        raise WeightsError(f"names no known network (config field network: one of {', '.join(NETWORKS)})")
    return Weights(params, config)


def weights_sha256(path: str | Path) -> str:
    return hashlib.sha256(read_capped(path)).hexdigest()


def weights_text(path: str | Path) -> str:
    """What run.json records of a learned agent: its weights file's sha256 and its config."""
    config = load_weights(path).config
    return f"weights_sha256 = {weights_sha256(path)!r}\nconfig = {json.dumps(config, sort_keys=True)!r}\n"


def resolve_weights(shipped: Path, config: Path | None) -> Path:
    """The weights file to load: a .npz config itself; the text run.json records (a replay
    passes it back) names the shipped file by its sha256, which must still match."""
    if config is None:
        return shipped
    if read_capped(config, head=2) == b"PK":  # a zip: an .npz
        return config
    try:
        recorded = tomllib.loads(read_capped(config, MAX_CONFIG_BYTES).decode("utf-8"))["weights_sha256"]
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, KeyError):
        raise WeightsError("is neither a weights file (.npz) nor a run's record of one (weights_sha256)") from None
    if recorded != weights_sha256(shipped):
        raise WeightsError(f"records weights {recorded:.12}..., not the shipped {shipped.name} "
                           f"({weights_sha256(shipped):.12}...)")
    return shipped


class LearnedAgent:
    """Acts by a trained network's action probabilities: the most likely action, or with
    ``sampling = "sample"`` in the weights' config FOUND when its probability reaches
    ``found_threshold`` and otherwise a move drawn from the others' (seeded by the agent's
    seed, ``TaskInfo.seed``, so runs repeat exactly). MultiON samples every action at evaluation; FOUND is held
    back here because a network that learned by imitation gives it a few percent everywhere
    (a few labels in a hundred), and one wrong FOUND ends the episode."""

    def __init__(self, weights: str | Path):
        self.weights_path = Path(weights)
        self.weights = load_weights(self.weights_path)
        self.config = self.weights.config
        try:
            self.net = NETWORKS[self.config["network"]](self.weights)
        except KeyError as e:
            raise WeightsError(f"has no parameter or config field {e}") from None

    def reset(self, task_info: TaskInfo) -> None:
        self.net.reset()
        self.previous = START_ACTION
        self.max_depth = task_info.max_depth
        self.rng = np.random.default_rng(task_info.seed)

    def act(self, observations: dict[str, Any]) -> int:
        image = image_input(observations["rgb"], observations["depth"], self.config["image_size"], self.max_depth)
        pose = (np.asarray(observations["gps"], np.float64), float(observations["compass"]))
        with one_blas_thread():
            logits = self.net.step(image, goal_input(observations), self.previous, pose)
        p = np.exp(logits - logits.max())
        self.probabilities = p / p.sum()  # kept for training's tools (examples/imitation/tune_found.py)
        action = self._choose(self.probabilities)
        self.previous = action
        return action

    def _choose(self, p: np.ndarray) -> int:
        if self.config.get("sampling") != "sample":
            return int(np.argmax(p))
        if p[FOUND] >= self.config["found_threshold"]:
            return FOUND
        moves = p[MOVE_FORWARD:] / p[MOVE_FORWARD:].sum()
        return MOVE_FORWARD + int(self.rng.choice(len(moves), p=moves))


WEIGHTS_FIX = "give a weights file saved by examples/imitation/train.py"


def _weights_of(spec: str, config: Path | None) -> Path:
    try:
        return resolve_weights(WEIGHTS_DIR / f"{spec}.npz", config)
    except WeightsError as e:
        raise InputError(config, str(e), fix=WEIGHTS_FIX) from None


def open_learned(spec: str, config: Path | None = None) -> LearnedAgent:
    """The learned agent spec ("nomap", "projneural") with its shipped weights or the config's;
    a file that is not a weights file is bad input."""
    path = _weights_of(spec, config)
    try:
        return LearnedAgent(path)
    except WeightsError as e:
        raise InputError(path, str(e), fix=WEIGHTS_FIX) from None


def learned_config_text(spec: str, config: Path | None = None) -> str:
    """What run.json records of the learned agent spec's weights (weights_text)."""
    path = _weights_of(spec, config)
    try:
        return weights_text(path)
    except WeightsError as e:
        raise InputError(path, str(e), fix=WEIGHTS_FIX) from None
