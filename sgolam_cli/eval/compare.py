"""`sgolam compare`: is a new run worse than a base run on the same episodes?

The two runs' episodes are matched by ``episode_id``. For each chosen metric the report gives
both means, the paired difference new - base, and its 95 % confidence interval from a paired
bootstrap over episodes (Efron & Tibshirani, "An Introduction to the Bootstrap", 1993, ch. 13:
the percentile interval of the mean of resampled per-episode differences). Pairing removes
the spread between episodes (easy and hard houses), which dominates the spread of each mean.

Verdict: a metric regressed when its mean fell by more than ``max_drop`` and its interval lies
entirely below zero; any regression fails the comparison (the CLI exits 1 on it, as a test
runner does). The rule uses all matched episodes pooled; the per-k rows are for reading only.
A run whose agent took the task's ground truth is said to be privileged, and one whose agent was
handed the goal list and our ids (``goal list``), in both formats.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.bounds import MAX_RESAMPLES
from sgolam_cli.eval.leaderboard import GOAL_LIST_NOTE, PRIVILEGED_NOTE
from sgolam_cli.eval.runfolder.folder import (drawn_by, is_goal_list_run, is_privileged_run, read_episodes, read_meta,
                                              recorded_track)
from sgolam_cli.shown_text import markdown_code, markdown_literal, one_line
from sgolam_cli.task.tracks import rule_differences
from sgolam_cli.task.metrics import METRIC_NAMES, METRICS, metric_key

FORMATS = ("text", "markdown")
LEVEL = 0.95
SHOWN_IDS = 8  # episode ids listed per kind of flip before "and N more"
SHOWN_DIFFERENCES = 3  # example ids in an "episode ids differ" message
FLOAT_SLACK = 1e-9  # a drop of exactly max_drop, give or take rounding, is not "more than"
BOOTSTRAP_CELLS = 2_000_000  # resampled values held in memory at once (16 MB per metric)


@dataclass(frozen=True)
class MetricDiff:
    """One metric of one group of matched episodes: both means and the paired difference."""

    metric: str
    base: float
    new: float
    diff: float  # mean of new - base over the episodes
    low: float  # 95 % bootstrap interval of diff
    high: float

    @property
    def name(self) -> str:
        return METRIC_NAMES[self.metric]


@dataclass(frozen=True)
class Group:
    """The matched episodes of one number of goals (or all of them, ``num_goals`` None)."""

    label: str
    num_goals: int | None
    episodes: int
    metrics: tuple[MetricDiff, ...]


@dataclass(frozen=True)
class Comparison:
    base_dir: Path
    new_dir: Path
    base_agent: str
    new_agent: str
    episodes_file: str
    episodes_sha256: str
    overall: Group  # what the verdict is decided on
    per_k: tuple[Group, ...]  # one group per number of goals when the runs mix several, else ()
    gained: tuple[str, ...]  # episode ids that failed in the base run and succeed in the new one
    lost: tuple[str, ...]  # and the other way round
    max_drop: float
    resamples: int
    seed: int
    base_privileged: bool = False  # its agent took the task's ground truth
    new_privileged: bool = False
    new_episodes_file: str = ""  # with same_seeds: the new run's other file of the same episodes
    track_change: tuple[str, ...] = ()  # the rules that differ between the runs' tracks ('rule: base -> new')
    renderer_change: tuple[str, ...] = ()  # what drew the frames differently ('mujoco 3.17.0 -> 4.2.0')
    errored: tuple[int, int] = (0, 0)  # matched episodes that ended in an error, in the base and new run
    goal_list: tuple[bool, bool] = (False, False)  # the base's and the new run's agent was handed the goal list

    @property
    def regressions(self) -> tuple[MetricDiff, ...]:
        return tuple(m for m in self.overall.metrics if is_regression(m, self.max_drop))

    @property
    def passed(self) -> bool:
        return not self.regressions


def is_regression(m: MetricDiff, max_drop: float) -> bool:
    """The verdict rule: the mean fell by more than max_drop and the whole interval is below 0."""
    return m.diff < -max_drop - FLOAT_SLACK and m.high < 0


def parse_metrics(names: Iterable[str] | None) -> tuple[str, ...]:
    """Metric names, case-insensitive, in the order given, without repeats; None gives all four."""
    if not names:
        return METRICS
    chosen: list[str] = []
    for name in names:
        key = metric_key(name, "--metric")
        if key not in chosen:
            chosen.append(key)
    return tuple(chosen)


def check_format(fmt: str) -> str:
    if fmt not in FORMATS:
        raise InputError("--format", f"unknown format {fmt!r}", fix="use text or markdown")
    return fmt


def paired_bootstrap_ci(differences: np.ndarray, resamples: int, rng: np.random.Generator,
                        level: float = LEVEL) -> tuple[np.ndarray, np.ndarray]:
    """Percentile interval of the mean of per-episode differences, resampling episodes.

    Args:
        differences: (episodes, metrics) array of new - base, one row per matched episode.
        resamples: number of bootstrap resamples.
        rng: the generator every draw comes from (same seed, same interval).
        level: coverage of the interval.

    Returns:
        (low, high), each of shape (metrics,). Every metric is resampled with the same episode
        draws, so a metric's interval does not depend on which other metrics are asked for.
    """
    n, width = differences.shape
    means = np.empty((resamples, width))
    chunk = max(1, min(resamples, BOOTSTRAP_CELLS // max(n, 1)))
    for start in range(0, resamples, chunk):
        stop = min(start + chunk, resamples)
        picks = rng.integers(0, n, size=(stop - start, n))
        means[start:stop] = differences[picks].mean(axis=1)
    tail = (1 - level) / 2
    low, high = np.quantile(means, [tail, 1 - tail], axis=0)
    return low, high


def _group(label: str, num_goals: int | None, base: np.ndarray, new: np.ndarray, metrics: tuple[str, ...],
           resamples: int, rng: np.random.Generator) -> Group:
    differences = new - base
    low, high = paired_bootstrap_ci(differences, resamples, rng)
    rows = tuple(MetricDiff(m, float(base[:, i].mean()), float(new[:, i].mean()), float(differences[:, i].mean()),
                            float(low[i]), float(high[i])) for i, m in enumerate(metrics))
    return Group(label, num_goals, len(differences), rows)


def _examples(ids: Iterable[str], limit: int) -> str:
    ids = sorted(ids)
    shown = ", ".join(ids[:limit])
    return shown + (f" and {len(ids) - limit} more" if len(ids) > limit else "")


def match_episodes(base: pd.DataFrame, new: pd.DataFrame, base_dir: Path, new_dir: Path) -> pd.DataFrame:
    """Base and new rows side by side (suffixes _base, _new), in the base run's order.

    Raises:
        InputError: the runs hold different episode ids, or the same id has a different number
            of goals in the two runs.
    """
    base_ids, new_ids = set(base["episode_id"]), set(new["episode_id"])
    only_base, only_new = base_ids - new_ids, new_ids - base_ids
    if only_base or only_new:
        parts = []
        if only_base:
            parts.append(f"{len(only_base)} of {base_dir}'s episodes are missing from {new_dir} "
                         f"(e.g. {_examples(only_base, SHOWN_DIFFERENCES)})")
        if only_new:
            parts.append(f"{len(only_new)} of {new_dir}'s episodes are missing from {base_dir} "
                         f"(e.g. {_examples(only_new, SHOWN_DIFFERENCES)})")
        raise InputError(f"{base_dir} vs {new_dir}", "episode ids differ: " + "; ".join(parts),
                         fix="run both on the same episodes, with the same --limit or none")
    merged = base.merge(new, on="episode_id", how="left", suffixes=("_base", "_new"), validate="one_to_one")
    goals_differ = merged[merged["num_goals_base"] != merged["num_goals_new"]]
    if len(goals_differ):
        first = goals_differ.iloc[0]
        raise InputError(f"{base_dir} vs {new_dir}",
                         f"{len(goals_differ)} matched episodes have a different number of goals "
                         f"(e.g. {first['episode_id']}: {int(first['num_goals_base'])} in the base run, "
                         f"{int(first['num_goals_new'])} in the new one)",
                         fix="compare runs of the same episode file")
    return merged


def compare_runs(base_dir: Path, new_dir: Path, metrics: Iterable[str] | None = None, max_drop: float = 0.02,
                 seed: int = 0, resamples: int = 10_000, same_seeds: bool = False,
                 across_tracks: bool = False) -> Comparison:
    """Compare two run folders of the same episode file, episode by episode.

    Args:
        base_dir: the reference run folder.
        new_dir: the run to check against it.
        metrics: metric names (case-insensitive); None for Success, Progress, SPL and PPL.
        max_drop: tolerated fall of a metric's mean, in the metric's units (0.02 = 2 points).
        seed: seed of the bootstrap.
        resamples: bootstrap resamples.
        same_seeds: allow another episode file whose episodes have the same ids and seeds, in
            order (the same generator run on regenerated scenes: the benchmark's ablation).
        across_tracks: compare runs of different tracks (to measure the effect of a rule, such as
            noise); the report names every rule that differs.

    Raises:
        InputError: a folder is not a finished run of this version, or the runs are of different
            episode files (with same_seeds: of different episode seeds), episode ids or numbers of
            goals, or (without across_tracks) tracks.
    """
    base_dir, new_dir = Path(base_dir), Path(new_dir)
    chosen = parse_metrics(metrics)
    if not max_drop >= 0:
        raise InputError("--max-drop", f"{max_drop} is negative", fix="give a tolerated drop >= 0, e.g. 0.02")
    if seed < 0:
        raise InputError("--seed", f"{seed} is negative", fix="give a seed >= 0")
    if not 1 <= resamples <= MAX_RESAMPLES:
        raise InputError("--resamples", f"{resamples} is outside 1-{MAX_RESAMPLES}", fix="e.g. 10000")
    needed = ("episodes_sha256",)
    base_meta, new_meta = read_meta(base_dir, needed), read_meta(new_dir, needed)
    other_file = base_meta["episodes_sha256"] != new_meta["episodes_sha256"]
    if other_file and same_seeds:
        if not base_meta.get("seeds") or base_meta.get("seeds") != new_meta.get("seeds"):
            raise InputError(f"{base_dir} vs {new_dir}", "the runs' episodes have different seeds (run.json: seeds)",
                             fix="generate the new episode file with the base file's seed, count and goals")
    elif other_file:
        raise InputError(f"{base_dir} vs {new_dir}",
                         f"the runs used different episode files: {base_meta.get('episodes_file', '?')} "
                         f"(sha256 {base_meta['episodes_sha256'][:12]}) vs {new_meta.get('episodes_file', '?')} "
                         f"(sha256 {new_meta['episodes_sha256'][:12]})",
                         fix="evaluate the new run on the base run's episode file")
    base_track, new_track = recorded_track(base_meta), recorded_track(new_meta)
    track_change = tuple(rule_differences(base_track, new_track))
    if track_change and not across_tracks:
        raise InputError(f"{base_dir} vs {new_dir}", f"the runs are of different tracks, {base_track['name']} and "
                         f"{new_track['name']}: " + "; ".join(track_change),
                         fix="compare runs of one track, or pass --across-tracks to measure what the rules change")
    merged = match_episodes(read_episodes(base_dir), read_episodes(new_dir), base_dir, new_dir)
    base = merged[[f"{m}_base" for m in chosen]].to_numpy(float)
    new = merged[[f"{m}_new" for m in chosen]].to_numpy(float)
    goals = merged["num_goals_base"].to_numpy(int)
    ks = sorted(set(goals.tolist()))
    overall = _group("all" if len(ks) > 1 else f"{ks[0]}-ON", None if len(ks) > 1 else ks[0], base, new, chosen,
                     resamples, np.random.default_rng(seed))
    per_k = ()
    if len(ks) > 1:
        per_k = tuple(_group(f"{k}-ON", k, base[goals == k], new[goals == k], chosen, resamples,
                             np.random.default_rng([seed, k])) for k in ks)
    ids = merged["episode_id"].to_numpy(str)
    success_base, success_new = merged["success_base"].to_numpy(float), merged["success_new"].to_numpy(float)
    return Comparison(
        base_dir, new_dir, str(base_meta.get("agent", base_dir.name)), str(new_meta.get("agent", new_dir.name)),
        str(base_meta.get("episodes_file", "")), str(base_meta["episodes_sha256"]), overall, per_k,
        tuple(map(str, ids[(success_base < 1) & (success_new >= 1)])),
        tuple(map(str, ids[(success_base >= 1) & (success_new < 1)])),
        max_drop, resamples, seed, is_privileged_run(base_meta), is_privileged_run(new_meta),
        str(new_meta.get("episodes_file", "")) if other_file else "", track_change,
        renderer_differences(base_meta, new_meta),
        tuple(int((merged.get(f"end_reason_{run}", pd.Series(dtype=str)) == "error").sum()) for run in ("base", "new")),
        (is_goal_list_run(base_meta), is_goal_list_run(new_meta)))


def renderer_differences(base_meta: dict, new_meta: dict) -> tuple[str, ...]:
    """'what: base -> new' for each part of the drawing stack both runs record and that differs."""
    base, new = drawn_by(base_meta), drawn_by(new_meta)
    return tuple(f"{part} {base[part]} -> {new[part]}" for part in base
                 if base[part] and new[part] and base[part] != new[part])


# ---- rendering ---------------------------------------------------------------------------------

def signed(x: float) -> str:
    text = f"{x:+.3f}"
    return "+0.000" if text == "-0.000" else text


def interval_text(m: MetricDiff, sep: str = "..") -> str:
    return f"{signed(m.low)}{sep}{signed(m.high)}"


def _rule(c: Comparison) -> str:
    return (f"a metric fails when its mean difference (new - base) is below -{c.max_drop:g} (--max-drop) "
            f"and its {LEVEL:.0%} CI lies entirely below 0, over all {c.overall.episodes} matched episodes")


def verdict_lines(c: Comparison) -> list[str]:
    """Notes on drops that did not count, then a FAIL line per regression, or one PASS line."""
    notes, fails = [], []
    for m in c.overall.metrics:
        ci = f"95% CI {interval_text(m)}"
        if is_regression(m, c.max_drop):
            fails.append(f"FAIL: {m.name} dropped {-m.diff:.3f} ({ci}), more than --max-drop {c.max_drop:g} "
                         f"and the interval is below 0")
        elif m.diff < -c.max_drop - FLOAT_SLACK:
            notes.append(f"note: {m.name} dropped {-m.diff:.3f} ({ci}), more than --max-drop {c.max_drop:g}, "
                         f"but the interval reaches 0: not a regression")
        elif m.high < 0:
            notes.append(f"note: {m.name} dropped {-m.diff:.3f} ({ci}) with the interval below 0, "
                         f"but not by more than --max-drop {c.max_drop:g}: not a regression")
    if not fails:
        names = ", ".join(m.name for m in c.overall.metrics)
        fails.append(f"PASS: no metric ({names}) dropped by more than --max-drop {c.max_drop:g} "
                     f"with its interval below 0")
    return notes + fails


def _flips(c: Comparison, quote: str = "") -> str:
    def listed(ids: tuple[str, ...]) -> str:
        return "" if not ids else " (" + _examples((f"{quote}{i}{quote}" for i in ids), SHOWN_IDS) + ")"

    return f"Success flips: {len(c.gained)} gained{listed(c.gained)}, {len(c.lost)} lost{listed(c.lost)}"


def _groups(c: Comparison) -> tuple[Group, ...]:
    return (c.overall, *c.per_k)


def _agent(name: str, privileged: bool, goal_list: bool, show: Callable[[object], str] = one_line) -> str:
    """An agent's name as ``show`` writes users' text (``shown_text``), marked when privileged and
    when it was handed the goal list."""
    return show(name) + (", privileged" if privileged else "") + (", goal list" if goal_list else "")


def _notes(c: Comparison, show: Callable[[object], str] = one_line) -> list[str]:
    """A note when the runs' tracks differ, when their frames were drawn by other mujoco or
    PyOpenGL versions or GL renderers, when either run is privileged, and when the new run's
    episodes are in another file (names from run.json as ``show`` writes them)."""
    notes = [f"note: the tracks differ: {show('; '.join(c.track_change))}"] if c.track_change else []
    if any(c.errored):
        notes.append(f"note: {c.errored[0]} base and {c.errored[1]} new episodes ended in an error: compare "
                     "counts them as failures (zeros), as a regression should, while summary.csv leaves them out")
    if c.renderer_change:
        notes.append(f"note: the runs' frames were drawn differently ({show('; '.join(c.renderer_change))}): "
                     "a difference may be the renderer's, not the agent's")
    runs = [run for run, privileged in (("base", c.base_privileged), ("new", c.new_privileged)) if privileged]
    if runs:
        notes.append(f"note: the {' and the '.join(runs)} run{'s are' if len(runs) > 1 else ' is'} privileged: "
                     f"{PRIVILEGED_NOTE}")
    runs = [run for run, listed in zip(("base", "new"), c.goal_list) if listed]
    if runs:
        notes.append(f"note: the {' and the '.join(runs)} run{'s are' if len(runs) > 1 else ' is'} marked goal list: "
                     f"{GOAL_LIST_NOTE}")
    if c.new_episodes_file:
        notes.append(f"note: the new run's episodes are those of {show(c.new_episodes_file)}: the same ids and seeds "
                     "on other scenes")
    return notes


def render_text(c: Comparison) -> str:
    """The report for a terminal or a CI log."""
    lines = [
        f"base  {one_line(c.base_dir)}  ({_agent(c.base_agent, c.base_privileged, c.goal_list[0])})",
        f"new   {one_line(c.new_dir)}  ({_agent(c.new_agent, c.new_privileged, c.goal_list[1])})",
        f"{c.overall.episodes} episodes matched by episode_id, episode file {one_line(c.episodes_file)} "
        f"(sha256 {c.episodes_sha256[:12]})",
        f"{LEVEL:.0%} CI: paired bootstrap over episodes, {c.resamples} resamples, seed {c.seed}",
        *_notes(c),
        "",
    ]
    head = ("k", "episodes", "metric", "base", "new", "diff", f"{LEVEL:.0%} CI")
    rows = [(g.label, str(g.episodes), m.name, f"{m.base:.3f}", f"{m.new:.3f}", signed(m.diff), interval_text(m))
            for g in _groups(c) for m in g.metrics]
    widths = [max(len(r[i]) for r in (head, *rows)) for i in range(len(head))]
    for r in (head, *rows):
        cells = [r[i].ljust(widths[i]) if i in (0, 2, 6) else r[i].rjust(widths[i]) for i in range(len(head))]
        lines.append("  ".join(cells).rstrip())
    lines += ["", _flips(c), "", "rule: " + _rule(c), *verdict_lines(c)]
    return "\n".join(lines)


def render_markdown(c: Comparison) -> str:
    """The report as a pull-request comment: a heading line, a table, the flips and the verdict."""
    verdict = verdict_lines(c)
    lines = [
        f"**sgolam compare** {markdown_code(c.base_dir)} "
        f"({_agent(c.base_agent, c.base_privileged, c.goal_list[0], markdown_literal)}) -> {markdown_code(c.new_dir)} "
        f"({_agent(c.new_agent, c.new_privileged, c.goal_list[1], markdown_literal)}): "
        f"{c.overall.episodes} episodes of {markdown_code(c.episodes_file)} matched by id",
        "",
        *(line for note in _notes(c, markdown_literal) for line in (f"- {note}", "")),
        f"| k | Episodes | Metric | Base | New | Diff (new - base) | {LEVEL:.0%} CI |",
        "| --- | ---: | --- | ---: | ---: | ---: | --- |",
    ]
    lines += [f"| {g.label} | {g.episodes} | {m.name} | {m.base:.3f} | {m.new:.3f} | {signed(m.diff)} | "
              f"{interval_text(m, ' .. ')} |" for g in _groups(c) for m in g.metrics]
    lines += ["", _flips(c, quote="`"), "",
              f"Rule: {_rule(c)} (paired bootstrap, {c.resamples} resamples, seed {c.seed}).", ""]
    for line in verdict:
        word, _, rest = line.partition(": ")
        lines.append(f"- note: {rest}" if word == "note" else f"**{word}**: {rest}")
    return "\n".join(lines)


def render(c: Comparison, fmt: str = "text") -> str:
    return render_markdown(c) if check_format(fmt) == "markdown" else render_text(c)
