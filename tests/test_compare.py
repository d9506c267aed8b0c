"""`sgolam compare`: paired bootstrap, verdict rule, refusals, and the exit codes of the CLI.

Run folders are made here by hand with the writers `sgolam eval` uses (reports.run_tables and
run_folder.write_tables), so they hold exactly the columns a real run holds. Exit codes go
through a subprocess because the wrapper in `cli.main()` decides them; the numbers are checked
by calling the functions.
"""

from __future__ import annotations

import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.eval.compare import compare_runs, paired_bootstrap_ci, parse_metrics, render_markdown, render_text
from sgolam_cli.eval.leaderboard import leaderboard, read_run
from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.runfolder.folder import EPISODE_COLUMNS, write_tables
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS

CI_PAGE = Path(__file__).resolve().parents[1] / "docs" / "scale-and-ci.md"  # its CI example is tested
SHA = "ab" * 32


def sgolam(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=120)


def episode_row(index: int, num_goals: int, found: int, efficiency: float) -> dict:
    """A results row as `sgolam eval` writes it, metrics consistent with each other."""
    success = int(found == num_goals)
    progress = found / num_goals
    return {
        "index": index, "episode_id": f"m-{index:04d}", "scene_id": f"minival/house_{index % 3:04d}",
        "agent": "sgolam", "num_goals": num_goals, "success": success, "progress": round(progress, 6),
        "spl": round(success * efficiency, 6), "ppl": round(progress * efficiency if found else 0.0, 6),
        "steps": 100 + index, "path_length": 12.0, "geodesic_distance": 12.0 * efficiency, "goals_found": found,
        "end_reason": "success" if success else "max_steps", "failure": "" if success else "exploring",
        "collisions": 0, "geodesic_euclidean_ratio": 1.2, "wall_time_s": 0.5,
    }


