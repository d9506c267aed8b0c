"""Episodes that ended in an error have no score: the summary's means leave them out and say
over how many episodes they were taken, the leaderboard shows "scored/all", and a run where
every episode errored shows no metric table at all."""

from __future__ import annotations

import json
import math

from sgolam_cli.cli.runs import _print_summary
from sgolam_cli.cli.terminal import out
from sgolam_cli.eval.leaderboard import leaderboard_table
from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.runfolder.folder import read_summary, write_tables
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS
from tests.test_compare import episode_row


def errored(row: dict) -> dict:
    """The row of an episode whose agent raised: zeros that are no score."""
    return {**row, "success": 0, "progress": 0.0, "spl": 0.0, "ppl": 0.0, "goals_found": 0,
            "end_reason": "error", "failure": ""}


def run_folder(tmp_path, rows):
    write_tables(tmp_path, *run_tables(rows))
    (tmp_path / "run.json").write_text(json.dumps({"agent": "sgolam", "track": TRACKS[DEFAULT_TRACK].describe()}))
    return tmp_path


def test_the_means_leave_errored_episodes_out_and_count_them_apart():
    rows = [episode_row(0, 3, 3, 0.8), episode_row(1, 3, 3, 0.6), errored(episode_row(2, 3, 3, 0.7))]
    summary = run_tables(rows)[2].iloc[0]
    assert (summary["episodes"], summary["scored"], summary["ended_error"]) == (3, 2, 1)
    assert summary["success"] == 1.0  # not 2/3: the errored episode's zeros are no score
    assert math.isclose(summary["spl"], 0.7)


def test_the_printed_summary_has_a_scored_column_when_some_episodes_errored_and_is_whole_in_a_log(tmp_path):
    rows = [episode_row(0, 3, 3, 0.8), errored(episode_row(1, 3, 3, 0.7))]
    with out.capture() as printed:
        _print_summary(run_tables(rows)[2], tmp_path / "a-run-folder-with-a-long-name")
    text = printed.get()
    assert "scored" in text and "1.000±0.000" in text and "0.800±0.000" in text and "…" not in text


def test_the_leaderboard_shows_how_many_episodes_were_scored(tmp_path):
    rows = [episode_row(0, 3, 3, 0.8), errored(episode_row(1, 3, 3, 0.7))]
    table, _ = leaderboard_table([run_folder(tmp_path / "run", rows)])
    assert table["Episodes"].tolist() == ["1/2"]
    assert table["Success"].tolist() == ["100.0 ± 0.0"]


def test_a_run_where_every_episode_errored_has_no_means_and_no_table(tmp_path, capsys):
    rows = [errored(episode_row(i, 3, 3, 0.7)) for i in range(3)]
    folder = run_folder(tmp_path / "run", rows)
    summary = read_summary(folder)  # empty means read back as such, not as a broken file
    assert summary["scored"].tolist() == [0] and summary["success"].isna().all()
    table, _ = leaderboard_table([folder])
    assert table["Episodes"].tolist() == ["0/3"] and table["Success"].tolist() == ["-"]
    with out.capture() as printed:
        _print_summary(summary, folder)
    assert printed.get() == ""
    with out.capture() as printed:
        _print_summary(run_tables([episode_row(0, 3, 3, 0.8)])[2], folder)
    assert "0.800±0.000" in printed.get() and "scored" not in printed.get()  # none errored
