"""A results line's fields are defined once (``schema.ROW``): the worker makes its row from them,
the tables take their columns and read-back types from them, and the checks are theirs; what
comes back from a worker is that row, never the record with its trajectory."""

from __future__ import annotations

import json
import pickle
from pathlib import Path

import pandas as pd

from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.runfolder.folder import EPISODE_COLUMNS, TIMING_COLUMNS, read_episodes, write_tables
from sgolam_cli.eval.runfolder.schema import EPISODES, ROW, TIMING, row_problem
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec, crashed_outcome
from sgolam_cli.task.multion import TaskConfig
from sgolam_cli.world.dataset.episodes import load_episodes

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"
EPISODES_OF_MINIVAL = load_episodes(REPO / "episodes" / "minival.json", SCENES).episodes


def random_row(steps: int = 300) -> tuple[object, dict]:
    runner = EpisodeRunner(RunSpec(SCENES, "random", task_config=TaskConfig(max_steps=steps)), render=False)
    try:
        outcome = runner.run(1, EPISODES_OF_MINIVAL[1])
    finally:
        runner.close()
    return outcome, outcome.row


def test_a_workers_row_holds_every_field_and_passes_its_checks():
    outcome, row = random_row()
    assert list(row) == [f.name for f in ROW]
    assert row_problem(row, dict(enumerate(EPISODES_OF_MINIVAL))) is None
    assert row["failure"] in ("never_seen", "seen_not_approached", "approached_no_found", "stuck", "exploring")
    assert row["agent"] == "random" and len(row["actions"]) == row["steps"] == 300


def test_what_crosses_the_pipe_is_the_row_not_the_trajectory():
    """300 steps of trajectory (three floats each) would more than double the pickled outcome."""
    outcome, row = random_row()
    assert not hasattr(outcome, "record")
    assert len(pickle.dumps(outcome)) < 1.5 * len(json.dumps(row))


def test_a_crashed_workers_row_is_an_error_row_of_its_agent():
    row = crashed_outcome(3, EPISODES_OF_MINIVAL[3], "oracle", "the worker process died").row
    assert row_problem(row) is None
    assert (row["index"], row["agent"], row["end_reason"], row["failure"]) == (3, "oracle", "error", "error")


def test_the_tables_columns_and_types_are_the_fields(tmp_path):
    assert EPISODE_COLUMNS == tuple(f.name for f in ROW if EPISODES in f.tables)
    assert TIMING_COLUMNS == tuple(f.name for f in ROW if TIMING in f.tables)
    _, row = random_row(50)
    write_tables(tmp_path, *run_tables([row]))
    assert list(pd.read_csv(tmp_path / "timing.csv").columns) == list(TIMING_COLUMNS)
    back = read_episodes(tmp_path).iloc[0]
    for f in ROW:
        if EPISODES in f.tables:
            assert isinstance(back[f.name], str) == (f.dtype is str), f.name
            assert back[f.name] == row[f.name], f.name
