"""The run folder of ``sgolam eval --out DIR``: its files, and every read and write of them.

    run.json        what the run needs to be reproduced, written when it starts; the GL its
                    workers drew with (``gl``) is added as they report it
    results.jsonl   one line per finished episode, appended and synced at once, so a killed run
                    keeps whole rows (and resumes from them); each also holds the episode's actions
    errors.log      the traceback of every episode that ended in an error
    episodes.csv    one row per episode, only what the agent and the episodes determine (so the
                    same run twice gives byte-identical files), in episode file order
    timing.csv      wall-clock and CPU times per episode, which vary from run to run
    summary.csv     means with 95 % intervals per number of goals
    topdown/<episode_id>.png, videos/<episode_id>.mp4   pictures
    run.lock        locked (flock) by the eval that is running in the folder, holding its pid

Every file is written whole or not at all (under a temporary name, then renamed), but for the
log, whose lines are appended: a line cut by a crash or disk full is dropped when the log is
read, as is any line that is not a valid row of the run (``run_schema``), with a warning naming
the lines; two valid lines of one episode make the log untrustworthy and are refused.

Nothing in a run folder is followed out of it: its files and picture folders are opened without
following symbolic links (``run_files`` for writes), a link where one belongs is refused, and
what is read back is capped in size.

Every command that looks at finished runs (``leaderboard``, ``compare``, ``show``) reads them
here, so a wrong path, a killed run or a folder written by an older version with fewer columns
gets the same message everywhere: the file, what is missing, and to re-run ``sgolam eval``.
"""

from __future__ import annotations

import fcntl
import io
import json
import os
import shutil
import stat
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import IO, Any

import pandas as pd

from sgolam_cli.errors import InputError
from sgolam_cli.eval.runfolder.files import PART, WriteFailed, write_file
from sgolam_cli.eval.runfolder.schema import (EPISODES, FAILURE_FIELDS, ROW, TIMING, meta_problem, row_problem,
                                              table_columns)
from sgolam_cli.json_files import read_json
from sgolam_cli.user_files import MAX_FILE_BYTES, open_nofollow, read_capped, refuse_link
from sgolam_cli.task.failures import FAILURE_REASONS
from sgolam_cli.task.metrics import END_REASONS, METRICS
from sgolam_cli.task.noise_seeds import EPISODE_SEED_RULE, key_sha256
from sgolam_cli.task.spec import GOAL_LIST_SENSOR
from sgolam_cli.task.tracks import DEFAULT_TRACK, TRACKS, Track, get_track
from sgolam_cli.world.dataset.episodes import PLAIN_ID_FIX, Episode, is_plain_id

RUN_FILE = "run.json"
RESULTS_FILE = "results.jsonl"
ERRORS_FILE = "errors.log"
EPISODES_FILE = "episodes.csv"
TIMING_FILE = "timing.csv"
SUMMARY_FILE = "summary.csv"
LOCK_FILE = "run.lock"
PICTURE_FOLDERS = ("topdown", "videos")
MAX_LINE_BYTES = 64 * 2**10  # a results line is about 3 kB (2,500 actions at most): longer is no row
# A results line is at most about 4 kB, an episode about 1 kB, so an episode file under its cap
# gives a log of at most four times that cap.
MAX_RESULTS_BYTES = 4 * MAX_FILE_BYTES

EPISODE_COLUMNS = table_columns(EPISODES)
TIMING_COLUMNS = table_columns(TIMING)


def ci_column(metric: str) -> str:
    """The summary column of a metric's 95 % interval half-width."""
    return f"{metric}_ci"


def failure_column(reason: str) -> str:
    """The summary column counting the episodes that failed for a reason (``task.failures``)."""
    return f"failure_{reason}"


# A k's means are taken over its ``scored`` episodes, those that did not end in an error (an
# error is no score of the agent's); ``episodes`` counts them all.
SUMMARY_MEANS = ("num_goals", "episodes", *METRICS, *map(ci_column, METRICS))
SUMMARY_COLUMNS = ("num_goals", "episodes", "scored", *SUMMARY_MEANS[2:], *(f"ended_{r}" for r in END_REASONS),
                   *map(failure_column, FAILURE_REASONS))
