"""Run reports, computed: the tables of a run, from its results lines (``schema.ROW`` says
which field goes in which table).

``episodes.csv`` holds only what the agent and the episodes determine, so the same run twice
gives byte-identical files that a regression diff can compare; wall-clock times, which vary
from run to run, go to ``timing.csv`` beside it. Where these go is ``runfolder.folder``'s business.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from sgolam_cli.eval.runfolder.folder import EPISODE_COLUMNS, SUMMARY_COLUMNS, TIMING_COLUMNS, ci_column, failure_column
from sgolam_cli.eval.runfolder.schema import ROW
from sgolam_cli.task.failures import FAILURE_REASONS
from sgolam_cli.task.metrics import END_REASONS, METRICS


def mean_ci(values: np.ndarray) -> tuple[float, float]:
    """Mean and the half-width of its 95 % t confidence interval (0 for fewer than 2 values)."""
    n = len(values)
    mean = float(np.mean(values)) if n else math.nan
    if n < 2:
        return mean, 0.0
    sem = float(np.std(values, ddof=1)) / math.sqrt(n)
    return mean, float(stats.t.ppf(0.975, n - 1) * sem)


def summarize(episodes: pd.DataFrame) -> pd.DataFrame:
    """Means with 95 % confidence intervals per number of goals, over the episodes that did not
    end in an error (``scored``; none scored: no means)."""
    rows = []
    for k, group in episodes.groupby("num_goals", sort=True):
        scored = group[group["end_reason"] != "error"]
        row: dict[str, Any] = {"num_goals": int(k), "episodes": len(group), "scored": len(scored)}
        for m in METRICS:
            row[m], row[ci_column(m)] = mean_ci(scored[m].to_numpy(float))
        for reason in END_REASONS:
            row[f"ended_{reason}"] = int((group["end_reason"] == reason).sum())
        for reason in FAILURE_REASONS:
            row[failure_column(reason)] = int((group["failure"] == reason).sum())
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS))


def run_tables(rows: list[dict[str, Any]]) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """The episodes, timing and summary tables of a run's results rows, in episode file order."""
    df = pd.DataFrame(rows).sort_values("index", kind="stable")
    for column in (f.name for f in ROW if f.since and f.tables):  # lines of an older sgolam: unknown
        if column not in df:
            df[column] = float("nan")
    return df[list(EPISODE_COLUMNS)], df[list(TIMING_COLUMNS)], summarize(df)
