"""The challenge-style table of several runs: Progress, PPL, SPL, Success per track and number of
goals (runs of different tracks, task/tracks.py, never rank in one group: their rules differ).

A run whose agent took the task's ground truth (the oracle) is marked ``(privileged)`` after its
agent's name, with a footnote, so that it never ranks beside honest runs unmarked; one whose
agent was handed the goal list and our ids (the goal-list track, or a run of an older sgolam)
is marked ``(goal list)`` so. The Verified
column says whether `sgolam verify` recomputed the run's rows from its stored actions and its
files are unchanged since (``verify_stamp.is_verified``). With ``failures``, the episodes that
failed for each reason (``task.failures``) stand beside the metrics; a run of an older sgolam,
which did not record them, shows ``?``. The formats are written by ``leaderboard_formats``:
cells in % for text, markdown and LaTeX, numbers as summary.csv holds them for CSV and JSON.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.leaderboard_formats import Row, as_csv, as_json, as_latex, as_markdown, as_text
from sgolam_cli.eval.runfolder.folder import (ci_column, failure_column, is_goal_list_run, is_privileged_run,
                                              is_unsandboxed_run, read_meta, read_summary, recorded_track)
from sgolam_cli.eval.runfolder.stamp import is_verified
from sgolam_cli.shown_text import latex_literal, one_line
from sgolam_cli.task.failures import FAILURE_REASONS
from sgolam_cli.task.metrics import CHALLENGE_ORDER, METRIC_NAMES, metric_key

FORMATS = ("text", "markdown", "csv", "latex", "json")
UNSANDBOXED_NOTE = ("the plug-in ran as the user, outside the sandbox (--no-sandbox, or none on its machine): "
                    "it could read other runs and the evaluator's processes")
PRIVILEGED_NOTE = ("a privileged agent reads the task's ground truth (its true pose, exact geodesics), "
                   "not only its observations: rank it apart from the others")
GOAL_LIST_NOTE = ("the agent was handed every goal in visiting order and our category ids (the goal-list track, "
                  "or a run of an older sgolam), where MultiON's agents get the current goal only: rank it apart")
MARKS = {"privileged": ("privileged", PRIVILEGED_NOTE), "unsandboxed": ("unsandboxed", UNSANDBOXED_NOTE),
         "goal_list": ("goal list", GOAL_LIST_NOTE)}  # a row's flag: its mark after the agent's name, its note


def read_run(run_dir: Path) -> pd.DataFrame:
    """A run's summary rows with the agent's name, its track, its marks (MARKS: whether it was
    privileged, unsandboxed, handed the goal list) and whether it is verified (``verify_stamp``),
    checked for the columns this tool writes."""
    df = read_summary(run_dir)
    meta = read_meta(run_dir)
    df.insert(0, "run", Path(run_dir).name)
    df.insert(1, "agent", meta.get("agent", Path(run_dir).name))
    df.insert(2, "privileged", is_privileged_run(meta))
    df.insert(3, "unsandboxed", is_unsandboxed_run(meta))
    df.insert(4, "verified", is_verified(run_dir))
    df.insert(5, "track", recorded_track(meta)["name"])
    df.insert(6, "goal_list", is_goal_list_run(meta))
    return df


def ranked_runs(run_dirs: list[Path], sort: str = "ppl") -> pd.DataFrame:
    """Every run's summary rows, best first by the sort metric within each track and k."""
    sort = metric_key(sort, "--sort")
    df = pd.concat([read_run(Path(d)) for d in run_dirs], ignore_index=True)
    return df.sort_values(["track", "num_goals", sort], ascending=[True, True, False], kind="stable")


def footnotes(df: pd.DataFrame) -> list[str]:
    """The notes that the marks of these rows need (MARKS)."""
    return [f"({mark}): {note}" for flag, (mark, note) in MARKS.items() if df[flag].any()]


def leaderboard_table(run_dirs: list[Path], sort: str = "ppl", failures: bool = False) -> tuple[pd.DataFrame, list[str]]:
    """The table's cells as text (metrics in % with their 95 % half-widths; with ``failures``, a
    count column per failure reason after the metrics), best first by the sort metric within each
    track and k, and the footnotes its marks need (MARKS)."""
    df = ranked_runs(run_dirs, sort)
    return _cells(df, failures), footnotes(df)


