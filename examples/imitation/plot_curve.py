"""The learning curves of imitation runs: val Success and Progress after each round (round 0:
behaviour cloning; then DAgger), from each run's curve.json, as one PNG::

    python -m examples.imitation.plot_curve runs/imitation/nomap runs/imitation/projneural --out docs/images/imitation_curve.png
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    figure, axes = plt.subplots(1, 2, figsize=(8, 3.2), sharex=True)
    top = 0.0
    for run in args.runs:
        curve = json.loads((run / "curve.json").read_text())
        rounds = [p["round"] for p in curve]
        for ax, metric in zip(axes, ("success", "progress")):
            values = [p[f"val_{metric}"] for p in curve]
            ax.plot(rounds, values, marker="o", label=run.name)
            top = max(top, *values)
    for ax, title in zip(axes, ("Success", "Progress")):
        ax.set_title(f"val {title}")
        ax.set_xlabel("round (0: behaviour cloning; then DAgger)")
        ax.set_ylim(0, max(0.1, 1.25 * top))  # the points fill the plot, and 0 stays at the bottom
        ax.set_xticks(range(max(len(json.loads((r / "curve.json").read_text())) for r in args.runs)))
        ax.grid(alpha=0.3)
    axes[0].legend()
    point = curve[0]
    figure.suptitle(f"imitation on the train houses; val: the first {point['val_episodes']} episodes of "
                    f"episodes/val.json, {point['val_max_steps']} steps at most", fontsize=9)
    figure.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(args.out, dpi=100, metadata={"Software": None})


if __name__ == "__main__":
    main()
