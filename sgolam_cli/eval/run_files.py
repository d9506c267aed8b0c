"""Reading a finished run folder (``sgolam eval --out DIR``): run.json, summary.csv, episodes.csv.

Every command that looks at finished runs (``leaderboard``, ``compare``) reads them here, so a
wrong path, a killed run or a folder written by an older version with fewer columns gets the
same message everywhere: the file, what is missing, and to re-run ``sgolam eval``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.reports import METRICS

RUN_FILE = "run.json"
SUMMARY_FILE = "summary.csv"
EPISODES_FILE = "episodes.csv"

SUMMARY_COLUMNS = ("num_goals", "episodes", *METRICS, *(f"{m}_ci" for m in METRICS))
EPISODE_KEY_COLUMNS = ("episode_id", "num_goals", *METRICS)  # what a comparison of runs needs
RERUN = "re-run `sgolam eval` with this version"


def _run_file(run_dir: Path, name: str) -> Path:
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(run_dir, "no such run folder", fix="give a folder written by `sgolam eval --out`")
    path = run_dir / name
    if not path.is_file():
        raise InputError(run_dir, f"not a finished run folder (no {name})",
                         fix="give a folder written by `sgolam eval --out`, or re-run it to the end")
    return path


def read_meta(run_dir: Path, required: tuple[str, ...] = ()) -> dict[str, Any]:
    """A run's run.json, with the keys in ``required`` checked to be present."""
    path = _run_file(run_dir, RUN_FILE)
    try:
        meta = json.loads(path.read_text())
    except (ValueError, OSError) as e:
        raise InputError(path, f"unreadable run file ({e})", fix=RERUN) from None
    if not isinstance(meta, dict):
        raise InputError(path, f"expected a JSON object, got {type(meta).__name__}", fix=RERUN)
    missing = [k for k in required if not meta.get(k)]
    if missing:
        raise InputError(path, f"missing fields {', '.join(missing)} (written by an older sgolam?)", fix=RERUN)
    return meta


def _read_table(run_dir: Path, name: str, needed: tuple[str, ...]) -> pd.DataFrame:
    path = _run_file(run_dir, name)
    try:
        df = pd.read_csv(path, dtype={"episode_id": str, "scene_id": str, "agent": str})
    except (ValueError, OSError) as e:  # pandas' parser and empty-file errors are ValueErrors
        raise InputError(path, f"unreadable table ({e})", fix=RERUN) from None
    missing = [c for c in needed if c not in df.columns]
    if missing:
        raise InputError(path, f"missing columns {', '.join(missing)} (written by an older sgolam?)", fix=RERUN)
    for col in needed:
        if col in ("episode_id", "scene_id", "agent"):
            continue
        bad = pd.to_numeric(df[col], errors="coerce").isna()
        if bad.any():
            row = int(bad.to_numpy().nonzero()[0][0])
            raise InputError(path, f"column {col} holds {df[col].iloc[row]!r}, not a number, "
                             f"in data row {row + 1}", fix=RERUN)
        df[col] = pd.to_numeric(df[col])
    return df


def read_summary(run_dir: Path) -> pd.DataFrame:
    """A run's summary.csv (one row per number of goals), checked for the columns this tool writes."""
    return _read_table(run_dir, SUMMARY_FILE, SUMMARY_COLUMNS)


def read_episodes(run_dir: Path) -> pd.DataFrame:
    """A run's episodes.csv, checked for the id, num_goals and metric columns and for unique ids."""
    df = _read_table(run_dir, EPISODES_FILE, EPISODE_KEY_COLUMNS)
    path = Path(run_dir) / EPISODES_FILE
    if df.empty:
        raise InputError(path, "holds no episodes", fix=RERUN)
    if df["episode_id"].isna().any():
        raise InputError(path, "an episode has an empty episode_id", fix=RERUN)
    dup = df["episode_id"][df["episode_id"].duplicated()]
    if len(dup):
        raise InputError(path, f"episode_id {dup.iloc[0]!r} appears more than once "
                         f"({len(dup)} repeated rows)", fix=RERUN)
    return df
