"""The challenge-style table of several runs: Progress, PPL, SPL, Success per track and number of
goals (runs of different tracks, task/tracks.py, never rank in one group: their rules differ).

A run whose agent took the task's ground truth (the oracle) is marked ``(privileged)`` after its
agent's name, with a footnote, so that it never ranks beside honest runs unmarked. The Verified
column says whether `sgolam verify` recomputed the run's rows from its stored actions and its
files are unchanged since (``verify_stamp.is_verified``). With ``failures``, the episodes that
failed for each reason (``task.failures``) stand beside the metrics; a run of an older sgolam,
which did not record them, shows ``?``.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder.folder import (ci_column, failure_column, is_privileged_run, is_unsandboxed_run, read_meta,
                                        read_summary, recorded_track)
from sgolam_cli.eval.runfolder.stamp import is_verified
from sgolam_cli.shown_text import markdown_literal, one_line
from sgolam_cli.task.failures import FAILURE_REASONS
from sgolam_cli.task.metrics import CHALLENGE_ORDER, METRIC_NAMES, metric_key

UNSANDBOXED_NOTE = ("the plug-in ran as the user, outside the sandbox (--no-sandbox, or none on its machine): "
                    "it could read other runs and the evaluator's processes")
PRIVILEGED_NOTE = ("a privileged agent reads the task's ground truth (its true pose, exact geodesics), "
                   "not only its observations: rank it apart from the others")


def read_run(run_dir: Path) -> pd.DataFrame:
    """A run's summary rows with the agent's name, its track, whether it was privileged and whether
    it is verified (``verify_stamp``), checked for the columns this tool writes."""
    df = read_summary(run_dir)
    meta = read_meta(run_dir)
    df.insert(0, "run", Path(run_dir).name)
    df.insert(1, "agent", meta.get("agent", Path(run_dir).name))
    df.insert(2, "privileged", is_privileged_run(meta))
    df.insert(3, "unsandboxed", is_unsandboxed_run(meta))
    df.insert(4, "verified", is_verified(run_dir))
    df.insert(5, "track", recorded_track(meta)["name"])
    return df


def leaderboard_table(run_dirs: list[Path], sort: str = "ppl", failures: bool = False) -> tuple[pd.DataFrame, list[str]]:
    """The table's cells as text (metrics in % with their 95 % half-widths; with ``failures``, a
    count column per failure reason after the metrics), best first by the sort metric within each
    track and k, and the footnotes its marks need (privileged, unsandboxed)."""
    sort = metric_key(sort, "--sort")
    df = pd.concat([read_run(Path(d)) for d in run_dirs], ignore_index=True)
    df = df.sort_values(["track", "num_goals", sort], ascending=[True, True, False], kind="stable")
    agents = df["agent"].where(~df["privileged"], df["agent"] + " (privileged)")
    agents = agents.where(~df["unsandboxed"], agents + " (unsandboxed)")
    table = pd.DataFrame({"Run": df["run"].map(one_line), "Track": df["track"].map(one_line),
                          "Agent": agents.map(one_line),
                          "k": df["num_goals"].map(lambda k: f"{k}-ON"),
                          "Episodes": _episodes_cells(df)})
    for m in CHALLENGE_ORDER:
        table[METRIC_NAMES[m]] = ["-" if pd.isna(v) else f"{100 * v:.1f} ± {100 * c:.1f}"
                                  for v, c in zip(df[m], df[ci_column(m)])]
    if failures:
        for reason in FAILURE_REASONS:
            counts = df.get(failure_column(reason), pd.Series(float("nan"), index=df.index))
            table[reason] = ["?" if pd.isna(n) else str(int(n)) for n in counts]
    table["Verified"] = df["verified"].map({True: "yes", False: "no"})
    notes = [f"({mark}): {note}" for mark, note, flags in (("privileged", PRIVILEGED_NOTE, df["privileged"]),
                                                           ("unsandboxed", UNSANDBOXED_NOTE, df["unsandboxed"]))
             if flags.any()]
    return table.reset_index(drop=True), notes


def _episodes_cells(df: pd.DataFrame) -> list[str]:
    """A run's episodes, as "scored/all" where some ended in an error (the means leave them out)."""
    scored = df["scored"].fillna(df["episodes"]) if "scored" in df else df["episodes"]  # an older run: all
    return [str(int(n)) if s == n else f"{int(s)}/{int(n)}" for s, n in zip(scored, df["episodes"])]


def leaderboard(run_dirs: list[Path], sort: str = "ppl", fmt: str = "text", failures: bool = False) -> str:
    """The table as text or markdown, metrics in %, best first by the sort metric within each track
    and k; with ``failures``, a count column per failure reason after the metrics."""
    if fmt not in ("text", "markdown"):
        raise InputError("--format", f"unknown format {fmt!r}", fix="use text or markdown")
    table, notes = leaderboard_table(run_dirs, sort, failures)
    if fmt == "markdown":
        head = "| " + " | ".join(table.columns) + " |"
        rule = "| " + " | ".join("---" for _ in table.columns) + " |"
        body = ["| " + " | ".join(map(markdown_literal, row)) + " |" for row in table.itertuples(index=False)]
        text = "\n".join([head, rule, *body])
    else:
        text = table.to_string(index=False)
    for note in notes:  # each after a blank line, which ends a markdown table
        text += f"\n\n{note}"
    return text
