"""Run reports: episodes.csv (deterministic), timing.csv (wall clock), summary.csv, run.json.

``episodes.csv`` holds only what the agent and the episodes determine, so the same run twice
gives byte-identical files that a regression diff can compare; wall-clock times, which vary
from run to run, go to ``timing.csv`` beside it. While a run goes on, every finished episode is
appended to ``results.jsonl`` at once (one flushed line each), so a killed run keeps whole rows;
each line also carries the episode's actions, from which ``sgolam show`` replays it.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from sgolam_cli.eval.runner import EpisodeOutcome
from sgolam_cli.task.metrics import END_REASONS

EPISODE_COLUMNS = [
    "episode_id", "scene_id", "agent", "num_goals", "success", "progress", "spl", "ppl", "steps",
    "path_length", "geodesic_distance", "goals_found", "end_reason", "collisions",
    "geodesic_euclidean_ratio",
]
METRICS = ("success", "progress", "spl", "ppl")
RESULTS_FILE = "results.jsonl"


def outcome_row(outcome: EpisodeOutcome, agent: str) -> dict[str, Any]:
    """One results line: the episodes.csv columns plus the file index, wall time and actions.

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
        "goals_found": len(rec.found_at), "end_reason": rec.end_reason, "collisions": rec.collisions,
        "geodesic_euclidean_ratio": round(geodesic / rec.euclidean_distance, 6) if rec.euclidean_distance else 0.0,
        "wall_time_s": round(outcome.wall_time_s, 4),
        "cpu_time_s": round(outcome.cpu_time_s, 4),
        "actions": outcome.actions,
    }


class ResultsLog:
    """Append-only log of finished episodes: one JSON line each, flushed and synced."""

    def __init__(self, out_dir: Path):
        self.path = out_dir / RESULTS_FILE
        self.errors = out_dir / "errors.log"

    def append(self, row: dict[str, Any], error: str = "") -> None:
        line = json.dumps(row, sort_keys=True) + "\n"
        with open(self.path, "a+b") as f:
            if f.tell() > 0:  # a line cut by a crash must not swallow the next one
                f.seek(-1, os.SEEK_END)
                if f.read(1) != b"\n":
                    line = "\n" + line
            f.write(line.encode())
            f.flush()
            os.fsync(f.fileno())
        if error:
            with open(self.errors, "a") as f:
                f.write(f"--- {row['episode_id']} ({row['scene_id']})\n{error}\n")

    def rows(self) -> list[dict[str, Any]]:
        """Every whole line written so far, once per episode (a line cut by a crash is dropped)."""
        if not self.path.exists():
            return []
        rows: dict[int, dict[str, Any]] = {}
        for line in self.path.read_text().splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue
            rows.setdefault(row["index"], row)
        return list(rows.values())


def mean_ci(values: np.ndarray) -> tuple[float, float]:
    """Mean and the half-width of its 95 % t confidence interval (0 for fewer than 2 values)."""
    n = len(values)
    mean = float(np.mean(values)) if n else math.nan
    if n < 2:
        return mean, 0.0
    sem = float(np.std(values, ddof=1)) / math.sqrt(n)
    return mean, float(stats.t.ppf(0.975, n - 1) * sem)


def summarize(episodes: pd.DataFrame) -> pd.DataFrame:
    """Means with 95 % confidence intervals per number of goals."""
    rows = []
    for k, group in episodes.groupby("num_goals", sort=True):
        row: dict[str, Any] = {"num_goals": int(k), "episodes": len(group)}
        for m in METRICS:
            row[m], row[f"{m}_ci"] = mean_ci(group[m].to_numpy(float))
        for reason in END_REASONS:
            row[f"ended_{reason}"] = int((group["end_reason"] == reason).sum())
        rows.append(row)
    cols = ["num_goals", "episodes", *METRICS, *(f"{m}_ci" for m in METRICS), *(f"ended_{r}" for r in END_REASONS)]
    return pd.DataFrame(rows, columns=cols)


def write_tables(out_dir: Path, rows: list[dict[str, Any]]) -> pd.DataFrame:
    """Write episodes.csv, timing.csv and summary.csv from results rows; returns the summary."""
    df = pd.DataFrame(rows).sort_values("index", kind="stable")
    df[EPISODE_COLUMNS].to_csv(out_dir / "episodes.csv", index=False, float_format="%.6f", lineterminator="\n")
    if "cpu_time_s" not in df:  # lines of a run started by an older sgolam
        df["cpu_time_s"] = float("nan")
    df[["episode_id", "wall_time_s", "cpu_time_s", "steps"]].to_csv(out_dir / "timing.csv", index=False,
                                                                    lineterminator="\n")
    summary = summarize(df)
    summary.to_csv(out_dir / "summary.csv", index=False, float_format="%.6f", lineterminator="\n")
    return summary
