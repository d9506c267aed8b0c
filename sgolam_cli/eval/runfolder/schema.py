"""What a results line and a run.json must hold, field by field; and a results line's fields
each defined once (``ROW``): how the worker makes it, its check, and the table it shows in.

A run folder is the user's to edit (and a crash can cut its last line), so nothing read back from
it is trusted: a resume, the tables and every command on finished runs read it through these
checks. Each check says what is wrong in a few words, naming the field.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from sgolam_cli.field_reader import is_integer, is_number
from sgolam_cli.task.failures import FAILURE_REASONS, failure_reason
from sgolam_cli.task.metrics import END_REASONS, METRICS
from sgolam_cli.task.multion import EpisodeRecord
from sgolam_cli.task.spec import ACTIONS
from sgolam_cli.world.dataset.episodes import Episode, is_plain_id

NUMBER_LIMIT = 1e9  # no count, length or time of an episode comes near it
ACTION_CHARS = frozenset(str(a) for a in ACTIONS)  # one digit per step, as runner.encode_actions writes


def _count(v: Any) -> bool:
    return is_integer(v) and 0 <= v <= NUMBER_LIMIT


Check = tuple[Callable[[Any], bool], str]
FRACTION: Check = (lambda v: is_number(v, 0, 1), "a number in [0, 1]")
LENGTH: Check = (lambda v: is_number(v, 0, NUMBER_LIMIT), "a number >= 0")
COUNT: Check = (_count, "a whole number >= 0")
TEXT: Check = (lambda v: isinstance(v, str), "a string")

GOAL_FIELDS: dict[str, Check] = {  # of each goal of a line's "goals" (goal_facts); null where none
    **{k: (lambda v: v is None or _count(v), "null or a whole number >= 0")
       for k in ("first_seen_step", "first_near_step", "found_step")},
    "wrong_found_distance": (lambda v: v is None or LENGTH[0](v), "null or a number >= 0"),
}


def _goal_list(v: Any) -> bool:
    return isinstance(v, list) and all(isinstance(g, dict) and set(g) == set(GOAL_FIELDS) and
                                       all(test(g[k]) for k, (test, _) in GOAL_FIELDS.items()) for g in v)


def goal_facts(record: EpisodeRecord) -> list[dict[str, Any]]:
    """Per goal, in order: the first step it was in view and within reach (as the current goal),
    the step FOUND found it, and for the goal of a wrong FOUND the geodesic distance then [m];
    None where there is none."""
    facts = []
    for j in range(record.num_goals):
        wrong = (record.wrong_found_distance if record.end_reason == "wrong_found" and j == len(record.found_steps)
                 and math.isfinite(record.wrong_found_distance) else None)
        facts.append({"first_seen_step": record.first_seen_steps[j], "first_near_step": record.first_near_steps[j],
                      "found_step": record.found_steps[j] if j < len(record.found_steps) else None,
                      "wrong_found_distance": None if wrong is None else round(wrong, 6)})
    return facts


@dataclass(frozen=True)
class Finished:
    """What a results line is made of: an episode's record and what its worker knows of the run
    (the agent's name, the wall and CPU time it took, its actions as ``runner.encode_actions``
    writes them, the only thing ``sgolam show`` needs to replay it)."""

    index: int  # position in the episode file
    agent: str
    record: EpisodeRecord
    wall_time_s: float
    cpu_time_s: float
    actions: str


EPISODES, TIMING = "episodes.csv", "timing.csv"  # the tables a field is a column of


@dataclass(frozen=True)
class RowField:
    """One field of a results line: how it is made, its check, the tables it is a column of, and
    its type there (str for text, read back as such).

    since: lines of an older sgolam lack it; when present it is checked as the others.
    """

    name: str
    value: Callable[[Finished], Any]
    check: Check
    tables: tuple[str, ...] = ()
    dtype: type = float
    since: bool = False


def _geodesic(f: Finished) -> float:
    return float(sum(f.record.legs))


# In the order of the tables' columns.
ROW: tuple[RowField, ...] = (
    RowField("index", lambda f: f.index, COUNT, dtype=int),
    RowField("episode_id", lambda f: f.record.episode_id,
             (lambda v: isinstance(v, str) and is_plain_id(v), "a plain episode id"), (EPISODES, TIMING), str),
    RowField("scene_id", lambda f: f.record.scene_id, TEXT, (EPISODES,), str),
    RowField("agent", lambda f: f.agent, TEXT, (EPISODES,), str),
    RowField("num_goals", lambda f: f.record.num_goals, (lambda v: _count(v) and v >= 1, "a whole number >= 1"),
             (EPISODES,), int),
    RowField("success", lambda f: int(f.record.metrics.success), (lambda v: is_integer(v) and v in (0, 1), "0 or 1"),
             (EPISODES,), int),
    *(RowField(m, lambda f, m=m: round(getattr(f.record.metrics, m), 6), FRACTION, (EPISODES,))
      for m in METRICS if m != "success"),
    RowField("steps", lambda f: f.record.steps, COUNT, (EPISODES, TIMING), int),
    RowField("path_length", lambda f: round(f.record.path_length, 6), LENGTH, (EPISODES,)),
    RowField("geodesic_distance", lambda f: round(_geodesic(f), 6), LENGTH, (EPISODES,)),
    RowField("goals_found", lambda f: len(f.record.found_at), COUNT, (EPISODES,), int),
    RowField("end_reason", lambda f: f.record.end_reason,
             (lambda v: v in END_REASONS, "one of " + ", ".join(END_REASONS)), (EPISODES,), str),
    RowField("failure", lambda f: failure_reason(f.record),
             (lambda v: v == "" or v in FAILURE_REASONS, "empty or one of " + ", ".join(FAILURE_REASONS)),
             (EPISODES,), str, since=True),
    RowField("collisions", lambda f: f.record.collisions, COUNT, (EPISODES,), int),
    RowField("geodesic_euclidean_ratio", lambda f: round(_geodesic(f) / f.record.euclidean_distance, 6)
             if f.record.euclidean_distance else 0.0, LENGTH, (EPISODES,)),
    RowField("wall_time_s", lambda f: round(f.wall_time_s, 4), LENGTH, (TIMING,)),
    RowField("cpu_time_s", lambda f: round(f.cpu_time_s, 4), LENGTH, (TIMING,), since=True),
    RowField("actions", lambda f: f.actions,
             (lambda v: isinstance(v, str) and set(v) <= ACTION_CHARS, "actions 0-3, one digit a step"), dtype=str,
             since=True),
    RowField("goals", lambda f: goal_facts(f.record),
             (_goal_list, "a list of goals, each with " + ", ".join(GOAL_FIELDS)), dtype=list, since=True),
)
ROW_FIELDS: dict[str, Check] = {f.name: f.check for f in ROW if not f.since}
# Lines of an older sgolam lack these; when present they are checked as the others.
OPTIONAL_ROW_FIELDS: dict[str, Check] = {f.name: f.check for f in ROW if f.since}
FAILURE_FIELDS = ("failure", "goals")  # what lines of an sgolam before failure reasons lack


def make_row(finished: Finished) -> dict[str, Any]:
    """The results line of a finished episode: every field of ``ROW``, made as it says."""
    return {f.name: f.value(finished) for f in ROW}


def table_columns(table: str) -> tuple[str, ...]:
    """The columns of a table (EPISODES, TIMING), in order."""
    return tuple(f.name for f in ROW if table in f.tables)


def _field_problem(obj: Mapping[str, Any], key: str, check: Check) -> str | None:
    test, expected = check
    value = obj[key]
    try:
        ok = test(value)
    except TypeError:  # an unhashable value tested for membership
        ok = False
    return None if ok else f"{key} is {value!r:.40}, not {expected}"


def row_problem(row: Any, episodes: Mapping[int, Episode] | None = None) -> str | None:
    """What is wrong with a results line (parsed), or None; with ``episodes`` (index -> episode
    of the run's selection) also a line that is not of an episode at that index of the run."""
    if not isinstance(row, dict):
        return f"a {type(row).__name__}, not an object"
    missing = [k for k in ROW_FIELDS if k not in row]
    if missing:
        return "no " + ", ".join(missing[:3]) + (" ..." if len(missing) > 3 else "")
    for key, check in ROW_FIELDS.items():
        problem = _field_problem(row, key, check)
        if problem:
            return problem
    for key, check in OPTIONAL_ROW_FIELDS.items():
        problem = key in row and _field_problem(row, key, check)
        if problem:
            return problem
    if row["goals_found"] > row["num_goals"]:
        return f"goals_found {row['goals_found']} is more than num_goals {row['num_goals']}"
    if "goals" in row and len(row["goals"]) != row["num_goals"]:
        return f"goals holds {len(row['goals'])} goals, not num_goals {row['num_goals']}"
    if episodes is None:
        return None
    episode = episodes.get(row["index"])
    if episode is None:
        return f"index {row['index']} is not in the run's selection"
    for key, value in (("episode_id", episode.episode_id), ("scene_id", episode.scene_id),
                       ("num_goals", episode.num_goals)):
        if row[key] != value:
            return f"{key} {row[key]!r:.40} is not {value!r}, the episode at index {row['index']}"
    return None


OPTIONAL_TEXT: Check = (lambda v: v is None or isinstance(v, str), "a string or null")
# The fields of run.json that commands read back; a run.json may hold others (they are not read).
META_FIELDS: dict[str, Check] = {
    **{k: TEXT for k in ("agent", "agent_config_text", "agent_config_sha256", "episodes_file",
                         "episodes_file_resolved", "episodes_sha256", "scenes_root", "scenes_root_resolved",
                         "backend", "noise_key_sha256", "agent_seed")},
    "agent_config": OPTIONAL_TEXT,
    "privileged": (lambda v: isinstance(v, bool), "true or false"),
    "sandbox": (lambda v: v is None or isinstance(v, bool), "true, false or null"),
    "episodes_selected": COUNT,
    "selection": (lambda v: isinstance(v, dict), "an object"),
    "seeds": (lambda v: isinstance(v, list) and all(map(is_integer, v)), "a list of whole numbers"),
    "track": (lambda v: isinstance(v, dict) and isinstance(v.get("name"), str), "an object with a name"),
    "scenes_sha256": (lambda v: isinstance(v, dict) and all(isinstance(k, str) and isinstance(h, str)
                                                             for k, h in v.items()), "an object of scene id -> hash"),
    "agent_code": (lambda v: v is None or isinstance(v, dict), "an object or null"),
    "gl": (lambda v: isinstance(v, list) and all(isinstance(g, dict) and all(isinstance(x, str) for x in g.values())
                                                 for g in v), "a list of objects of strings"),
}


def meta_problem(meta: Any) -> tuple[str, str] | None:
    """(field, problem) of the first field of a parsed run.json that is not what this tool
    writes, or None ("" as the field for a document that is not an object)."""
    if not isinstance(meta, dict):
        return "", f"expected a JSON object, got {type(meta).__name__}"
    for key, check in META_FIELDS.items():
        problem = key in meta and _field_problem(meta, key, check)
        if problem:
            return key, problem
    return None
