"""Resume, and every command on a finished run, trust nothing they read back: a results line that
is not a valid row of the run (not JSON, not an object, a field of the wrong kind or out of
range, an index outside the selection, another episode's id at that index) reads as torn, with a
warning naming the line, and its episode runs again; two valid lines of one episode, or a
run.json that is not what eval writes, are bad input naming the line or the field. Random
corruptions of either file (property-based) give only those, never a traceback."""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sgolam_cli.errors import InputError
from sgolam_cli.eval.compare import compare_runs
from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
from sgolam_cli.eval.leaderboard import leaderboard
from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.runfolder.folder import ResultsLog, check_resumable, read_episodes, read_meta, read_summary
from sgolam_cli.eval.selection import Selection
from sgolam_cli.world.dataset.episodes import load_episodes
from tests.eval.helpers import sgolam_main, two_rooms_world
from tests.world.test_broken_files import JUNK, mutate


@pytest.fixture(scope="module")
def world(tmp_path_factory) -> Path:
    return two_rooms_world(tmp_path_factory.mktemp("world"), 3)


def request(world: Path, out: Path, **options) -> EvalRequest:
    return EvalRequest(world / "eps.json", "oracle", out, world / "scenes", workers=1, **options)


@pytest.fixture(scope="module")
def finished(world, tmp_path_factory) -> Path:
    """A finished run of the three episodes: the reference the corrupted copies resume from."""
    out = tmp_path_factory.mktemp("finished") / "run"
    execute(prepare(request(world, out)))
    return out


def copy_run(finished: Path, tmp_path: Path) -> Path:
    out = tmp_path / "run"
    shutil.copytree(finished, out)
    return out


def lines(run: Path) -> list[str]:
    return (run / "results.jsonl").read_text().splitlines()


def with_line(run: Path, number: int, text: str) -> None:
    """Replace line `number` (from 1) of the run's results.jsonl."""
    rows = lines(run)
    rows[number - 1] = text
    (run / "results.jsonl").write_text("\n".join(rows) + "\n")


def edited(row: str, **fields) -> str:
    return json.dumps({**json.loads(row), **fields})


BAD_LINES = {
    "empty object": lambda row: "{}",
    "a string": lambda row: '"x"',
    "a list": lambda row: "[1, 2]",
    "cut short": lambda row: row[:40],
    "a string index": lambda row: edited(row, index="1"),
    "success 7": lambda row: edited(row, success=7),
    "success true": lambda row: edited(row, success=True),
    "progress 1.5": lambda row: edited(row, progress=1.5),
    "spl below 0": lambda row: edited(row, spl=-0.1),
    "ppl NaN": lambda row: edited(row, ppl=float("nan")),
    "steps of 400 digits": lambda row: edited(row, steps=10**400),
    "an index past the file": lambda row: edited(row, index=7),
    "another episode's id": lambda row: edited(row, episode_id="t-0000"),
    "another scene": lambda row: edited(row, scene_id="t/elsewhere"),
    "actions outside 0-3": lambda row: edited(row, actions="1125"),
    "an unknown end reason": lambda row: edited(row, end_reason="won"),
    "more goals found than goals": lambda row: edited(row, goals_found=3),
    "an unknown failure": lambda row: edited(row, failure="bad luck"),
    "one goal of two": lambda row: edited(row, goals=json.loads(row)["goals"][:1]),
    "a goal seen at step -1": lambda row: edited(row, goals=[{**g, "first_seen_step": -1} for g in json.loads(row)["goals"]]),
    "a goal without its found step": lambda row: edited(row, goals=[{"first_seen_step": 1}] * 2),
    "nested deep": lambda row: "[" * 50_000 + "]" * 50_000,
    "a line of a megabyte": lambda row: edited(row, agent="x" * 2**20),
}


@pytest.mark.parametrize("kind", list(BAD_LINES))
def test_a_bad_middle_line_is_read_as_torn_with_a_warning_and_its_episode_runs_again(world, finished, tmp_path, kind):
    run = copy_run(finished, tmp_path)
    with_line(run, 2, BAD_LINES[kind](lines(finished)[1]))
    index = json.loads(lines(finished)[1])["index"]
    resumed = prepare(request(world, run, resume=True))
    assert [i for i, _ in resumed.todo] == [index]
    assert len(resumed.warnings) == 1 and f"{run / 'results.jsonl'}: line 2 is not a valid row" in resumed.warnings[0]
    execute(resumed)
    assert (run / "episodes.csv").read_bytes() == (finished / "episodes.csv").read_bytes()


