"""`sgolam show RUN_DIR EPISODE_ID`: draw a finished episode again by replaying its stored actions.

A run stores, on each episode's line of ``results.jsonl``, the actions it applied as one digit
per step (``"actions": "1121130..."``, at most 2,500 bytes an episode). That is the cheapest
record that gives the whole episode back: the task is deterministic (kinematic motion, exact
geodesics, the episode's own seed), so the same actions from the same start give the same
trajectory, collisions and FOUND calls, and with a renderer the same frames. It is also the most
robust: it is written in the same flushed line as the episode's metrics, so a row never exists
without its actions, and it needs no second file that a killed run could leave half-written.

The replay runs through the same ``EpisodeRunner`` as ``sgolam eval``, with a ``ReplayAgent``
that plays the actions back, so the pictures are drawn by the same code. When an agent with a
map (``debug_state()``) is at hand, it is fed the same rendered observations alongside, so that
the top-down picture and the video show its map as the run's did; its actions are compared with
the stored ones, and its map is dropped if they ever differ (the stored actions always drive
the replay). The replayed row is checked against the stored one.

A run folder is data, never code: the agent alongside is a built-in one that run.json names
(our code, its recorded config read as the TOML it is), or the agent the user names with
``--agent``. A plug-in that run.json names is never imported from there: whoever sent the
folder chose that name and its config text.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sgolam_cli.agents.base import is_privileged
from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_proxy import Isolation, close_agent, is_plugin, open_agent
from sgolam_cli.eval.isolation.sandbox import sandbox_problem
from sgolam_cli.eval.runfolder.files import write_in
from sgolam_cli.eval.runfolder.folder import (RESULTS_FILE, ResultsLog, check_noise_key, is_privileged_run, read_meta,
                                        recorded_path, run_track)
from sgolam_cli.eval.runner import ACTION_DIGITS, EpisodeOutcome, EpisodeRunner, RunSpec
from sgolam_cli.task.metrics import METRICS
from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY
from sgolam_cli.world.dataset.episodes import Episode, EpisodeSet, load_episodes

CHECKED = ("steps", "path_length", "collisions", "goals_found", "end_reason", "failure", "goals", *METRICS)


class ReplayEnded(RuntimeError):
    """The stored actions ran out before the episode ended (the run's episode ended in an error)."""


def stored_seen(row: dict[str, Any]) -> list[int | None] | None:
    """The goals' first-seen steps of a results line (None for a line of an older sgolam), for
    a replay that does not render: what was in view needs the frames, so it is taken as stored
    and the failure reason recomputed from it and the replay."""
    goals = row.get("goals")
    return [g["first_seen_step"] for g in goals] if goals is not None else None


def decode_actions(text: str, source: str = "actions") -> list[int]:
    """'1123' -> [1, 1, 2, 3]; anything but the digits 0-3 is an InputError."""
    bad = set(text) - set(ACTION_DIGITS)
    if bad:
        raise InputError(source, f"holds {''.join(sorted(bad))!r}, not actions 0-3", fix="re-run the episode")
    return [int(c) for c in text]


class ReplayAgent:
    """Plays stored actions back; optionally shadows the run's agent to show its map.

    Args:
        actions: the stored actions, one per step.
        shadow: the run's agent, rebuilt; it sees every observation and its debug_state() is
            shown while its actions agree with the stored ones.
    """

    def __init__(self, actions: list[int], shadow: Any = None):
        self.actions, self.shadow = actions, shadow
        self.diverged_at: int | None = None  # step at which the shadow acted otherwise
        self.rebuild_error = ""  # why the run's agent could not be rebuilt as a shadow, if it could not
        self.uses_ground_truth = is_privileged(shadow)  # so that the shadow is reset with the ground truth
        if callable(getattr(shadow, "debug_state", None)):
            self.debug_state = self._shadow_state

    def reset(self, task_info: Any, ground_truth: Any = None) -> None:
        self.step = 0
        if self.shadow is not None:
            if self.uses_ground_truth:
                self.shadow.reset(task_info, ground_truth=ground_truth)
            else:
                self.shadow.reset(task_info)

    def act(self, observations: dict) -> int:
        if self.step >= len(self.actions):
            raise ReplayEnded(f"the run stored {len(self.actions)} actions and the episode was not over")
        action = self.actions[self.step]
        self.step += 1
        if self.shadow is not None:
            if int(self.shadow.act(observations)) != action:
                self.shadow, self.diverged_at = None, self.step
        return action

    def _shadow_state(self) -> dict | None:
        return self.shadow.debug_state() if self.shadow is not None else None


@dataclass
class ShowResult:
    """What `sgolam show` did: the files written, how the replay differs from the run, notes."""

    files: list[Path] = field(default_factory=list)
    mismatches: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    outcome: EpisodeOutcome | None = None


def find_row(run_dir: Path, episode_id: str) -> dict[str, Any]:
    """The results line of one episode of a run, with its actions."""
    rows = ResultsLog(Path(run_dir)).rows()
    row = next((r for r in rows if r.get("episode_id") == episode_id), None)
    source = Path(run_dir) / RESULTS_FILE
    if row is None:
        known = ", ".join(r["episode_id"] for r in sorted(rows, key=lambda r: r["index"])[:5])
        raise InputError(source, f"no episode {episode_id!r} in this run",
                         fix=f"use an id the run holds ({known}{', ...' if len(rows) > 5 else ''})" if rows
                         else "run `sgolam eval` first")
    if "actions" not in row:
        raise InputError(source, f"the line of {episode_id} stores no actions (written by an older sgolam?)",
                         fix="re-run the episode with `sgolam eval ... --ids " + episode_id + "`")
    return row


def run_episode_set(meta: dict[str, Any], episodes: Path | None, root: Path | None) -> tuple[EpisodeSet, Path]:
    """The run's episode file (checked against the hash in run.json) and its scenes root."""
    root = recorded_path(meta, "scenes_root", root)
    path = recorded_path(meta, "episodes_file", episodes)
    episode_set = load_episodes(path, root)
    if meta.get("episodes_sha256") and episode_set.sha256 != meta["episodes_sha256"]:
        raise InputError(path, "is not the episode file of the run (its sha256 differs from run.json's)",
                         fix="give the run's episode file with --episodes")
    return episode_set, root


def run_episode_of(meta: dict[str, Any], row: dict[str, Any], episodes: Path | None,
                   root: Path | None) -> tuple[Episode, Path]:
    """The run's episode of a row (checked against the run's episode file hash) and the scenes root."""
    episode_set, root = run_episode_set(meta, episodes, root)
    path = episode_set.path
    index = int(row["index"])
    if index >= len(episode_set.episodes) or episode_set.episodes[index].episode_id != row["episode_id"]:
        raise InputError(path, f"holds no episode {row['episode_id']} at index {index}",
                         fix="give the run's episode file with --episodes")
    return episode_set.episodes[index], root


@dataclass(frozen=True)
class ShownAgent:
    """The agent the user names to draw its map in a replay (``sgolam show --agent``), and its
    config file; without a config, the run's recorded config text when it is the run's agent."""

    agent: str
    config: Path | None = None


def load_run_agent(meta: dict[str, Any], named: ShownAgent | None = None) -> Any:
    """The agent to run alongside a replay, or None: the named one, else the run's own only if it
    is built in (a plug-in that run.json names is code from the folder's author). The recorded
    config text is written to a temporary file for it when no config is named; a plug-in runs in
    its own process, given the ground truth only if the run was privileged."""
    spec = named.agent if named else meta["agent"]
    if named is None and is_plugin(spec):
        return None
    config = named.config if named else None
    temporary = None
    if config is None and spec == meta["agent"] and meta.get("agent_config_text"):
        suffix = Path(meta.get("agent_config") or "config.toml").suffix
        with tempfile.NamedTemporaryFile("w", suffix=suffix, prefix="sgolam-config-", delete=False) as f:
            f.write(meta["agent_config_text"])
        config = temporary = Path(f.name)
    try:
        isolation = Isolation(allow_privileged=is_privileged_run(meta), sandbox=sandbox_problem() is None)
        return open_agent(spec, config, isolation)
    finally:
        if temporary is not None:
            temporary.unlink(missing_ok=True)


def replay(run_dir: Path, episode_id: str, video: bool = False, episodes: Path | None = None,
           root: Path | None = None, named: ShownAgent | None = None,
           noise_key: str = DEFAULT_NOISE_KEY) -> tuple[EpisodeOutcome, dict[str, Any], ReplayAgent]:
    """Replay one episode of a run; returns the replayed outcome (with its pictures), the stored
    row and the replay agent (whose ``diverged_at`` tells whether the agent's map was kept).
    ``named`` is the agent the user named to show its map (``load_run_agent``)."""
    run_dir = Path(run_dir)
    meta = read_meta(run_dir, required=("agent",))
    check_noise_key(meta, noise_key, run_dir)
    row = find_row(run_dir, episode_id)
    actions = decode_actions(row["actions"], f"{run_dir / RESULTS_FILE}: {episode_id}")
    episode, root = run_episode_of(meta, row, episodes, root)
    shadow, rebuild_error = None, ""
    try:  # an agent alongside, to show its map as the run's pictures do
        shadow = load_run_agent(meta, named)
    except InputError as e:
        rebuild_error = str(e)
    if not callable(getattr(shadow, "debug_state", None)):
        close_agent(shadow)
        shadow = None  # only an agent with a map to show is worth running alongside
    agent = ReplayAgent(actions, shadow)
    agent.rebuild_error = rebuild_error
    render = video or shadow is not None  # a shadow agent needs the images it saw
    rules = run_track(meta, run_dir).rules
    runner = EpisodeRunner(RunSpec(root, meta["agent"], task_config=rules, topdown=True, video=video,
                                   noise_key=noise_key), render=render)
    try:
        seen = None if render else stored_seen(row)  # a replay that draws nothing takes them as stored
        outcome = runner.run(int(row["index"]), episode, agent=agent, stored_seen=seen)
    finally:
        runner.close()
        close_agent(shadow)
    return outcome, row, agent


def differences(replayed: dict[str, Any], stored: dict[str, Any]) -> list[str]:
    """The checked fields where a replayed row differs from the stored one, one line each."""
    return [f"{k}: {stored.get(k)!r} in the run, {replayed.get(k)!r} replayed"
            for k in CHECKED if k in stored and stored.get(k) != replayed.get(k)]


def show_episode(run_dir: Path, episode_id: str, video: bool = False, out_dir: Path | None = None,
                 episodes: Path | None = None, root: Path | None = None,
                 named: ShownAgent | None = None, noise_key: str = DEFAULT_NOISE_KEY) -> ShowResult:
    """Replay an episode of a finished run and write its top-down picture (and video) again.

    Writes ``OUT/topdown/<episode_id>.png`` and, with video, ``OUT/videos/<episode_id>.mp4``;
    OUT is the run folder unless out_dir is given.
    """
    outcome, row, agent = replay(run_dir, episode_id, video, episodes, root, named, noise_key)
    meta = read_meta(Path(run_dir))
    result = ShowResult(outcome=outcome)
    result.mismatches = differences(outcome.row, row)
    if outcome.error and row.get("end_reason") != "error":
        result.mismatches.append("the replay failed: " + outcome.error.strip().splitlines()[-1])
    if agent.rebuild_error:
        result.notes.append("no agent map in the pictures: the run's agent cannot be built here "
                            f"({agent.rebuild_error})")
    elif named is None and is_plugin(meta["agent"]):
        result.notes.append(f"no agent map in the pictures: the run's agent {meta['agent']!r:.80} is a plug-in, "
                            "never imported from a run folder; name it with --agent to draw its map")
    elif agent.diverged_at is not None:
        result.notes.append(f"the agent's map stops at step {agent.diverged_at}: the rebuilt agent acted "
                            "otherwise than the stored actions from there (changed code or config?)")
    target = Path(out_dir) if out_dir else Path(run_dir)
    for name, data in outcome.files.items():
        write_in(target, name, data)
        result.files.append(target / name)
    return result