def _cells(df: pd.DataFrame, failures: bool, literal: Callable[[object], str] = one_line, plus_minus: str = "±",
           missing: str = "-") -> pd.DataFrame:
    """The table's cells, users' strings shown by ``literal``, a metric as "mean ± half-width"."""
    agents = df["agent"]
    for flag, (mark, _) in MARKS.items():
        agents = agents.where(~df[flag], agents + f" ({mark})")
    table = pd.DataFrame({"Run": df["run"].map(literal), "Track": df["track"].map(literal),
                          "Agent": agents.map(literal),
                          "k": df["num_goals"].map(lambda k: f"{k}-ON"),
                          "Episodes": [str(n) if s == n else f"{s}/{n}"
                                       for s, n in zip(_scored(df), map(int, df["episodes"]))]})
    for m in CHALLENGE_ORDER:
        table[METRIC_NAMES[m]] = [missing if pd.isna(v) else f"{100 * v:.1f} {plus_minus} {100 * c:.1f}"
                                  for v, c in zip(df[m], df[ci_column(m)])]
    if failures:
        for reason in FAILURE_REASONS:
            table[reason] = ["?" if n is None else str(n) for n in _counts(df, reason)]
    table["Verified"] = df["verified"].map({True: "yes", False: "no"})
    return table.reset_index(drop=True)


def _scored(df: pd.DataFrame) -> list[int]:
    """A row's episodes that have a score (an older run, without the column: all of them)."""
    scored = df["scored"].fillna(df["episodes"]) if "scored" in df else df["episodes"]
    return [int(n) for n in scored]


def _counts(df: pd.DataFrame, reason: str) -> list[int | None]:
    """The episodes that failed for a reason, per row; None where the run did not record it."""
    counts = df.get(failure_column(reason), pd.Series(float("nan"), index=df.index))
    return [None if pd.isna(n) else int(n) for n in counts]


def leaderboard_rows(df: pd.DataFrame, failures: bool) -> tuple[list[str], list[Row]]:
    """The columns and the rows of the table as numbers: each metric and its 95 % half-width as
    summary.csv holds them (fractions of 1), None where no episode was scored or no count kept."""
    columns: dict[str, list] = {name: list(map(kind, df[name])) for name, kind in (
        ("run", str), ("track", str), ("agent", str), ("privileged", bool), ("unsandboxed", bool),
        ("goal_list", bool), ("num_goals", int), ("episodes", int))}
    columns["scored"] = _scored(df)
    for column in (c for m in CHALLENGE_ORDER for c in (m, ci_column(m))):
        columns[column] = [None if pd.isna(v) else float(v) for v in df[column]]
    if failures:
        columns |= {failure_column(reason): _counts(df, reason) for reason in FAILURE_REASONS}
    columns["verified"] = list(map(bool, df["verified"]))
    return list(columns), [dict(zip(columns, values)) for values in zip(*columns.values())]


def leaderboard(run_dirs: list[Path], sort: str = "ppl", fmt: str = "text", failures: bool = False) -> str:
    """The table in a format of ``FORMATS``, best first by the sort metric within each track and
    k; with ``failures``, a count column per failure reason after the metrics."""
    if fmt not in FORMATS:
        raise InputError("--format", f"unknown format {fmt!r}", fix=f"use {', '.join(FORMATS[:-1])} or {FORMATS[-1]}")
    df = ranked_runs(run_dirs, sort)
    notes = footnotes(df)
    if fmt in ("csv", "json"):
        columns, rows = leaderboard_rows(df, failures)
        return as_csv(columns, rows) if fmt == "csv" else as_json(rows, notes)
    if fmt == "latex":
        table = _cells(df, failures, literal=latex_literal, plus_minus=r"$\pm$", missing="--")
        return as_latex(table, {"Episodes", *METRIC_NAMES.values(), *(FAILURE_REASONS if failures else ())}, notes)
    return (as_markdown if fmt == "markdown" else as_text)(_cells(df, failures), notes)
