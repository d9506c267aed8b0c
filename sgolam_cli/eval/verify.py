"""`sgolam verify RUN`: recompute every row of a finished run from its stored actions.

The task is deterministic (see ``replay``), so the actions on a results line give back its whole
record. They are replayed without a renderer (``EpisodeRunner(render=False)``: the kinematic
body and the exact geodesics, no images), so each goal's first-seen step, which needs the
frames, is taken from the line and everything else, the failure reason included, is
recomputed. Verify reports, per episode and field, where:

- a line of ``results.jsonl`` differs from what its actions give, or is not a row of an episode
  of the run's file (``run_schema.row_problem``), or is a second line of one episode (the evaluator writes one; an agent that appends
  forged lines makes more);
- ``episodes.csv`` or ``summary.csv``, which the leaderboard and compare read, differ from the
  tables of the replayed rows;
- episodes of the run are missing.

When everything agrees it writes ``verified.json`` (``verify_stamp``), which
``sgolam leaderboard`` shows. What verify cannot tell (whether the agent chose the stored
actions itself) is in the README's "Trust" section.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.user_files import refuse_link
from sgolam_cli.eval.replay import ReplayAgent, decode_actions, run_episode_set, stored_seen
from sgolam_cli.eval.rerun import check_rerunnable, rerun_differences, sampled
from sgolam_cli.eval.reports import run_tables
from sgolam_cli.eval.runfolder.folder import (EPISODE_COLUMNS, EPISODES_FILE, RESULTS_FILE, SUMMARY_COLUMNS, SUMMARY_FILE,
                                        ResultsLog, check_noise_key, parse_line, read_episodes, read_meta,
                                        read_summary, run_track, scene_changes)
from sgolam_cli.eval.runfolder.schema import row_problem
from sgolam_cli.eval.runner import EpisodeRunner, RunSpec
from sgolam_cli.eval.workers.scheduler import scene_order
from sgolam_cli.eval.runfolder.stamp import remove_stamp, write_stamp
from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY
from sgolam_cli.world.dataset.episodes import Episode, EpisodeSet
from sgolam_cli.world.scene_store import scene_sha256

UNTIMED = ("wall_time_s", "cpu_time_s")  # differ from run to run: not recomputed
TABLE_TOLERANCE = 5e-7  # the tables write floats with 6 decimals


@dataclass
class Verification:
    """What verify found: mismatches (the run is not what its actions give) and notes."""

    episodes: int = 0  # results lines replayed
    mismatches: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


@dataclass
class StoredLine:
    number: int  # in results.jsonl, from 1
    row: dict[str, Any]
    episode: Episode


def verify_run(run_dir: Path, episodes: Path | None = None, root: Path | None = None,
               noise_key: str = DEFAULT_NOISE_KEY, rerun: int = 0, agent: str | None = None) -> Verification:
    """Replay every line of a run and compare; writes verified.json when all agree, and removes
    an old one when they do not. ``noise_key`` is the run's (``check_noise_key``). With
    ``rerun``, the run's agent (a plug-in only as ``agent`` names it) is also run again on that
    many of its episodes and must choose the stored actions (``rerun``)."""
    run_dir = Path(run_dir)
    meta = read_meta(run_dir, required=("agent",))
    check_noise_key(meta, noise_key, run_dir)
    shown = check_rerunnable(meta, agent) if rerun else None
    given_root = root
    episode_set, root = run_episode_set(meta, episodes, root)
    result = Verification()
    lines = _stored_lines(run_dir, episode_set, result)
    result.mismatches += _scene_differences(meta, root, sorted({line.episode.scene_id for line in lines}))
    if result.mismatches and any(m.startswith("scene ") for m in result.mismatches):
        remove_stamp(run_dir)  # replaying on other scenes than the run's proves nothing
        return result
    if given_root is None:
        result.notes.append(f"replayed on the scenes run.json names ({root}); to check a run someone sent you, "
                            "pass --root with your own copy of the scenes")
    replayed = _replay(lines, RunSpec(root, meta["agent"], task_config=run_track(meta, run_dir).rules,
                                      noise_key=noise_key), result)
    firsts: dict[int, dict[str, Any]] = {}
    for line, row in zip(lines, replayed):
        firsts.setdefault(line.row["index"], row)
    _check_tables(run_dir, list(firsts.values()), result)
    selected = meta.get("episodes_selected")
    if isinstance(selected, int) and len(firsts) != selected:
        result.mismatches.append(f"{RESULTS_FILE}: {len(firsts)} episodes, run.json selected {selected}")
    if rerun and not result.mismatches:
        chosen = [(lines[i].row, lines[i].episode) for i in sampled(rerun, len(lines))]
        spec = RunSpec(root, meta["agent"], task_config=run_track(meta, run_dir).rules, noise_key=noise_key)
        differing = rerun_differences(meta, spec, chosen, shown)
        result.mismatches += differing
        result.notes += [] if differing else [f"re-ran {meta['agent']} on {len(chosen)} episode(s) ("
                                              + ", ".join(e.episode_id for _, e in chosen[:5])
                                              + (", ..." if len(chosen) > 5 else "") + "): it chose every stored action"]
    if result.mismatches:
        remove_stamp(run_dir)
    else:
        write_stamp(run_dir, result.episodes)
    return result


def _scene_differences(meta: dict[str, Any], root: Path, used: list[str]) -> list[str]:
    """The scenes the lines use whose files at root differ from those the run recorded, or that
    it recorded no hash of (``scenes_sha256``; none at all for a run of an older sgolam)."""
    recorded = meta.get("scenes_sha256")
    if recorded is None:
        return []
    unrecorded = [f"scene {s}: run.json records no hash of it" for s in used if s not in recorded]
    changed = scene_changes({s: recorded[s] for s in used if s in recorded},
                            {s: scene_sha256(root, s) for s in used if s in recorded})
    return unrecorded + [f"scene {s}: its files under {root} differ from those the run used (sha256 in run.json)"
                         for s in changed]


def _stored_lines(run_dir: Path, episode_set: EpisodeSet, result: Verification) -> list[StoredLine]:
    """Every line of results.jsonl that names an episode of the run; the others are reported."""
    log = ResultsLog(run_dir)
    refuse_link(log.path)
    if not log.path.is_file():
        raise InputError(run_dir, f"not a run folder (no {RESULTS_FILE})", fix="give a folder written by `sgolam eval`")
    episodes = dict(enumerate(episode_set.episodes))
    lines, seen = [], set()
    for number, text in log.lines():
        where = f"{RESULTS_FILE} line {number}"
        if text is not None and not text.strip():
            continue  # a blank line is no row, as eval reads it
        row, problem = parse_line(text)
        if problem:  # a cut line, one too long or nested to break the parser
            result.notes.append(f"{where} is not a whole line (cut by a killed run?): skipped, as eval skips it")
            continue
        problem = row_problem(row, episodes)
        if problem:
            result.mismatches.append(f"{where}: {problem}")
            continue
        index, episode = row["index"], episodes[row["index"]]
        if index in seen:
            result.mismatches.append(f"{where}: a second line for {episode.episode_id} (the evaluator writes one)")
        seen.add(index)
        lines.append(StoredLine(number, row, episode))
    return lines


def _replay(lines: list[StoredLine], spec: RunSpec, result: Verification) -> list[dict[str, Any]]:
    """The row each line's actions give, in the lines' order; mismatching fields are reported."""
    runner = EpisodeRunner(spec, render=False)
    by_number = {line.number: line for line in lines}
    replayed: dict[int, dict[str, Any]] = {}
    try:
        for number, episode in scene_order([(line.number, line.episode) for line in lines]):  # a scene loads once
            line = by_number[number]
            actions = decode_actions(line.row.get("actions", ""))  # digits 0-3: row_problem checked them
            outcome = runner.run(line.row["index"], episode, agent=ReplayAgent(actions), 
                                 stored_seen=stored_seen(line.row))
            replayed[number] = outcome.row
            result.episodes += 1
            where = f"{episode.episode_id} ({RESULTS_FILE} line {number})"
            result.mismatches += [f"{where}: {d}" for d in row_differences(line.row, replayed[number])]
    finally:
        runner.close()
    return [replayed[line.number] for line in lines]


def row_differences(stored: dict[str, Any], replayed: dict[str, Any]) -> list[str]:
    """Every field of a stored results line that its replay does not give, one line each."""
    fields = [k for k in replayed if k not in UNTIMED]
    found = [f"{k}: missing" for k in fields if k not in stored]
    found += [f"{k}: not a field of a results line" for k in stored if k not in replayed]
    return found + [f"{k}: {stored[k]!r:.40} stored, {replayed[k]!r:.40} replayed"
                    for k in fields if k in stored and stored[k] != replayed[k]]


def _check_tables(run_dir: Path, rows: list[dict[str, Any]], result: Verification) -> None:
    """episodes.csv and summary.csv against the tables of the replayed rows."""
    if not rows:
        result.mismatches.append(f"{RESULTS_FILE}: no episode to verify")
        return
    episodes, _, summary = run_tables(rows)
    try:
        stored, stored_summary = read_episodes(run_dir), read_summary(run_dir)
    except InputError as e:  # missing (eval stopped before the tables) or unreadable
        result.mismatches.append(f"the tables: {e.problem}")
        return
    stored = stored.set_index("episode_id")
    for row in episodes.to_dict("records"):
        episode_id = row["episode_id"]
        if episode_id not in stored.index:
            result.mismatches.append(f"{EPISODES_FILE}: no row for {episode_id}")
            continue
        result.mismatches += [f"{EPISODES_FILE} {episode_id} {d}" for d in
                              _cell_differences(stored.loc[episode_id], row, EPISODE_COLUMNS[1:])]
    extra = sorted(set(stored.index) - set(episodes["episode_id"]))
    result.mismatches += [f"{EPISODES_FILE}: a row for {e}, which has no results line" for e in extra]
    stored_summary = stored_summary.set_index("num_goals")
    for row in summary.to_dict("records"):
        k = int(row["num_goals"])
        if k not in stored_summary.index:
            result.mismatches.append(f"{SUMMARY_FILE}: no row for {k}-ON")
            continue
        result.mismatches += [f"{SUMMARY_FILE} {k}-ON {d}" for d in
                              _cell_differences(stored_summary.loc[k], row, _summary_columns(stored_summary))]


def _summary_columns(stored: pd.DataFrame) -> tuple[str, ...]:
    """The summary columns to compare: a run of an older sgolam has no ``scored`` column."""
    return tuple(c for c in SUMMARY_COLUMNS[1:] if c != "scored" or c in stored.columns)


def _cell_differences(stored: pd.Series, replayed: dict[str, Any], columns: tuple[str, ...]) -> list[str]:
    found = []
    for column in columns:
        have, want = _plain(stored.get(column)), _plain(replayed[column])
        if isinstance(want, str) or isinstance(have, str):
            same = str(have) == str(want)
        else:
            same = have is not None and (abs(float(have) - float(want)) <= TABLE_TOLERANCE
                                         or math.isnan(float(have)) and math.isnan(float(want)))  # no means: none scored
        if not same:
            found.append(f"{column}: {have!r:.40} stored, {want!r:.40} replayed")
    return found


def _plain(value: Any) -> Any:
    """A table cell as Python has it (pandas gives NumPy scalars), for comparing and printing."""
    return value.item() if isinstance(value, np.generic) else value
