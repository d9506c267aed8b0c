"""Do a learned agent's image features tell which goal colour is near? A linear probe.

The recurrent core can call FOUND for the right goal only if the step's features say which
colour stands within reach. This fits one linear layer from a weights file's features (frozen)
to colour_labels' targets on three quarters of a folder of training episodes, and measures it on
the other quarter, at the steps where some cylinder stands in view within FOUND's reach: the
share of those steps at which the probe's most likely colour is one in view (a network that
sees only "a cylinder is near" scores about what guessing scores), and each colour's ROC AUC
against the others there::

    python -m examples.imitation.colour_probe runs/imitation/nomap/round1.npz \\
        runs/imitation/nomap-round2/data/round2     # episodes the weights were not trained on
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch
from scipy.stats import rankdata

from examples.imitation.colour_labels import colour_targets
from examples.imitation.models import MODELS
from examples.imitation.rollouts import cylinder_sites
from examples.imitation.train import batch_of, load_trajectory
from sgolam_cli.agents.learned.agent import load_weights
from sgolam_cli.agents.learned.inputs import MapGeometry
from sgolam_cli.categories import CATEGORIES
from sgolam_cli.world.dataset.episodes import load_episodes

COLOURS = len(CATEGORIES)


def roc_auc(labels: np.ndarray, scores: np.ndarray) -> float:
    """The chance that a positive scores above a negative (Mann-Whitney U over both counts)."""
    ranks = rankdata(scores)
    positive = labels > 0.5
    n1, n0 = int(positive.sum()), int((~positive).sum())
    return float((ranks[positive].sum() - n1 * (n1 + 1) / 2) / (n1 * n0))


def features_and_targets(weights: Path, data: Path, episodes: str, root: str) -> tuple[list, list]:
    """Per episode file: the network's features (T, F) and colour_targets (T, 2 * 8)."""
    loaded = load_weights(weights)
    model = MODELS[loaded.config["network"]](loaded.config)
    model.load_state_dict({k: torch.from_numpy(v) for k, v in loaded.params.items()})
    geometry = MapGeometry(**loaded.config["map"]) if "map" in loaded.config else None
    by_id = {e.episode_id: e for e in load_episodes(episodes, root).episodes}
    paths = sorted(data.glob("*.npz"))
    if len(paths) < 4:
        raise SystemExit(f"{data}: {len(paths)} episode files; the probe needs at least 4 (3/4 to fit, 1/4 to measure)")
    unknown = [p.stem for p in paths if p.stem not in by_id]
    if unknown:
        raise SystemExit(f"{data}: episode {unknown[0]} is not in {episodes}; give the episodes file it was collected "
                         "from (--episodes)")
    features, targets = [], []
    with torch.no_grad():
        for path in paths:
            t = replace(load_trajectory(path), cylinders=cylinder_sites(by_id[path.stem]))
            features.append(model.features(batch_of([t], geometry))[0].numpy())
            targets.append(colour_targets(t.poses, t.cylinders, t.images[:, 3].astype(np.float32)))
    return features, targets


def fit_probe(x: np.ndarray, y: np.ndarray, steps: int = 2000, batch: int = 1024, seed: int = 0) -> torch.nn.Linear:
    """Logistic regression per target by Adam on random batches (a fixed count of steps, so a
    small set is fitted as well as a large one)."""
    generator = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    head = torch.nn.Linear(x.shape[1], y.shape[1])
    optimiser = torch.optim.Adam(head.parameters(), lr=1e-2)
    xs, ys = torch.from_numpy(x), torch.from_numpy(y)
    for _ in range(steps):
        chosen = torch.randint(len(xs), (batch,), generator=generator)
        loss = torch.nn.functional.binary_cross_entropy_with_logits(head(xs[chosen]), ys[chosen])
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    return head


def probe(features: list, targets: list, steps: int = 2000) -> dict:
    """The probe's measures on the last quarter of the episodes, fitted on the rest (steps:
    fit_probe's)."""
    split = len(features) * 3 // 4
    x, y = np.concatenate(features[:split]), np.concatenate(targets[:split])
    xv, yv = np.concatenate(features[split:]), np.concatenate(targets[split:])
    mean, spread = x.mean(0), x.std(0)
    scale = np.where(spread > 1e-6, spread, 1.0)  # a unit silent while fitting is not blown up when measured
    head = fit_probe((x - mean) / scale, y, steps)
    with torch.no_grad():
        scores = head(torch.from_numpy(((xv - mean) / scale).astype(np.float32))).numpy()[:, :COLOURS]
    shown = yv[:, :COLOURS]
    near = shown.sum(1) > 0
    if not near.any():
        raise SystemExit("no held-out step has a cylinder in view within FOUND's reach: nothing to measure")
    top = scores[near].argmax(1)
    aucs = {CATEGORIES[c]: roc_auc(shown[near, c], scores[near, c]) for c in range(COLOURS)
            if 0 < shown[near, c].sum() < near.sum()}
    return {"steps": int(len(yv)), "near_steps": int(near.sum()),
            "top_colour_right": float(shown[near][np.arange(len(top)), top].mean()),
            "guess_right": float(shown[near].mean(0).max()),  # the held-out steps' own commonest colour
            "auc": aucs}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("weights", type=Path)
    parser.add_argument("data", type=Path, help="a folder of the training's episode files (runs/imitation/X/data/roundN)")
    parser.add_argument("--episodes", default="episodes/train.json")
    parser.add_argument("--root", default="scenes")
    args = parser.parse_args()
    torch.set_num_threads(1)
    m = probe(*features_and_targets(args.weights, args.data, args.episodes, args.root))
    print(f"{m['near_steps']} of {m['steps']} held-out steps with a cylinder in view within FOUND's reach; there "
          f"the probe's top colour is one in view at {m['top_colour_right']:.1%} "
          f"(always the commonest colour: {m['guess_right']:.1%})")
    print("ROC AUC per colour there: " + ", ".join(f"{k} {v:.2f}" for k, v in m["auc"].items()))


if __name__ == "__main__":
    main()
