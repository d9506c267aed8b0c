"""Run reports, computed: the results line of a finished episode, and the tables of a run.

``episodes.csv`` holds only what the agent and the episodes determine, so the same run twice
gives byte-identical files that a regression diff can compare; wall-clock times, which vary
from run to run, go to ``timing.csv`` beside it. Each results line also carries the episode's
actions, from which ``sgolam show`` replays it. Where these go is ``run_folder``'s business.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from sgolam_cli.eval.runfolder.folder import EPISODE_COLUMNS, SUMMARY_COLUMNS, TIMING_COLUMNS, ci_column, failure_column
from sgolam_cli.eval.runner import EpisodeOutcome
from sgolam_cli.task.failures import FAILURE_REASONS, failure_reason
from sgolam_cli.task.metrics import END_REASONS, METRICS
from sgolam_cli.task.multion import EpisodeRecord


def goal_facts(record: EpisodeRecord) -> list[dict[str, Any]]:
    """Per goal, in order: the first step it was in view and within reach (as the current goal),
    the step FOUND found it, and for the goal of a wrong FOUND the geodesic distance then [m];
    None where there is none."""
    facts = []
    for j in range(record.num_goals):
        wrong = (record.wrong_found_distance if record.end_reason == "wrong_found" and j == len(record.found_steps)
                 and math.isfinite(record.wrong_found_distance) else None)
        facts.append({"first_seen_step": record.first_seen_steps[j], "first_near_step": record.first_near_steps[j],
                      "found_step": record.found_steps[j] if j < len(record.found_steps) else None,
                      "wrong_found_distance": None if wrong is None else round(wrong, 6)})
    return facts


def outcome_row(outcome: EpisodeOutcome, agent: str) -> dict[str, Any]:
    """One results line: the episodes.csv columns plus the file index, wall time, actions and
    the goals' facts (``goal_facts``).

    The actions (one digit per step, see ``runner.encode_actions``) are all ``sgolam show`` needs
    to replay the episode: the task is deterministic, so they give back the whole trajectory.
    """
    rec = outcome.record
    m = rec.metrics
    geodesic = float(sum(rec.legs))
    return {
        "index": outcome.index, "episode_id": rec.episode_id, "scene_id": rec.scene_id, "agent": agent,
        "num_goals": rec.num_goals, "success": int(m.success), "progress": round(m.progress, 6),
        "spl": round(m.spl, 6), "ppl": round(m.ppl, 6), "steps": rec.steps,
        "path_length": round(rec.path_length, 6), "geodesic_distance": round(geodesic, 6),
        "goals_found": len(rec.found_at), "end_reason": rec.end_reason, "failure": failure_reason(rec),
        "collisions": rec.collisions,
        "geodesic_euclidean_ratio": round(geodesic / rec.euclidean_distance, 6) if rec.euclidean_distance else 0.0,
        "wall_time_s": round(outcome.wall_time_s, 4),
        "cpu_time_s": round(outcome.cpu_time_s, 4),
        "actions": outcome.actions,
        "goals": goal_facts(rec),
    }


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
    for column in ("cpu_time_s", "failure"):  # lines of a run started by an older sgolam: unknown
        if column not in df:
            df[column] = float("nan")
    return df[list(EPISODE_COLUMNS)], df[list(TIMING_COLUMNS)], summarize(df)
