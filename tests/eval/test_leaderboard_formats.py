"""`sgolam leaderboard --format csv|json|latex`: the numbers of summary.csv, with their 95 %
half-widths, read back exactly from CSV and JSON; a LaTeX tabular whose users' strings are text;
and the text and markdown tables as they always were."""

from __future__ import annotations

import csv
import io
import json
import re
import shutil

import pandas as pd
import pytest

from sgolam_cli.eval.leaderboard import leaderboard
from sgolam_cli.eval.runfolder.folder import read_summary
from sgolam_cli.shown_text import latex_literal, spreadsheet_text
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS
from tests.eval.test_errored_episodes import errored, run_folder
from tests.test_cli_exit_codes import sgolam
from tests.test_compare import episode_row

TRACK = TRACKS[DEFAULT_TRACK].describe()
METRIC_COLUMNS = ["progress", "progress_ci", "ppl", "ppl_ci", "spl", "spl_ci", "success", "success_ci"]


@pytest.fixture
def runs(tmp_path):
    """Two runs of 2-ON and 3-ON episodes whose intervals are not 0, and one whose every episode
    errored (no score), its agent privileged."""
    good = [episode_row(i, 2 + i % 2, found, eff) for i, (found, eff) in
            enumerate([(2, 0.9), (3, 0.8), (1, 0.7), (3, 0.5), (2, 0.6), (0, 0.4)])]
    worse = [episode_row(i, 2 + i % 2, found, eff) for i, (found, eff) in
             enumerate([(0, 0.9), (3, 0.3), (1, 0.7), (1, 0.5), (2, 0.2), (0, 0.4)])]
    folders = [run_folder(tmp_path / "good", good), run_folder(tmp_path / "worse", worse),
               run_folder(tmp_path / "broken", [errored(row) for row in good[:2]])]
    (folders[2] / "run.json").write_text(json.dumps({"agent": "oracle", "privileged": True, "track": TRACK}))
    return folders


def test_csv_holds_each_metric_and_its_half_width_as_summary_csv_does(runs):
    rows = list(csv.DictReader(io.StringIO(leaderboard(runs, fmt="csv", failures=True))))
    assert [(r["run"], r["num_goals"]) for r in rows] == [("good", "2"), ("worse", "2"), ("broken", "2"),
                                                          ("good", "3"), ("worse", "3"), ("broken", "3")]
    for row in rows:
        summary = read_summary(runs[["good", "worse", "broken"].index(row["run"])]).set_index("num_goals")
        stored = summary.loc[int(row["num_goals"])]
        for column in METRIC_COLUMNS:  # exactly the stored float, or empty where summary.csv has none
            assert row[column] == ("" if pd.isna(stored[column]) else repr(float(stored[column])))
        assert (row["run"] == "broken") == (row["success"] == "")  # nothing scored: no mean
        assert (row["episodes"], row["scored"]) == (str(int(stored["episodes"])), str(int(stored["scored"])))
    assert float(rows[0]["success_ci"]) > 0 and rows[0]["failure_exploring"] == "1"
    assert {(r["run"], r["privileged"], r["verified"]) for r in rows} >= {("broken", "true", "false"),
                                                                          ("good", "false", "false")}


def test_json_numbers_are_numbers_and_no_score_is_null(runs):
    doc = json.loads(leaderboard(runs, sort="success", fmt="json"))
    good, _, broken = doc["rows"][:3]
    summary = read_summary(runs[0]).set_index("num_goals").loc[2]
    assert good["run"] == "good" and good["num_goals"] == 2 and good["episodes"] == 3
    for column in METRIC_COLUMNS:
        assert type(good[column]) is float and good[column] == summary[column]
    assert [broken[m] for m in ("progress", "ppl", "spl", "success")] == [None] * 4  # no episode scored
    assert good["success_ci"] > 0 and broken["scored"] == 0 and broken["privileged"] is True
    assert "failure_stuck" not in good  # only with --failures
    assert doc["notes"] and doc["notes"][0].startswith("(privileged): ")


def test_csv_cells_of_users_strings_are_one_line_text_to_a_spreadsheet(runs, tmp_path):
    named = shutil.copytree(runs[0], tmp_path / "=HYPERLINK(x)\nfake,row")
    text = leaderboard([named], fmt="csv")
    assert len(text.splitlines()) == 3  # the header and one row per k
    assert next(csv.DictReader(io.StringIO(text)))["run"] == "'=HYPERLINK(x)\\nfake,row"
    assert [spreadsheet_text(s) for s in ("-1+1", "@a", "+a", "a=b", "")] == ["'-1+1", "'@a", "'+a", "a=b", ""]