def test_an_index_outside_the_selection_is_not_the_runs(world, tmp_path):
    req = request(world, tmp_path / "run", selection=Selection.from_options("0,2", None, None, None))
    execute(prepare(req))
    first = lines(req.out_dir)[0]
    (req.out_dir / "results.jsonl").write_text(
        "\n".join([first, edited(first, index=1, episode_id="t-0001"), *lines(req.out_dir)[1:]]) + "\n")
    resumed = prepare(dataclasses.replace(req, resume=True))
    assert resumed.todo == [] and "line 2 is not a valid row (line 2: index 1 is not in the run's selection)" \
        in resumed.warnings[0]


def test_the_warning_names_every_bad_line(world, finished, tmp_path):
    run = copy_run(finished, tmp_path)
    (run / "results.jsonl").write_text("\n".join(["{}", *lines(finished), '"x"', "", "7"]) + "\n")
    warning = prepare(request(world, run, resume=True)).warnings[0]
    assert "lines 1, 5, 7 are not a valid row (line 1: no index, episode_id, scene_id ...)" in warning


def test_the_cli_prints_the_warning_on_one_line(world, finished, tmp_path, monkeypatch, capsys):
    run = copy_run(finished, tmp_path)
    with_line(run, 2, "{}")
    code, err = sgolam_main(monkeypatch, capsys, "eval", str(world / "eps.json"), "--agent", "oracle", "--root",
                            str(world / "scenes"), "--out", str(run), "--workers", "1", "--resume")
    assert code == 0 and "Traceback" not in err
    assert [line for line in err.splitlines() if line.startswith("warning:")] == [
        f"warning: {run / 'results.jsonl'}: line 2 is not a valid row (line 2: no index, episode_id, scene_id ...); "
        "read as cut by a crash: their episodes run again"]


def test_two_valid_lines_of_one_episode_are_refused(world, finished, tmp_path):
    """A duplicate is a refusal, not a choice: the log was written twice (two runs, or rows forged
    by someone), so which line is the episode's cannot be told."""
    run = copy_run(finished, tmp_path)
    rows = lines(finished)
    (run / "results.jsonl").write_text("\n".join([*rows, edited(rows[0], success=1, spl=1.0)]) + "\n")
    with pytest.raises(InputError, match=r"lines 1 and 4 both hold episode t-0000 \(index 0\): the log was written "
                                         r"twice or edited"):
        prepare(request(world, run, resume=True))
    with pytest.raises(InputError, match="both hold episode"):
        ResultsLog(run).rows()


def as_written_before_failure_reasons(run: Path) -> None:
    """Strip what an sgolam before failure reasons did not write from a run's files."""
    rows = [json.loads(line) for line in lines(run)]
    (run / "results.jsonl").write_text("".join(json.dumps({k: v for k, v in row.items() if k not in ("failure", "goals")})
                                               + "\n" for row in rows))
    for name in ("episodes.csv", "summary.csv"):
        table = pd.read_csv(run / name)
        table.drop(columns=[c for c in table.columns if c.startswith("failure")]).to_csv(run / name, index=False)


def test_a_run_of_an_older_sgolam_is_not_resumed_but_still_ranked_and_compared(world, finished, tmp_path):
    run = copy_run(finished, tmp_path)
    as_written_before_failure_reasons(run)
    with pytest.raises(InputError, match=r"3 episode\(s\), t-0000 first, were logged by an older sgolam, without "
                                         r"failure reasons") as e:
        prepare(request(world, run, resume=True))
    assert e.value.fix == "start a new run with another --out"
    table = leaderboard([finished, run], failures=True)
    assert "never_seen" in table.splitlines()[0] and "?" in table.splitlines()[2] and "?" not in table.splitlines()[1]
    compare_runs(finished, run)