TEXT_COLUMNS = tuple(f.name for f in ROW if f.tables and f.dtype is str)  # read back as strings
EPISODE_KEY_COLUMNS = ("episode_id", "num_goals", *METRICS)  # what a comparison of runs needs
RERUN = "re-run `sgolam eval` with this version"


def episode_file(episode_id: str, folder: str, suffix: str) -> str:
    """The name, relative to the run folder, of an episode's picture: ``folder/<episode_id><suffix>``.

    Every path built from an episode id goes through here. Ids are plain names (the episode
    file's rule, ``world.episodes.is_plain_id``: no '/', no leading '.'), so the name is one
    file inside ``folder``; any other id is refused rather than turned into a path.
    """
    if not is_plain_id(episode_id):
        raise InputError("episode id", f"{episode_id!r:.60} is not a plain name", fix=PLAIN_ID_FIX)
    return f"{folder}/{episode_id}{suffix}"


def topdown_name(episode_id: str) -> str:
    """The top-down picture of an episode, relative to the run folder."""
    return episode_file(episode_id, "topdown", ".png")


def video_name(episode_id: str, suffix: str) -> str:
    """The video of an episode (suffix ".mp4" or ".avi"), relative to the run folder."""
    return episode_file(episode_id, "videos", suffix)


OWN_NAMES = (RUN_FILE, RESULTS_FILE, ERRORS_FILE, EPISODES_FILE, TIMING_FILE, SUMMARY_FILE, LOCK_FILE,
             *PICTURE_FOLDERS)


def refuse_links(out_dir: Path) -> None:
    """Refuse a run folder in which a file or folder of the run is a symbolic link."""
    for name in OWN_NAMES:
        refuse_link(Path(out_dir) / name)


def remove_partial_files(out_dir: Path) -> None:
    """Delete the files a killed run was writing (their temporary names), only where it writes
    (a link among those folders was refused by ``prepare_out_dir``; a leftover that is a link is
    removed itself, never its target)."""
    refuse_links(out_dir)
    for folder in (out_dir, *(out_dir / f for f in PICTURE_FOLDERS)):
        for leftover in folder.glob("*" + PART):
            leftover.unlink(missing_ok=True)


