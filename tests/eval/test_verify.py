"""`sgolam verify`: every row recomputed from its stored actions, per episode and field; the
verified.json stamp, and the leaderboard's Verified column, which an edit after the check clears."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from sgolam_cli.eval.leaderboard import leaderboard
from sgolam_cli.eval.verify import verify_run
from sgolam_cli.eval.runfolder.stamp import STAMPED, VERIFIED_FILE, is_verified
from tests.eval.test_eval_at_scale import eval_args, sgolam


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("verify") / "run"
    r = sgolam(*eval_args(out, "--limit", "2", "--workers", "1"))
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture
def run(finished, tmp_path) -> Path:
    copy = tmp_path / "run"
    shutil.copytree(finished, copy)
    return copy


def lines(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines()]


def write_lines(run: Path, rows: list[dict]) -> None:
    (run / "results.jsonl").write_text("".join(json.dumps(r, sort_keys=True) + "\n" for r in rows))


def test_a_run_as_eval_wrote_it_verifies_and_is_stamped(run):
    r = sgolam("verify", str(run))
    assert r.returncode == 0, r.stderr
    assert "verified, every row follows from its stored actions (2 episodes" in r.stdout
    stamp = json.loads((run / VERIFIED_FILE).read_text())
    assert set(stamp["sha256"]) == set(STAMPED) and stamp["episodes"] == 2 and stamp["sgolam"]
    assert is_verified(run)
    assert leaderboard([run], fmt="markdown").splitlines()[2].endswith("| yes |")


def test_a_table_edited_after_the_check_is_no_longer_verified_and_fails_it(run):
    assert verify_run(run).mismatches == []
    episodes = pd.read_csv(run / "episodes.csv")
    episodes.loc[0, "success"] = 1
    episodes.to_csv(run / "episodes.csv", index=False)
    assert not is_verified(run)
    assert leaderboard([run]).splitlines()[1].rstrip().endswith("no")
    result = verify_run(run)
    assert f"episodes.csv {episodes.loc[0, 'episode_id']} success: 1 stored, 0 replayed" in result.mismatches
    assert not (run / VERIFIED_FILE).exists()


@pytest.mark.parametrize("field, value, says", [
    ("progress", 0.5, "progress: 0.5 stored, 0.0 replayed"),
    ("steps", 3, "steps: 3 stored"),
    ("end_reason", "success", "end_reason: 'success' stored"),
])
def test_an_edited_field_of_a_results_line_is_named(run, field, value, says):
    rows = lines(run)
    rows[1][field] = value
    write_lines(run, rows)
    mismatches = verify_run(run).mismatches
    assert any(m.startswith(f"{rows[1]['episode_id']} (results.jsonl line 2): {says}") for m in mismatches), mismatches


def test_actions_that_do_not_give_the_row_are_caught(run):
    rows = lines(run)
    rows[0]["actions"] += "1"  # one step more than the episode had
    rows[1]["actions"] = rows[1]["actions"][:-1] + "x"
    write_lines(run, rows)
    mismatches = verify_run(run).mismatches
    assert any("(results.jsonl line 1): actions:" in m for m in mismatches), mismatches
    assert any(m.startswith("results.jsonl line 2: actions is") for m in mismatches), mismatches


def test_lines_of_no_episode_of_the_run_and_missing_episodes_are_caught(run):
    rows = lines(run)
    write_lines(run, [rows[0], {**rows[0], "index": 99}])
    mismatches = verify_run(run).mismatches
    assert "results.jsonl line 2: index 99 is not in the run's selection" in mismatches
    assert "results.jsonl: 1 episodes, run.json selected 2" in mismatches
    assert f"episodes.csv: a row for {rows[1]['episode_id']}, which has no results line" in mismatches


def test_a_line_cut_by_a_killed_run_is_a_note_not_a_mismatch(run):
    with open(run / "results.jsonl", "a") as f:
        f.write('{"index": 1, "episo')
    result = verify_run(run)
    assert result.mismatches == [] and result.episodes == 2
    assert result.notes[0] == "results.jsonl line 3 is not a whole line (cut by a killed run?): skipped, as eval skips it"


def test_a_stamp_that_is_not_json_is_not_verified(run):
    (run / VERIFIED_FILE).write_text("[")
    assert not is_verified(run)


def test_a_run_written_before_the_scored_column_still_verifies_and_ranks_beside_a_new_one(run, tmp_path):
    older = tmp_path / "older"
    shutil.copytree(run, older)
    summary = pd.read_csv(older / "summary.csv").drop(columns=["scored"])
    summary.to_csv(older / "summary.csv", index=False)
    assert verify_run(older).mismatches == []
    table = leaderboard([older, run])
    rows = table.splitlines()[1:]
    assert len(rows) == 2 and all(" 2 " in r for r in rows)  # both ranked, the older one's 2 episodes as scored