RUN_JSONS = {
    "a list": ("[]", None, "expected a JSON object, got list"),
    "not JSON": ("{", None, "not valid JSON"),
    "nested deep": ("[" * 100_000 + "]" * 100_000, None, "nested too deeply"),
    "an agent of 5": (lambda meta: {**meta, "agent": 5}, "agent", "agent is 5, not a string"),
    "privileged 'yes'": (lambda meta: {**meta, "privileged": "yes"}, "privileged", "not true or false"),
    "a list as selection": (lambda meta: {**meta, "selection": []}, "selection", "not an object"),
    "a hash of 12": (lambda meta: {**meta, "episodes_sha256": 12}, "episodes_sha256", "not a string"),
}


@pytest.mark.parametrize("kind", list(RUN_JSONS))
def test_a_bad_run_json_is_bad_input_naming_the_field(world, finished, tmp_path, monkeypatch, capsys, kind):
    run = copy_run(finished, tmp_path)
    change, field, problem = RUN_JSONS[kind]
    meta = json.loads((run / "run.json").read_text())
    (run / "run.json").write_text(change if isinstance(change, str) else json.dumps(change(meta)))
    for read in (lambda: prepare(request(world, run, resume=True)), lambda: compare_runs(finished, run),
                 lambda: leaderboard([run])):
        with pytest.raises(InputError) as e:
            read()
        assert e.value.field == field and problem in e.value.problem and e.value.source == str(run / "run.json")
    code, err = sgolam_main(monkeypatch, capsys, "leaderboard", str(run))
    assert code == 2 and err.count("\n") == 1 and err.startswith(f"error: {run / 'run.json'}: ")


def test_a_table_with_an_impossible_mean_is_refused(finished, tmp_path):
    run = copy_run(finished, tmp_path)
    summary = pd.read_csv(run / "summary.csv")
    summary.loc[0, "success"] = 2.5  # "Success 250 %"
    summary.to_csv(run / "summary.csv", index=False)
    with pytest.raises(InputError, match=r"column success holds '2.5', outside \[0, 1\], in data row 1"):
        read_summary(run)


# ---- property-based: random corruptions of the log and of run.json -----------------------------

LINE_EDITS = st.sampled_from(["keep", "drop", "cut", "junk field", "drop field", "junk line", "repeat"])


def corrupt_line(line: str, data) -> list[str]:
    edit = data.draw(LINE_EDITS)
    row = json.loads(line)
    if edit == "drop":
        return []
    if edit == "cut":
        return [line[: data.draw(st.integers(0, len(line) - 1))]]
    if edit == "junk line":
        return [json.dumps(data.draw(JUNK))]
    if edit == "repeat":
        return [line, line]
    if edit in ("junk field", "drop field"):
        key = data.draw(st.sampled_from(sorted(row)))
        if edit == "drop field":
            del row[key]
        else:
            row[key] = data.draw(JUNK)
        return [json.dumps(row)]
    return [line]


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_corrupted_logs_give_valid_tables_or_a_one_line_refusal(world, finished, tmp_path_factory, data):
    run = copy_run(finished, tmp_path_factory.mktemp("log"))
    corrupted = [new for line in lines(finished) for new in corrupt_line(line, data)]
    (run / "results.jsonl").write_text("\n".join(corrupted) + "\n")
    selected = dict(enumerate(load_episodes(world / "eps.json").episodes))
    try:
        read = ResultsLog(run).read(selected)
    except InputError as e:
        assert "both hold episode" in e.problem
        return
    assert {row["index"] for row in read.rows} <= set(selected)
    if read.rows:
        episodes, _, summary = run_tables(read.rows)
        assert episodes[["success", "progress", "spl", "ppl"]].stack().between(0, 1).all()
        assert summary["episodes"].sum() == len(read.rows)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_corrupted_run_jsons_are_read_or_refused_naming_the_file(finished, tmp_path_factory, data):
    run = copy_run(finished, tmp_path_factory.mktemp("meta"))
    meta = mutate(json.loads((finished / "run.json").read_text()), data)
    (run / "run.json").write_text(json.dumps(meta))
    for read in (lambda: read_meta(run), lambda: check_resumable(run, read_meta(finished)),
                 lambda: compare_runs(finished, run, resamples=100), lambda: leaderboard([run]),
                 lambda: read_episodes(run)):
        try:
            read()
        except InputError as e:
            assert str(run) in str(e) or "cannot resume" in e.problem