def base_episodes(n: int = 60, seed: int = 1) -> list[tuple[int, int, float]]:
    """(num_goals, goals found, efficiency) per episode: 2-ON and 3-ON mixed, about 60 % success."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        k = 2 + i % 2
        found = k if rng.random() < 0.6 else int(rng.integers(0, k))
        out.append((k, found, float(rng.uniform(0.4, 0.95))))
    return out


def write_run(folder: Path, episodes: list[tuple[int, int, float]], sha: str = SHA, agent: str = "sgolam",
              privileged: bool | None = None) -> Path:
    """A run folder; privileged None leaves the field out of run.json, as older runs do."""
    folder.mkdir(parents=True)
    rows = [episode_row(i, k, found, eff) for i, (k, found, eff) in enumerate(episodes)]
    for row in rows:
        row["agent"] = agent
    write_tables(folder, *run_tables(rows))
    meta = {"agent": agent, "episodes_file": "episodes/minival.json", "episodes_sha256": sha,
            "episodes_selected": len(rows), "track": TRACKS[DEFAULT_TRACK].describe()}
    if privileged is not None:
        meta["privileged"] = privileged
    (folder / "run.json").write_text(json.dumps(meta, indent=1) + "\n")
    return folder


def worse(episodes):
    """Every path 15 % less efficient and one success in six lost (the last goal missed)."""
    out = []
    for i, (k, found, eff) in enumerate(episodes):
        if found == k and i % 6 == 0:
            found = k - 1
        out.append((k, found, eff * 0.85))
    return out


def noisy(episodes, seed: int = 7):
    """Efficiency jittered +-0.1 at random, and as many successes gained as lost."""
    rng = np.random.default_rng(seed)
    out = [(k, found, float(np.clip(eff + rng.uniform(-0.1, 0.1), 0.05, 1.0))) for k, found, eff in episodes]
    wins = [i for i, (k, found, _) in enumerate(out) if found == k]
    fails = [i for i, (k, found, _) in enumerate(out) if found == k - 1]
    for i, j in zip(wins[:3], fails[:3]):
        (k1, _, e1), (k2, _, e2) = out[i], out[j]
        out[i], out[j] = (k1, k1 - 1, e1), (k2, k2, e2)
    return out


@pytest.fixture
def runs(tmp_path):
    eps = base_episodes()
    return {
        "base": write_run(tmp_path / "base", eps),
        "same": write_run(tmp_path / "same", eps),
        "worse": write_run(tmp_path / "worse", worse(eps), agent="sgolam-new"),
        "noisy": write_run(tmp_path / "noisy", noisy(eps)),
        "other_file": write_run(tmp_path / "other_file", eps, sha="cd" * 32),
    }


# ---- the numbers ------------------------------------------------------------------------------

def test_identical_runs_have_zero_difference_and_a_zero_interval(runs):
    c = compare_runs(runs["base"], runs["same"])
    assert [m.metric for m in c.overall.metrics] == ["success", "progress", "spl", "ppl"]
    for g in (c.overall, *c.per_k):
        for m in g.metrics:
            assert m.diff == 0.0 and m.low == 0.0 and m.high == 0.0 and m.base == m.new
    assert c.passed and c.gained == () and c.lost == ()
    assert [g.label for g in c.per_k] == ["2-ON", "3-ON"] and sum(g.episodes for g in c.per_k) == 60


def test_clearly_worse_run_is_a_regression(runs):
    c = compare_runs(runs["base"], runs["worse"], ["PPL", "success"])
    by = {m.metric: m for m in c.overall.metrics}
    assert list(by) == ["ppl", "success"]
    base = pd.read_csv(runs["base"] / "episodes.csv")
    new = pd.read_csv(runs["worse"] / "episodes.csv")
    assert by["ppl"].base == pytest.approx(base["ppl"].mean()) and by["ppl"].new == pytest.approx(new["ppl"].mean())
    assert by["ppl"].diff == pytest.approx(new["ppl"].mean() - base["ppl"].mean())
    assert by["ppl"].diff < -0.05 and by["ppl"].low < by["ppl"].diff < by["ppl"].high < 0
    assert not c.passed and {m.metric for m in c.regressions} == {"ppl", "success"}
    lost = set(base["episode_id"][(base["success"] == 1) & (new["success"] == 0)])
    assert set(c.lost) == lost and len(lost) > 2 and c.gained == ()
    text = render_text(c)
    assert re.search(r"FAIL: PPL dropped 0\.\d{3} \(95% CI -0\.\d{3}\.\.-0\.\d{3}\), more than --max-drop 0\.02 "
                     r"and the interval is below 0", text)
    assert "rule: a metric fails when its mean difference (new - base) is below -0.02" in text


def test_noisy_run_that_is_not_worse_passes(runs):
    c = compare_runs(runs["base"], runs["noisy"])
    for m in c.overall.metrics:
        assert abs(m.diff) < 0.02 and m.low < 0 < m.high or m.diff == 0.0
    assert c.overall.metrics[0].diff == 0.0 and len(c.gained) == len(c.lost) == 3
    assert c.passed and render_text(c).splitlines()[-1].startswith("PASS: no metric (Success, Progress, SPL, PPL)")


def test_the_verdict_needs_both_a_large_drop_and_an_interval_below_zero(tmp_path):
    eps = [(1, 1, 0.8)] * 6
    base = write_run(tmp_path / "base", eps)
    # One success lost in six: a drop of 0.167, but the interval reaches 0.
    one_lost = write_run(tmp_path / "one_lost", [(1, 0, 0.8)] + eps[1:])
    c = compare_runs(base, one_lost, ["success"])
    m = c.overall.metrics[0]
    assert m.diff == pytest.approx(-1 / 6) and m.low == pytest.approx(-0.5) and m.high == 0.0
    assert c.passed and "but the interval reaches 0: not a regression" in render_text(c)
    # Every episode 0.01 less efficient: the interval is [-0.01, -0.01], but the drop is within 0.02.
    slower = write_run(tmp_path / "slower", [(1, 1, 0.79)] * 6)
    c = compare_runs(base, slower, ["ppl"], max_drop=0.02)
    m = c.overall.metrics[0]
    assert m.high < 0 and m.diff == pytest.approx(-0.01) and c.passed
    assert "not by more than --max-drop 0.02" in render_text(c)
    assert not compare_runs(base, slower, ["ppl"], max_drop=0.005).passed
    # A drop of exactly max_drop is not "more than" it.
    assert compare_runs(base, slower, ["ppl"], max_drop=0.01).passed


def test_paired_bootstrap_is_seeded_and_matches_the_normal_interval():
    rng = np.random.default_rng(3)
    d = rng.normal(0.1, 0.2, size=(400, 1))
    low, high = paired_bootstrap_ci(d, 10_000, np.random.default_rng(0))
    again = paired_bootstrap_ci(d, 10_000, np.random.default_rng(0))
    other = paired_bootstrap_ci(d, 10_000, np.random.default_rng(1))
    assert np.array_equal(low, again[0]) and np.array_equal(high, again[1])
    assert not np.array_equal(low, other[0])
    half = 1.96 * d.std(ddof=1) / np.sqrt(len(d))
    assert low[0] == pytest.approx(d.mean() - half, abs=0.1 * half)
    assert high[0] == pytest.approx(d.mean() + half, abs=0.1 * half)
    # Metrics share the episode draws: a column's interval does not depend on its neighbours.
    wide = np.hstack([d, rng.normal(size=(400, 2))])
    low3, high3 = paired_bootstrap_ci(wide, 10_000, np.random.default_rng(0))
    assert low3[0] == pytest.approx(low[0], rel=1e-12) and high3[0] == pytest.approx(high[0], rel=1e-12)


def test_compare_is_deterministic_for_a_seed(runs):
    a = compare_runs(runs["base"], runs["noisy"], seed=5, resamples=2000)
    b = compare_runs(runs["base"], runs["noisy"], seed=5, resamples=2000)
    c = compare_runs(runs["base"], runs["noisy"], seed=6, resamples=2000)
    assert a == b and a.overall.metrics != c.overall.metrics


def test_metric_names_are_case_insensitive_and_checked():
    assert parse_metrics(["PPL", "Success", "ppl"]) == ("ppl", "success")
    assert parse_metrics(None) == ("success", "progress", "spl", "ppl")
    with pytest.raises(InputError, match=r"--metric: unknown metric 'SR' \(fix: use one of Success, Progress"):
        parse_metrics(["SR"])


# ---- refusals ---------------------------------------------------------------------------------

def test_different_episode_ids_are_refused_with_counts_and_examples(tmp_path):
    eps = base_episodes(10)
    base = write_run(tmp_path / "base", eps)
    short = tmp_path / "short"
    write_run(short, eps)
    df = pd.read_csv(short / "episodes.csv", dtype={"episode_id": str})
    df = df[~df["episode_id"].isin(["m-0002", "m-0005"])]
    df.loc[df.index[0], "episode_id"] = "x-0001"
    df.to_csv(short / "episodes.csv", index=False)
    with pytest.raises(InputError, match=r"episode ids differ: 3 of .*base's episodes are missing from .*short "
                                         r"\(e\.g\. m-0000, m-0002, m-0005\); 1 of .*short's episodes are missing "
                                         r"from .*base \(e\.g\. x-0001\)"):
        compare_runs(base, short)


def test_a_different_number_of_goals_is_refused(tmp_path):
    eps = base_episodes(10)
    base = write_run(tmp_path / "base", eps)
    other = write_run(tmp_path / "other", [(k + 1, found, eff) for k, found, eff in eps])
    with pytest.raises(InputError, match=r"10 matched episodes have a different number of goals "
                                         r"\(e\.g\. m-0000: 2 in the base run, 3 in the new one\)"):
        compare_runs(base, other)


def test_runs_of_older_versions_get_one_message_in_compare_and_leaderboard(runs):
    meta = json.loads((runs["same"] / "run.json").read_text())
    del meta["episodes_sha256"]
    (runs["same"] / "run.json").write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"run\.json: missing fields episodes_sha256 \(written by an older sgolam\?\) "
                                         r"\(fix: re-run `sgolam eval` with this version\)"):
        compare_runs(runs["base"], runs["same"])
    summary = pd.read_csv(runs["noisy"] / "summary.csv").drop(columns=["ppl_ci"])
    summary.to_csv(runs["noisy"] / "summary.csv", index=False)
    with pytest.raises(InputError, match=r"summary\.csv: missing columns ppl_ci \(written by an older sgolam\?\) "
                                         r"\(fix: re-run `sgolam eval` with this version\)"):
        read_run(runs["noisy"])
    with pytest.raises(InputError, match=r"not a finished run folder \(no episodes\.csv\)"):
        (runs["worse"] / "episodes.csv").unlink()
        compare_runs(runs["base"], runs["worse"])


# ---- markdown ---------------------------------------------------------------------------------

def test_markdown_is_a_table_and_a_verdict_line(runs):
    c = compare_runs(runs["base"], runs["worse"], ["ppl", "success"])
    lines = render_markdown(c).splitlines()
    table = [line for line in lines if line.startswith("|")]
    assert table[0] == "| k | Episodes | Metric | Base | New | Diff (new - base) | 95% CI |"
    assert table[1] == "| --- | ---: | --- | ---: | ---: | ---: | --- |"
    assert len(table) == 2 + 2 * 3  # two metrics over all, 2-ON and 3-ON
    assert {line.count("|") for line in table} == {8}
    assert [row.split(" | ")[:3] for row in table[2:4]] == [["| all", "60", "PPL"], ["| all", "60", "Success"]]
    assert lines[0].startswith("**sgolam compare** `") and "`episodes/minival.json`" in lines[0]
    assert any(line.startswith("Success flips: 0 gained, ") and "lost (`m-" in line for line in lines)
    assert lines[-2].startswith("**FAIL**: PPL dropped ") and lines[-1].startswith("**FAIL**: Success dropped ")
    passing = render_markdown(compare_runs(runs["base"], runs["same"])).splitlines()
    assert passing[-1].startswith("**PASS**: no metric")


# ---- privileged runs --------------------------------------------------------------------------

def test_privileged_runs_are_marked_on_the_leaderboard_with_a_footnote(tmp_path):
    eps = base_episodes(10)
    oracle = write_run(tmp_path / "oracle", eps, agent="oracle", privileged=True)
    honest = write_run(tmp_path / "honest", eps, privileged=False)
    older = write_run(tmp_path / "older", eps, agent="sgolam-old")  # no field: not privileged
    for fmt in ("text", "markdown"):
        board = leaderboard([oracle, honest, older], fmt=fmt)
        assert board.count("oracle (privileged)") == 2  # its 2-ON and 3-ON rows
        assert "sgolam (privileged)" not in board and "sgolam-old (privileged)" not in board
        assert board.endswith("\n\n(privileged): a privileged agent reads the task's ground truth (its true pose, "
                              "exact geodesics), not only its observations: rank it apart from the others")
        assert "(privileged)" not in leaderboard([honest, older], fmt=fmt)  # no marker, no footnote
    assert "| oracle (privileged) | 2-ON |" in leaderboard([oracle], fmt="markdown")


def test_compare_says_when_either_run_is_privileged(tmp_path):
    eps = base_episodes(10)
    oracle = write_run(tmp_path / "oracle", eps, agent="oracle", privileged=True)
    honest = write_run(tmp_path / "honest", eps, privileged=False)
    older = write_run(tmp_path / "older", eps)
    c = compare_runs(oracle, honest, resamples=200)
    assert c.base_privileged and not c.new_privileged
    text = render_text(c)
    assert f"base  {oracle}  (oracle, privileged)" in text and f"new   {honest}  (sgolam)" in text
    assert "note: the base run is privileged: a privileged agent reads the task's ground truth" in text
    markdown = render_markdown(c)
    assert "(oracle, privileged) -> " in markdown.splitlines()[0]
    assert "\n\n- note: the base run is privileged: a privileged agent" in markdown
    assert "\n- note: the new run is privileged" in render_markdown(compare_runs(honest, oracle, resamples=200))
    assert "the base and the new runs are privileged" in render_text(compare_runs(oracle, oracle, resamples=200))
    neither = compare_runs(honest, older, resamples=200)
    assert not neither.base_privileged and not neither.new_privileged
    assert "privileged" not in render_text(neither) and "privileged" not in render_markdown(neither)


def test_compare_marks_a_run_handed_the_goal_list_and_refuses_it_beside_a_multion_one(tmp_path):
    eps = base_episodes(10)
    listed = write_run(tmp_path / "listed", eps)
    meta = json.loads((listed / "run.json").read_text())
    (listed / "run.json").write_text(json.dumps({**meta, "track": TRACKS["multion2021-goal-list"].describe()}))
    multion = write_run(tmp_path / "multion", eps)
    with pytest.raises(InputError, match="goal_sensor: 'goal_list' -> 'multiobjectgoal'"):
        compare_runs(listed, multion, resamples=200)
    c = compare_runs(listed, multion, resamples=200, across_tracks=True)
    text = render_text(c)
    assert f"base  {listed}  (sgolam, goal list)" in text and f"new   {multion}  (sgolam)" in text
    assert "note: the base run is marked goal list: the agent was handed every goal in visiting order" in text
    assert "(sgolam, goal list) -> " in render_markdown(c).splitlines()[0]
    older = write_run(tmp_path / "older", eps)
    (older / "run.json").write_text(json.dumps({k: v for k, v in meta.items() if k != "track"}))
    assert compare_runs(older, listed, resamples=200, across_tracks=True).goal_list == (True, True)  # it had the list


def with_drawing(folder: Path, mujoco: str, renderer: str) -> Path:
    meta = json.loads((folder / "run.json").read_text())
    meta["versions"] = {"mujoco": mujoco, "PyOpenGL": "4.0.0"}
    meta["gl"] = [{"vendor": "Mesa", "renderer": renderer, "version": "4.5"}]
    (folder / "run.json").write_text(json.dumps(meta))
    return folder


def test_compare_says_in_one_line_when_the_frames_were_drawn_differently(tmp_path):
    eps = base_episodes(10)
    base = with_drawing(write_run(tmp_path / "base", eps), "3.17.0", "llvmpipe (LLVM 15.0.6, 256 bits)")
    new = with_drawing(write_run(tmp_path / "new", eps), "4.2.0", "NVIDIA H100/PCIe/SSE2")
    same = with_drawing(write_run(tmp_path / "same", eps), "3.17.0", "llvmpipe (LLVM 15.0.6, 256 bits)")
    older = write_run(tmp_path / "older", eps)  # records neither: nothing to say
    line = ("note: the runs' frames were drawn differently (mujoco 3.17.0 -> 4.2.0; GL renderer llvmpipe "
            "(LLVM 15.0.6, 256 bits) -> NVIDIA H100/PCIe/SSE2): a difference may be the renderer's, not the agent's")
    c = compare_runs(base, new, resamples=200)
    assert [ln for ln in render_text(c).splitlines() if "drawn differently" in ln] == [line]
    escaped = line.replace("->", "-\\>")  # markdown shows it as the text's "->"
    assert [ln for ln in render_markdown(c).splitlines() if "drawn differently" in ln] == [f"- {escaped}"]
    for quiet in (compare_runs(base, same, resamples=200), compare_runs(base, older, resamples=200)):
        assert "drawn differently" not in render_text(quiet) + render_markdown(quiet)


def test_compare_says_that_errored_episodes_count_as_failures(tmp_path):
    eps = base_episodes(10)
    base = write_run(tmp_path / "base", eps)
    new = tmp_path / "new"
    new.mkdir()
    rows = [episode_row(i, k, found, eff) for i, (k, found, eff) in enumerate(eps)]
    rows[3] = {**rows[3], "success": 0, "progress": 0.0, "spl": 0.0, "ppl": 0.0, "end_reason": "error", "failure": ""}
    write_tables(new, *run_tables(rows))
    (new / "run.json").write_text((base / "run.json").read_text())
    c = compare_runs(base, new, resamples=200)
    assert c.errored == (0, 1)
    assert "note: 0 base and 1 new episodes ended in an error: compare counts them as failures" in render_text(c)
    assert "ended in an error" not in render_text(compare_runs(base, base, resamples=200))


# ---- the command line -------------------------------------------------------------------------

def sgolam_concurrently(*commands: list[str]) -> list[subprocess.CompletedProcess]:
    """Several `sgolam` runs at once (each spends most of its time importing)."""
    procs = [subprocess.Popen([sys.executable, "-m", "sgolam_cli.cli", *args], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for args in commands]
    done = []
    for args, p in zip(commands, procs):
        stdout, stderr = p.communicate(timeout=120)
        done.append(subprocess.CompletedProcess(args, p.returncode, stdout, stderr))
    return done


def test_cli_exit_codes(runs):
    df = pd.read_csv(runs["noisy"] / "episodes.csv").drop(columns=["ppl", "num_goals"])
    df.to_csv(runs["noisy"] / "episodes.csv", index=False)
    same, regressed, other_file, old_run = sgolam_concurrently(
        ["compare", str(runs["base"]), str(runs["same"])],
        ["compare", str(runs["base"]), str(runs["worse"]), "--metric", "PPL", "--max-drop", "0.02"],
        ["compare", str(runs["base"]), str(runs["other_file"])],
        ["compare", str(runs["base"]), str(runs["noisy"])],
    )
    assert same.returncode == 0, same.stderr
    assert re.search(r"all\s+60\s+PPL\s+[\d.]+\s+[\d.]+\s+\+0\.000\s+\+0\.000\.\.\+0\.000", same.stdout)
    assert "PASS: no metric" in same.stdout

    assert regressed.returncode == 1, regressed.stderr
    assert regressed.stderr == "" and "FAIL: PPL dropped" in regressed.stdout

    assert other_file.returncode == 2 and other_file.stdout == ""
    assert other_file.stderr.count("\n") == 1 and "the runs used different episode files" in other_file.stderr
    assert "sha256 abababababab" in other_file.stderr and "sha256 cdcdcdcdcdcd" in other_file.stderr

    assert old_run.returncode == 2 and old_run.stderr.count("\n") == 1
    assert (f"error: {runs['noisy'] / 'episodes.csv'}: missing columns num_goals, ppl (written by an older "
            "sgolam?) (fix: re-run `sgolam eval` with this version)") in old_run.stderr


def ci_page_commands() -> list[list[str]]:
    text = CI_PAGE.read_text()
    section = text.split("## Regression checks in CI\n", 1)[1].split("\n## ", 1)[0]
    return [shlex.split(line.strip()) for line in section.splitlines() if line.startswith("    sgolam ")]


def test_the_ci_example_of_the_docs_is_valid(tmp_path):
    from typer.main import get_command

    from sgolam_cli.cli import app

    commands = ci_page_commands()
    assert [c[1] for c in commands] == ["eval", "compare"]
    group = get_command(app)
    for argv in commands:
        command = group.commands[argv[1]]
        options = {o for p in command.params for o in p.opts}
        assert {a for a in argv[2:] if a.startswith("--")} <= options
        command.make_context(argv[1], argv[2:])  # raises on an unknown option or a bad value
    # The compare line itself, run where baselines/minival and runs/new exist.
    eps = base_episodes(20)
    write_run(tmp_path / "baselines" / "minival", eps)
    write_run(tmp_path / "runs" / "new", noisy(eps))
    r = sgolam(*commands[1][1:], cwd=tmp_path)
    assert r.returncode == 0, r.stderr + r.stdout
    assert re.search(r"^2-ON\s+10\s+PPL", r.stdout, re.M) and "PASS: no metric (PPL, Success)" in r.stdout


def test_every_episode_column_is_written_by_the_helper(tmp_path):
    """The hand-made runs hold exactly what `sgolam eval` writes, so the tests stand for real runs."""
    folder = write_run(tmp_path / "run", base_episodes(4))
    assert list(pd.read_csv(folder / "episodes.csv").columns) == list(EPISODE_COLUMNS)


def test_long_flip_lists_are_cut(tmp_path):
    base = write_run(tmp_path / "base", [(1, 1, 0.9)] * 30)
    failed = write_run(tmp_path / "failed", [(1, 0, 0.9)] * 30)
    text = render_text(compare_runs(base, failed, ["success"], resamples=200))
    assert ("Success flips: 0 gained, 30 lost (m-0000, m-0001, m-0002, m-0003, m-0004, m-0005, m-0006, m-0007 "
            "and 22 more)") in text
    assert "FAIL: Success dropped 1.000 (95% CI -1.000..-1.000)" in text


def test_same_seeds_pairs_another_episode_file_of_the_same_seeds(tmp_path):
    # The realism ablation: the same generator seed on regenerated scenes gives another file.
    episodes = base_episodes()
    base = write_run(tmp_path / "base", episodes)
    other = write_run(tmp_path / "other", worse(episodes), sha="cd" * 32)
    for folder, seeds in ((base, list(range(60))), (other, list(range(60)))):
        meta = json.loads((folder / "run.json").read_text())
        (folder / "run.json").write_text(json.dumps({**meta, "seeds": seeds, "episodes_file": f"{folder.name}.json"}))
    with pytest.raises(InputError, match="different episode files"):
        compare_runs(base, other)
    result = compare_runs(base, other, same_seeds=True)
    assert result.overall.episodes == 60 and not result.passed
    assert "the new run's episodes are those of other.json" in render_text(result)
    meta = json.loads((other / "run.json").read_text())
    (other / "run.json").write_text(json.dumps({**meta, "seeds": list(range(1, 61))}))
    with pytest.raises(InputError, match=r"different seeds \(run.json: seeds\)"):
        compare_runs(base, other, same_seeds=True)