def test_latex_escapes_every_special_character_of_a_users_string(runs, tmp_path):
    special = "a&%$#_{}~^\\b"
    named = shutil.copytree(runs[0], tmp_path / special)
    (named / "run.json").write_text(json.dumps({"agent": "x<y>|z\n\\textbf{bold}", "track": TRACK}))
    escaped = r"a\&\%\$\#\_\{\}\textasciitilde{}\textasciicircum{}\textbackslash{}b"
    assert latex_literal(special) == escaped
    lines = leaderboard([named, runs[1]], fmt="latex", failures=True).splitlines()
    assert lines[0] == r"\begin{tabular}{llllrrrrrrrrrrrrl}" and lines[1] == r"\hline"
    assert r"never\_seen & seen\_not\_approached" in lines[2]
    body = [line for line in lines if line.endswith(r" \\")][1:]
    assert len(body) == 4 and lines[-1] == r"\end{tabular}"
    ours = [line for line in body if line.startswith(escaped + " & ")]
    assert len(ours) == 2
    assert (r" & x\textless{}y\textgreater{}\textbar{}z\textbackslash{}n\textbackslash{}textbf\{bold\} & "
            in ours[0])
    for line in body:  # every unescaped & is a cell boundary of ours (17 cells), and nothing else is special
        bare = re.sub(r"\$\\pm\$|\\text\w+\{\}|\\[&%$#_{}]", "", line.removesuffix(r" \\"))
        assert bare.count("&") == 16 and not re.search(r"[%$#_{}~^\\]", bare), bare


def test_latex_metric_cells_are_percent_with_plus_minus_and_a_dash_for_no_score(runs):
    lines = leaderboard(runs, fmt="latex").splitlines()
    good = next(line for line in lines if line.startswith("good & ") and " & 2-ON & " in line)
    progress = read_summary(runs[0]).set_index("num_goals").loc[2, ["progress", "progress_ci"]]
    assert f" & {100 * progress['progress']:.1f} $\\pm$ {100 * progress['progress_ci']:.1f} & " in good
    broken = next(line for line in lines if line.startswith("broken & "))
    assert r"oracle (privileged) & 2-ON & 0/1 & -- & -- & -- & -- & no \\" in broken
    assert lines[-1].startswith("(privileged): a privileged agent")


def test_text_and_markdown_tables_are_as_before(runs):
    """What the leaderboard printed before csv, latex and json came, byte for byte."""
    assert leaderboard(runs[:2], fmt="markdown") == (
        "| Run | Track | Agent | k | Episodes | Progress | PPL | SPL | Success | Verified |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
        "| good | multion2021 | sgolam | 2-ON | 3 | 83.3 ± 71.7 | 61.7 ± 68.4 | 50.0 ± 113.8 | 66.7 ± 143.4 | no |\n"
        "| worse | multion2021 | sgolam | 2-ON | 3 | 50.0 ± 124.2 | 18.3 ± 43.6 | 6.7 ± 28.7 | 33.3 ± 143.4 | no |\n"
        "| good | multion2021 | sgolam | 3-ON | 3 | 66.7 ± 143.4 | 43.3 ± 100.4 | 43.3 ± 100.4 | 66.7 ± 143.4 | no |\n"
        "| worse | multion2021 | sgolam | 3-ON | 3 | 44.4 ± 126.5 | 15.6 ± 37.3 | 10.0 ± 43.0 | 33.3 ± 143.4 | no |")
    assert leaderboard(runs[2:], fmt="text") == (
        "   Run       Track               Agent    k Episodes Progress PPL SPL Success Verified\n"
        "broken multion2021 oracle (privileged) 2-ON      0/1        -   -   -       -       no\n"
        "broken multion2021 oracle (privileged) 3-ON      0/1        -   -   -       -       no\n\n"
        "(privileged): a privileged agent reads the task's ground truth (its true pose, exact geodesics), not only "
        "its observations: rank it apart from the others")


@pytest.mark.parametrize("meta", [{"track": TRACKS["multion2021-goal-list"].describe()},
                                  {"track": {k: v for k, v in TRACK.items() if k != "goal_sensor"}}, {}],
                         ids=["goal-list track", "older track record", "older run without a track"])
def test_a_run_handed_the_goal_list_is_marked_in_every_format(runs, meta):
    (runs[0] / "run.json").write_text(json.dumps({"agent": "sgolam", **meta}))
    text = leaderboard(runs[:2])
    assert "sgolam (goal list)" in text and text.count("(goal list)") == 3  # its two rows and the note
    assert "\n\n(goal list): the agent was handed every goal in visiting order" in text
    rows = list(csv.DictReader(io.StringIO(leaderboard(runs[:2], fmt="csv"))))
    assert {(r["run"], r["goal_list"]) for r in rows} == {("good", "true"), ("worse", "false")}
    doc = json.loads(leaderboard(runs[:2], fmt="json"))
    assert {r["run"]: r["goal_list"] for r in doc["rows"]} == {"good": True, "worse": False}
    assert any(note.startswith("(goal list): ") for note in doc["notes"])


def test_an_unknown_format_is_one_line_naming_the_five(runs, monkeypatch, capsys):
    code, printed, err = sgolam(monkeypatch, capsys, "leaderboard", str(runs[0]), "--format", "xlsx")
    assert code == 2 and printed == "" and err.count("\n") == 1
    assert "unknown format 'xlsx'" in err and "text, markdown, csv, latex or json" in err
