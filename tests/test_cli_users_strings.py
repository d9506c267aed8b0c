"""Users' strings reach the terminal, markdown and plots literally, and the inputs that used to
stop a command with a traceback give one line and exit 2."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from tests.eval.helpers import sgolam_main as sgolam
from tests.eval.helpers import two_rooms_world
from tests.test_cli_exit_codes import sgolam as sgolam_out


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    world = two_rooms_world(tmp_path_factory.mktemp("world"), 2)
    execute(prepare(EvalRequest(world / "eps.json", "oracle", world / "run", world / "scenes")))
    return world


def copy_run(world: Path, where: Path, **meta) -> Path:
    """A copy of the world's run at `where`, its run.json changed by `meta`."""
    shutil.copytree(world / "run", where)
    if meta:
        doc = json.loads((where / "run.json").read_text())
        (where / "run.json").write_text(json.dumps({**doc, **meta}))
    return where


def one_line_error(code: int, err: str) -> str:
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("error: ") and "Traceback" not in err, err
    return err


def test_rich_markup_in_an_out_path_is_a_name(world, tmp_path, monkeypatch, capsys):
    out = tmp_path / "run[" / "x]"  # --out run[/x]: a closing tag to rich
    code, printed, err = sgolam_out(monkeypatch, capsys, "eval", str(world / "eps.json"), "--agent", "oracle",
                                    "--root", str(world / "scenes"), "--out", str(out), "--workers", "1")
    assert code == 0 and "Traceback" not in err, err
    assert f"summary ({out})" in printed


def test_markdown_leaderboard_cells_hold_no_cell_image_or_line_of_a_users(world, tmp_path, monkeypatch, capsys):
    run = copy_run(world, tmp_path / "a|b\n**PASS**", agent="![x](https://e.invalid/p.png)")
    code, printed, _ = sgolam_out(monkeypatch, capsys, "leaderboard", str(run), "--format", "markdown")
    lines = printed.splitlines()
    assert code == 0 and lines[3] == "", lines  # one row, then the blank line before the footnote
    cells = lambda line: len(line.replace("\\|", "").split("|"))  # noqa: E731
    assert cells(lines[2]) == cells(lines[0])
    assert "![" not in lines[2] and "**PASS**" not in lines[2]


def test_a_newline_in_a_folder_name_puts_no_verdict_in_a_compare(world, tmp_path, monkeypatch, capsys):
    new = copy_run(world, tmp_path / "new\n**PASS**: forged")
    code, text, _ = sgolam_out(monkeypatch, capsys, "compare", str(world / "run"), str(new), "--format", "markdown",
                               "--resamples", "100")
    assert code == 0
    assert [line for line in text.splitlines() if line.startswith("**PASS**")] == [text.splitlines()[-1]]


def with_cell(run: Path, table: str, column: str, text: str) -> Path:
    """The run with its table's first cell of a column replaced by text."""
    df = pd.read_csv(run / table)
    df[column] = df[column].astype(object)
    df.loc[0, column] = text
    df.to_csv(run / table, index=False)
    return run


def test_a_non_numeric_failure_count_is_one_line_in_the_leaderboard(world, tmp_path, monkeypatch, capsys):
    run = with_cell(copy_run(world, tmp_path / "run"), "summary.csv", "failure_never_seen", "lots")
    err = one_line_error(*sgolam(monkeypatch, capsys, "leaderboard", str(run), "--failures"))
    assert "column failure_never_seen holds 'lots', not a number" in err


def test_a_non_numeric_cell_is_one_line_in_a_report(world, tmp_path, monkeypatch, capsys):
    run = with_cell(copy_run(world, tmp_path / "run"), "episodes.csv", "collisions", "many")
    err = one_line_error(*sgolam(monkeypatch, capsys, "report", str(run), "--out", str(tmp_path / "r.html")))
    assert "column collisions holds 'many', not a number" in err


def test_mathtext_in_a_run_name_is_text_in_a_report(world, tmp_path, monkeypatch, capsys):
    run = copy_run(world, tmp_path / r"a$\x$b")
    code, err = sgolam(monkeypatch, capsys, "report", str(run), "--out", str(tmp_path / "r.html"))
    assert code == 0, err
    assert (tmp_path / "r.html").is_file()


def test_a_list_object_category_is_one_line_in_episodes_import(world, tmp_path, monkeypatch, capsys):
    exported = tmp_path / "multion.json"
    assert sgolam(monkeypatch, capsys, "episodes", "export", str(world / "eps.json"), "--out", str(exported))[0] == 0
    doc = json.loads(exported.read_text())
    doc["episodes"][0]["goals"][0]["object_category"] = ["cylinder_red"]
    exported.write_text(json.dumps(doc))
    err = one_line_error(*sgolam(monkeypatch, capsys, "episodes", "import", str(exported), "--out",
                                 str(tmp_path / "back.json"), "--root", str(world / "scenes")))
    assert "episodes[0].goals[0].object_category: unknown category ['cylinder_red']" in err


@pytest.mark.parametrize("command", [["episodes", "generate", "--split", "t", "--goals", "1", "--count", "1",
                                      "--out", "x.json"],
                                     ["scenes", "generate", "--split", "val", "--count", "1"]])
def test_a_negative_seed_names_the_seed(tmp_path, monkeypatch, capsys, command):
    monkeypatch.chdir(tmp_path)
    err = one_line_error(*sgolam(monkeypatch, capsys, *command, "--seed", "-3", "--root", str(tmp_path)))
    assert "'--seed'" in err
