"""The plots of `sgolam report`, drawn with matplotlib into PNG bytes.

Figures are made with ``matplotlib.figure.Figure`` and its Agg canvas, never through pyplot, so
no global state or display is involved (matplotlib's advice for figures made in a program), and
saved without the Software stamp, so the same runs give the same bytes.

- The failure breakdown: per run, how many episodes ended for each reason other than success.
- Success and PPL against difficulty: episodes put in bins of equal count by each difficulty
  measure (pooled over the runs, so that every run has the same bins); each point is a run's mean
  in a bin, at the bin's mean difficulty, with its 95 % t-interval (``reports.mean_ci``, as in
  summary.csv), cut to [0, 1].
"""

from __future__ import annotations

import io

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from sgolam_cli.eval.report.data import HOUSE_AREA, SUCCESS, ReportRun
from sgolam_cli.eval.reports import mean_ci
from sgolam_cli.shown_text import plot_text
from sgolam_cli.task.metrics import METRIC_NAMES

DIFFICULTY = (  # column, axis label
    ("geodesic_distance", "geodesic length of the episode [m]"),
    (HOUSE_AREA, "navigable area of the house [m$^2$]"),
    ("geodesic_euclidean_ratio", "geodesic / Euclidean distance"),
)
PLOTTED_METRICS = ("success", "ppl")
MAX_BINS = 5
MIN_PER_BIN = 10  # episodes a bin holds where there are enough, so that its mean means something
DPI = 100


def png(fig: Figure) -> bytes:
    """A figure as PNG bytes, without the Software stamp (the same figure, the same bytes)."""
    FigureCanvasAgg(fig)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI, metadata={"Software": None})
    return buffer.getvalue()


def failure_counts(runs: list[ReportRun]) -> pd.DataFrame:
    """Episodes per outcome other than success (rows, most frequent first) and run (columns)."""
    counts = pd.DataFrame({run.label: run.episodes["outcome"].value_counts() for run in runs}).fillna(0).astype(int)
    counts = counts.drop(index=SUCCESS, errors="ignore")
    order = sorted(counts.index, key=lambda reason: (-counts.loc[reason].sum(), reason))
    return counts.loc[order]


def failure_bars(runs: list[ReportRun], source: str) -> bytes:
    """Horizontal bars: per outcome, one bar per run, labelled with its count."""
    counts = failure_counts(runs)
    fig = Figure(figsize=(8, 1.4 + 0.4 * len(counts) * len(runs)), layout="constrained")
    ax = fig.add_subplot()
    if counts.empty:
        ax.text(0.5, 0.5, "no episode failed", ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
    else:
        height = 0.8 / len(runs)
        y = np.arange(len(counts))
        for i, label in enumerate(counts.columns):
            bars = ax.barh(y + (i - (len(runs) - 1) / 2) * height, counts[label], height, label=plot_text(label))
            ax.bar_label(bars, padding=2, fontsize=8)
        ax.set_yticks(y, [plot_text(reason).replace("_", " ") for reason in counts.index])
        ax.invert_yaxis()
        ax.set_xlabel("episodes")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        fig.legend(loc="outside lower center", ncols=min(len(runs), 3), fontsize=8)
    ax.set_title(f"why episodes failed (from {plot_text(source)})", fontsize=10)
    return png(fig)


def difficulty_bins(values: np.ndarray) -> np.ndarray | None:
    """Bin edges of equal counts over the finite values, at least two bins (None when there are
    fewer than two values, or all are the same)."""
    finite = values[np.isfinite(values)]
    if len(finite) < 2:
        return None
    bins = min(MAX_BINS, max(2, len(finite) // MIN_PER_BIN))
    edges = np.unique(np.quantile(finite, np.linspace(0, 1, bins + 1)))
    return edges if len(edges) >= 3 else None


def binned_means(x: np.ndarray, y: np.ndarray, edges: np.ndarray) -> tuple[np.ndarray, ...]:
    """Per bin with episodes: the mean difficulty, the mean of y and its 95 % half-width."""
    which = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(edges) - 2)
    rows = [(x[which == b].mean(), *mean_ci(y[which == b])) for b in range(len(edges) - 1) if (which == b).any()]
    return tuple(np.array(column, float) for column in zip(*rows)) if rows else (np.array([]),) * 3


def difficulty_plots(runs: list[ReportRun]) -> bytes:
    """A grid: Success and PPL (rows) against each difficulty measure (columns), a line per run."""
    fig = Figure(figsize=(12, 6.5), layout="constrained")
    axes = fig.subplots(len(PLOTTED_METRICS), len(DIFFICULTY), sharey=True, squeeze=False)
    for col, (column, label) in enumerate(DIFFICULTY):
        pooled = np.concatenate([run.episodes[column].to_numpy(float) for run in runs])
        edges = difficulty_bins(pooled)
        for row, metric in enumerate(PLOTTED_METRICS):
            ax = axes[row, col]
            ax.set_ylim(-0.05, 1.05)
            ax.grid(alpha=0.3)
            if row == len(PLOTTED_METRICS) - 1:
                ax.set_xlabel(label)
            if col == 0:
                ax.set_ylabel(METRIC_NAMES[metric])
            if edges is None:
                ax.text(0.5, 0.5, "not known" if not np.isfinite(pooled).any() else "too few distinct values",
                        ha="center", va="center", transform=ax.transAxes)
                continue
            for run in runs:
                x = run.episodes[column].to_numpy(float)
                keep = np.isfinite(x)
                mx, my, ci = binned_means(x[keep], run.episodes[metric].to_numpy(float)[keep], edges)
                # the metrics are fractions: an interval is cut to [0, 1]
                below, above = my - np.maximum(my - ci, 0.0), np.minimum(my + ci, 1.0) - my
                ax.errorbar(mx, my, yerr=[below, above], marker="o", capsize=3, label=plot_text(run.label))
    drawn = next((ax for ax in axes.flat if ax.lines), None)
    if drawn is not None:
        fig.legend(*drawn.get_legend_handles_labels(), loc="outside lower center", ncols=min(len(runs), 3), fontsize=8)
    fig.suptitle("Success and PPL against difficulty (bins of equal episode count, 95 % intervals)", fontsize=11)
    return png(fig)