class RunLock:
    """The run folder held by this process for its run: an exclusive ``flock`` on run.lock, which
    the system drops when the process ends however it ends, so a killed run leaves nothing
    locked. The file holds the pid, for the message of an eval that finds the folder in use.

    Args:
        made: the folder was made for this run (``abandon`` removes it).
    """

    def __init__(self, out_dir: Path, made: bool = False):
        self.path, self.made = out_dir / LOCK_FILE, made
        self._file: IO[str] | None = open(open_nofollow(self.path, os.O_RDWR | os.O_CREAT), "r+")
        try:
            fcntl.flock(self._file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._file.seek(0)
            holder = self._file.read(20).strip() or "?"
            self.release()
            raise InputError(out_dir, f"is in use by process {holder} (another sgolam eval writes there)",
                             fix="wait for it to end, or choose another --out") from None
        self._file.truncate(0)
        self._file.write(f"{os.getpid()}\n")
        self._file.flush()

    def release(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def abandon(self) -> None:
        """Unlock, for a run refused before it started; a folder made for it is removed."""
        if self.made:
            self.path.unlink(missing_ok=True)
        self.release()
        if self.made:
            try:
                self.path.parent.rmdir()
            except OSError:  # it holds something else by now: not ours to delete
                pass


def _holds_other_files(out_dir: Path) -> bool:
    try:
        return out_dir.is_dir() and any(p.name != LOCK_FILE for p in out_dir.iterdir())
    except OSError:  # unreadable: locking it says why
        return False


def prepare_out_dir(out_dir: Path, resume: bool) -> RunLock:
    """Create the run folder, prove it writable and lock it, before any work starts.

    A folder that holds files but no run.json is not a run: it is refused, never written into.
    The lock is held until ``RunLock.release`` (or the process ends).
    """
    refuse_links(out_dir)
    if not resume and not (out_dir / RUN_FILE).exists() and _holds_other_files(out_dir):
        raise InputError(out_dir, "holds files but no run (no run.json), so it is not a run folder",
                         fix="choose a new or empty folder for --out")
    made = not out_dir.exists()
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        lock = RunLock(out_dir, made)  # writing the pid also proves the folder writable
    except OSError as e:
        raise InputError(out_dir, f"cannot write the run folder ({e.strerror})",
                         fix="choose another --out or free some disk space") from None
    started = (out_dir / RUN_FILE).exists()
    if started != resume:
        lock.abandon()
        if started:
            raise InputError(out_dir, "already holds a run", fix="pass --resume to continue it, or choose another --out")
        raise InputError(out_dir, "holds no run to resume", fix="drop --resume to start one here")
    return lock


# Disk a run needs per episode, generously: its results line (the actions of up to 2500 steps),
# a top-down PNG, an MP4 of a long episode; and a margin for the tables.
ROW_BYTES, TOPDOWN_BYTES, VIDEO_BYTES, MARGIN_BYTES = 4_000, 200_000, 8_000_000, 16_000_000


def check_free_space(out_dir: Path, episodes: int, topdown: bool, video: bool) -> None:
    """Refuse to start a run whose results (and pictures) would not fit on the disk."""
    need = MARGIN_BYTES + episodes * (ROW_BYTES + TOPDOWN_BYTES * topdown + VIDEO_BYTES * video)
    free = shutil.disk_usage(out_dir).free
    if free < need:
        raise InputError(out_dir, f"only {free / 1e6:.0f} MB free on its disk; {episodes} episode(s) "
                         f"{'with pictures ' if topdown or video else ''}need about {need / 1e6:.0f} MB",
                         fix="free some disk space, choose another --out, or run fewer episodes (--limit)")


def _run_file(run_dir: Path, name: str) -> Path:
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(run_dir, "no such run folder", fix="give a folder written by `sgolam eval --out`")
    path = run_dir / name
    refuse_link(path)
    if not path.is_file():
        raise InputError(run_dir, f"not a finished run folder (no {name})",
                         fix="give a folder written by `sgolam eval --out`, or re-run it to the end")
    return path


def write_meta(out_dir: Path, meta: dict[str, Any]) -> None:
    write_file(out_dir / RUN_FILE, (json.dumps(meta, indent=1) + "\n").encode())


def record_gl(out_dir: Path, seen: list[dict[str, str]]) -> list[dict[str, str]]:
    """Adds the GL strings workers reported to run.json's ``gl`` (each distinct one once, sorted:
    one entry when every worker drew on the same GL), keeping those of a run resumed; returns them."""
    meta = read_meta(out_dir)
    known = [*meta.get("gl", []), *seen]
    unique = {json.dumps(g, sort_keys=True): g for g in known}
    meta["gl"] = [unique[k] for k in sorted(unique)]
    write_meta(out_dir, meta)
    return meta["gl"]


def read_meta(run_dir: Path, required: tuple[str, ...] = (), fix: str = RERUN) -> dict[str, Any]:
    """A run's run.json, its fields checked (``run_schema.META_FIELDS``) and the keys in
    ``required`` checked to be present."""
    path = _run_file(run_dir, RUN_FILE)
    meta = read_json(path, fix=fix, follow=False)
    problem = meta_problem(meta)
    if problem:
        raise InputError(path, problem[1], field=problem[0] or None, fix=fix)
    missing = [k for k in required if not meta.get(k)]
    if missing:
        raise InputError(path, f"missing fields {', '.join(missing)} (written by an older sgolam?)", fix=fix)
    return meta


def recorded_track(meta: dict[str, Any]) -> dict[str, Any]:
    """The rules of a run's track as its run.json records them; a run of an older sgolam, which
    recorded none, ran MultiON 2021's, and one whose track records no goal sensor handed its
    agent the goal list and our ids (GOAL_LIST_SENSOR), the only sensor then."""
    track = meta.get("track") or TRACKS[DEFAULT_TRACK].describe()
    sensor = track.get("goal_sensor") if meta.get("track") else None
    return {**track, "goal_sensor": sensor or GOAL_LIST_SENSOR}


def goal_sensor_rule(meta: dict[str, Any]) -> str:
    """Which goal sensor a run's agent read (``TaskConfig.goal_sensor``)."""
    return str(recorded_track(meta)["goal_sensor"])


def is_goal_list_run(meta: dict[str, Any]) -> bool:
    """Whether a run's agent was handed the goal list and our ids, which MultiON's agents were
    not (the goal-list track, or a run of an older sgolam)."""
    return goal_sensor_rule(meta) == GOAL_LIST_SENSOR


def run_track(meta: dict[str, Any], path: Path) -> Track:
    """The track a run ran on, with the goal sensor its agent read, to replay it on the same rules."""
    track = get_track(recorded_track(meta)["name"], f"{path} (track)")
    return replace(track, rules=replace(track.rules, goal_sensor=goal_sensor_rule(meta)))


def recorded_path(meta: dict[str, Any], key: str, given: str | Path | None = None) -> Path:
    """A path run.json records (``episodes_file``, ``scenes_root``): the one given instead, else the
    recorded one as written or, if that is not there (the run was made in another folder), as
    resolved then (``<key>_resolved``); the one written when neither exists, for the message."""
    if given:
        return Path(given)
    paths = [Path(c) for c in (meta.get(key), meta.get(f"{key}_resolved")) if c]
    if not paths:
        raise InputError(RUN_FILE, f"records no {key}", field=key, fix=RERUN)
    return next((p for p in paths if p.exists()), paths[0])


def is_unsandboxed_run(meta: dict[str, Any]) -> bool:
    """Whether a run's plug-in ran outside the sandbox (--no-sandbox, or none here); built-in
    agents and runs of an older sgolam, which recorded nothing, read as not."""
    return meta.get("sandbox") is False


def is_privileged_run(meta: dict[str, Any]) -> bool:
    """Whether a run's agent took the task's ground truth; runs of an older sgolam, which did
    not record it, read as not privileged."""
    return meta.get("privileged") is True


RESUME_KEYS = {"agent": "agent", "agent_config_sha256": "agent config", "episodes_sha256": "episode file",
               "selection": "episode selection", "scenes_root": "scenes folder"}
# Recorded since this version: a run of an older sgolam that lacks one resumes as before.
RESUME_KEYS_SINCE = {"agent_code": "plug-in code", "privileged": "privileged channel (--allow-privileged)",
                     "noise_key_sha256": "noise key (--noise-key)", "sandbox": "sandbox (--no-sandbox)"}


def agent_seed_rule(meta: dict[str, Any]) -> str:
    """How a run's agents were told their seeds (``noise_seeds.agent_seed``): a run of an older
    sgolam, which did not record it, told them the episode's seed itself."""
    return str(meta.get("agent_seed", EPISODE_SEED_RULE))


def check_noise_key(meta: dict[str, Any], key: str, source: Path) -> None:
    """Refuse to replay a run with another noise key than its own (its hash in run.json): the
    actuation noise moves the agent, so the replay would not be the run's."""
    recorded = meta.get("noise_key_sha256")
    if recorded is not None and recorded != key_sha256(key):
        raise InputError("--noise-key", f"is not the key {source} was run with (its sha256 differs from run.json's)",
                         fix="give the run's --noise-key (or SGOLAM_NOISE_KEY)")


def scene_changes(recorded: dict[str, str], now: dict[str, str]) -> list[str]:
    """The scenes whose files differ from the hashes a run recorded (``scenes_sha256``)."""
    return [scene_id for scene_id in sorted(recorded) if now.get(scene_id) != recorded[scene_id]]


def check_resumable(out_dir: Path, meta: dict[str, Any]) -> None:
    """Refuse to resume a run whose inputs changed, naming what changed."""
    old = read_meta(out_dir, fix="start a new run with another --out")
    if old.get("agent_config") is None and meta.get("agent_config") is None and old.get("agent_config_text") == "":
        # An older sgolam recorded no text for a built-in agent's own config: without a config
        # file then and now, the config counts as the same, as it did then.
        old["agent_config_sha256"] = meta.get("agent_config_sha256")
    changed = [f"{label} ({old.get(key)!r:.40} -> {meta.get(key)!r:.40})"
               for key, label in RESUME_KEYS.items() if old.get(key) != meta.get(key)]
    changed += [label for key, label in RESUME_KEYS_SINCE.items() if key in old and old[key] != meta.get(key)]
    if isinstance(old.get("scenes_sha256"), dict):
        scenes = scene_changes(old["scenes_sha256"], meta.get("scenes_sha256") or {})
        if scenes:
            changed.append(f"the files of scene{'s' if len(scenes) > 1 else ''} " + ", ".join(scenes[:5])
                           + (f" and {len(scenes) - 5} more" if len(scenes) > 5 else ""))
    before, now = ({k: v for k, v in recorded_track(m).items() if k != "goal_sensor"} for m in (old, meta))
    if before != now:
        changed.append(f"track ({before['name']} -> {now['name']})")
    if goal_sensor_rule(old) != goal_sensor_rule(meta):
        changed.append(f"the goal sensor ({goal_sensor_rule(old)} -> {goal_sensor_rule(meta)})")
    changed += _drawing_changes(old, meta)
    if agent_seed_rule(old) != agent_seed_rule(meta):
        changed.append(f"the agents' seeds ({agent_seed_rule(old)} -> {agent_seed_rule(meta)})")
    if changed:
        raise InputError(out_dir, "cannot resume: " + "; ".join(changed) + " changed since the run started",
                         fix="resume with the same inputs, or start a new run with another --out")


PIXEL_VERSIONS = ("mujoco", "PyOpenGL")  # of run.json's versions: they draw the frames the agent acts on


def drawn_by(meta: dict[str, Any]) -> dict[str, str]:
    """What drew a run's frames, as its run.json records it: the PIXEL_VERSIONS and the GL
    renderers ('' where the run does not say, as runs of an older sgolam do not)."""
    versions = meta.get("versions") if isinstance(meta.get("versions"), dict) else {}
    gl = meta.get("gl") if isinstance(meta.get("gl"), list) else []
    renderers = sorted({str(g.get("renderer", "")) for g in gl if isinstance(g, dict)} - {""})
    return {**{name: str(versions.get(name, "")) for name in PIXEL_VERSIONS}, "GL renderer": " + ".join(renderers)}


def _drawing_changes(old: dict[str, Any], meta: dict[str, Any]) -> list[str]:
    """The versions that draw the pixels and differ between a run and its resume (a run of an
    older sgolam that did not record one is not refused for it)."""
    before, now = drawn_by(old), drawn_by(meta)
    return [f"{name} version ({before[name]} -> {now[name]})" for name in PIXEL_VERSIONS
            if before[name] and before[name] != now[name]]


def check_resumable_rows(log: LogRead) -> None:
    """Refuse to resume a run whose logged rows lack fields this version writes (its failure
    reasons): its tables would mix rows with and without them."""
    older = [row for row in log.rows if any(k not in row for k in FAILURE_FIELDS)]
    if older:
        raise InputError(log.path, f"{len(older)} episode(s), {older[0]['episode_id']} first, were logged by an "
                         "older sgolam, without failure reasons (failure, goals)",
                         fix="start a new run with another --out")


@dataclass
class LogRead:
    """The valid rows of a results log, one per episode in the order written, and the lines that
    are not valid rows: (line number from 1, what is wrong)."""

    path: Path
    rows: list[dict[str, Any]] = field(default_factory=list)
    bad_lines: list[tuple[int, str]] = field(default_factory=list)

    def warning(self) -> str | None:
        """One line naming the bad lines (None when there are none)."""
        if not self.bad_lines:
            return None
        numbers = [str(n) for n, _ in self.bad_lines]
        shown = ", ".join(numbers[:10]) + (f" and {len(numbers) - 10} more" if len(numbers) > 10 else "")
        first, why = self.bad_lines[0]
        return (f"{self.path}: line{'s' if len(numbers) > 1 else ''} {shown} {'are' if len(numbers) > 1 else 'is'} "
                f"not a valid row (line {first}: {why}); read as cut by a crash: their episodes run again")


def _lines(f: IO[bytes]) -> Iterator[tuple[int, bytes | None]]:
    """(number, line) of every line of a binary file; a line over MAX_LINE_BYTES comes as None,
    never read whole."""
    number = 0
    while line := f.readline(MAX_LINE_BYTES + 1):
        number += 1
        if len(line) <= MAX_LINE_BYTES:
            yield number, line
            continue
        while line and not line.endswith(b"\n"):
            line = f.readline(MAX_LINE_BYTES + 1)
        yield number, None


def parse_line(line: bytes | None) -> tuple[Any, str | None]:
    """The JSON of a line, or what is wrong with it."""
    if line is None:
        return None, f"longer than {MAX_LINE_BYTES} bytes"
    try:
        return json.loads(line), None
    except ValueError:
        return None, "cut short or not JSON"
    except RecursionError:
        return None, "nested too deeply"


class ResultsLog:
    """Append-only log of finished episodes: one JSON line each, flushed and synced."""

    def __init__(self, out_dir: Path):
        self.path = Path(out_dir) / RESULTS_FILE
        self.errors = Path(out_dir) / ERRORS_FILE

    def append(self, row: dict[str, Any], error: str = "") -> None:
        """Log a finished episode (its traceback first, so that a logged error row has it).

        Raises:
            WriteFailed: a file could not be written; a line it cut is dropped when read.
        """
        line = json.dumps(row, sort_keys=True) + "\n"
        if error:
            try:
                with open(self.errors, "a", opener=open_nofollow) as f:
                    f.write(f"--- {row['episode_id']} ({row['scene_id']})\n{error}\n")
            except OSError as e:
                raise WriteFailed(self.errors, e) from None
        try:
            with open(self.path, "a+b", opener=open_nofollow) as f:
                if f.tell() > 0:  # a line cut by a crash must not swallow the next one
                    f.seek(-1, os.SEEK_END)
                    if f.read(1) != b"\n":
                        line = "\n" + line
                f.write(line.encode())
                f.flush()
                os.fsync(f.fileno())
        except OSError as e:
            raise WriteFailed(self.path, e) from None

    def read(self, episodes: Mapping[int, Episode] | None = None) -> LogRead:
        """The valid rows (``run_schema.row_problem``; with ``episodes``, index -> episode of the
        run's selection, also rows of the episode at their index) and the lines that are not.

        Raises:
            InputError: two valid lines of one episode: the log was written twice or edited, so
                which is the episode's cannot be told.
        """
        found = LogRead(self.path)
        first_line: dict[int, int] = {}
        for number, line in self.lines():
            if line is not None and not line.strip():
                continue  # a blank line is no row, and harmless
            row, problem = parse_line(line)
            problem = problem or row_problem(row, episodes)
            if problem:
                found.bad_lines.append((number, problem))
                continue
            if row["index"] in first_line:
                raise InputError(self.path, f"lines {first_line[row['index']]} and {number} both hold episode "
                                 f"{row['episode_id']} (index {row['index']}): the log was written twice or "
                                 "edited", fix="start the run again with another --out")
            first_line[row["index"]] = number
            found.rows.append(row)
        return found

    def lines(self) -> Iterator[tuple[int, bytes | None]]:
        """(number from 1, line) of the log (none if there is no log); a line over MAX_LINE_BYTES
        comes as None.

        Raises:
            InputError: the log is a link, not a regular file, or over MAX_RESULTS_BYTES.
        """
        try:
            f = open(self.path, "rb", opener=open_nofollow)
        except FileNotFoundError:
            return
        with f:
            info = os.fstat(f.fileno())
            if not stat.S_ISREG(info.st_mode):
                raise InputError(self.path, "is not a regular file", fix="start the run again with another --out")
            if info.st_size > MAX_RESULTS_BYTES:
                raise InputError(self.path, f"is larger than {MAX_RESULTS_BYTES // 2**20} MiB, more than any "
                                 "episode file's run logs", fix="start the run again with another --out")
            yield from _lines(f)

    def rows(self, episodes: Mapping[int, Episode] | None = None) -> list[dict[str, Any]]:
        """The valid rows, one per episode (see ``read``)."""
        return self.read(episodes).rows


def _csv(df: pd.DataFrame, float_format: str | None = None) -> bytes:
    return df.to_csv(index=False, float_format=float_format, lineterminator="\n").encode()


def write_tables(out_dir: Path, episodes: pd.DataFrame, timing: pd.DataFrame, summary: pd.DataFrame) -> None:
    """Write episodes.csv, timing.csv and summary.csv (``reports.run_tables`` computes them),
    each whole or not at all (WriteFailed)."""
    write_file(out_dir / EPISODES_FILE, _csv(episodes, "%.6f"))
    write_file(out_dir / TIMING_FILE, _csv(timing))
    write_file(out_dir / SUMMARY_FILE, _csv(summary, "%.6f"))


def _read_table(run_dir: Path, name: str, needed: tuple[str, ...]) -> pd.DataFrame:
    path = _run_file(run_dir, name)
    data = io.BytesIO(read_capped(path, follow=False))
    try:
        df = pd.read_csv(data, dtype=dict.fromkeys(TEXT_COLUMNS, str))
    except (ValueError, OSError) as e:  # pandas' parser and empty-file errors are ValueErrors
        raise InputError(path, f"unreadable table ({e})", fix=RERUN) from None
    if "failure" in df:  # a success's empty cell, which pandas reads as missing
        df["failure"] = df["failure"].fillna("")
    missing = [c for c in needed if c not in df.columns]
    if missing:
        raise InputError(path, f"missing columns {', '.join(missing)} (written by an older sgolam?)", fix=RERUN)
    unscored = pd.to_numeric(df["scored"], errors="coerce") == 0 if "scored" in df else pd.Series(False, df.index)
    numeric = [c for c in dict.fromkeys((*needed, *EPISODE_COLUMNS, *SUMMARY_COLUMNS))
               if c in df.columns and c not in TEXT_COLUMNS]  # every number the commands read, not only the needed
    for col in numeric:
        values = pd.to_numeric(df[col], errors="coerce")
        bad = values.isna() | (~values.between(0, 1) if col in METRICS else False)  # metrics are fractions
        if col not in ("num_goals", "episodes", "scored"):
            bad &= ~(unscored & values.isna())  # a k whose every episode errored has no means
        if bad.any():
            row = int(bad.to_numpy().nonzero()[0][0])
            what = "not a number" if pd.isna(values.iloc[row]) else "outside [0, 1]"
            raise InputError(path, f"column {col} holds {str(df[col].iloc[row])!r}, {what}, in data row {row + 1}",
                             fix=RERUN)
        df[col] = values
    return df


def read_summary(run_dir: Path) -> pd.DataFrame:
    """A run's summary.csv (one row per number of goals), checked for the means and intervals."""
    return _read_table(run_dir, SUMMARY_FILE, SUMMARY_MEANS)


def read_episodes(run_dir: Path) -> pd.DataFrame:
    """A run's episodes.csv, checked for the id, num_goals and metric columns and for unique ids."""
    df = _read_table(run_dir, EPISODES_FILE, EPISODE_KEY_COLUMNS)
    path = Path(run_dir) / EPISODES_FILE
    if df.empty:
        raise InputError(path, "holds no episodes", fix=RERUN)
    if df["episode_id"].isna().any():
        raise InputError(path, "an episode has an empty episode_id", fix=RERUN)
    dup = df["episode_id"][df["episode_id"].duplicated()]
    if len(dup):
        raise InputError(path, f"episode_id {dup.iloc[0]!r} appears more than once "
                         f"({len(dup)} repeated rows)", fix=RERUN)
    return df
