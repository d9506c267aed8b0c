"""MultiON episodes: the model, the file format (.json / .json.gz) with validation, and loading.

The format follows the MultiON challenge at the top level (``episodes`` plus
``category_to_task_category_id``), with z up and the floor at z = 0. Every field is checked on
load, and a ``scene_id`` must stay inside the scenes folder.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sgolam_cli.categories import CATEGORIES, CATEGORY_IDS, COLOURS, CYLINDER_RADIUS  # noqa: F401  (re-exported)
from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import FieldReader, Wording, is_integer
from sgolam_cli.json_files import read_json_file, write_json
from sgolam_cli.world.scene_store import check_scene_id, load_layout, scene_dir

EPISODES_FIX = "regenerate it with `sgolam episodes generate`"
# Episode ids name files (pictures, videos) and rows of tables: letters, digits, '_', '-', '.',
# starting with a letter or digit, at most ID_LENGTH characters, and not a word that CSV readers
# take for a missing value.
EPISODE_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.\-]*")  # matched whole (fullmatch: "x\n" is no id)
ID_LENGTH = 100
MISSING_WORDS = frozenset({"na", "nan", "null", "none", "nil"})
COORDINATE_LIMIT = 1e4  # [m] as layouts: no house is 10 km across
BOUNDS = (-COORDINATE_LIMIT, COORDINATE_LIMIT)  # of every number of an episode
SEED_LIMIT = 2**63  # seeds are non-negative and fit numpy's 64-bit seed words
PLAIN_ID_FIX = (f"use up to {ID_LENGTH} letters, digits, '_', '-' and '.', starting with a letter or digit, "
                "not NA/NaN/null/None")


def is_plain_id(text: str) -> bool:
    """Whether an episode id is a plain name (EPISODE_ID, at most ID_LENGTH, not a missing-value
    word), as every id of a loaded file is: one file name, one table cell."""
    return bool(EPISODE_ID.fullmatch(text)) and len(text) <= ID_LENGTH and text.lower() not in MISSING_WORDS


@dataclass(frozen=True)
class Goal:
    """A cylinder: category name, centre on the floor [m] and radius [m]."""

    category: str
    position: tuple[float, float, float]
    radius: float = CYLINDER_RADIUS

    @property
    def category_id(self) -> int:
        return CATEGORY_IDS[self.category]

    def to_dict(self) -> dict[str, Any]:
        return {"object_category": self.category, "position": [round(v, 4) for v in self.position],
                "radius": self.radius}


@dataclass(frozen=True)
class Episode:
    episode_id: str
    scene_id: str
    start_position: tuple[float, float, float]
    start_rotation: tuple[float, float, float, float]  # quaternion [x, y, z, w] about z
    goals: tuple[Goal, ...]
    distractors: tuple[Goal, ...]
    geodesic_distances: tuple[float, ...]  # per leg: start -> g1, g1 -> g2, ... [m]
    euclidean_distance: float  # straight-line length of the same chain [m]
    seed: int

    @property
    def num_goals(self) -> int:
        return len(self.goals)

    @property
    def geodesic_distance(self) -> float:
        return float(sum(self.geodesic_distances))

    @property
    def cylinders(self) -> tuple[Goal, ...]:
        return self.goals + self.distractors

    @property
    def start_yaw(self) -> float:
        """Start heading [rad], counter-clockwise from +x."""
        return 2 * math.atan2(self.start_rotation[2], self.start_rotation[3])

    def to_dict(self) -> dict[str, Any]:
        return {
            "episode_id": self.episode_id,
            "scene_id": self.scene_id,
            "start_position": [round(v, 4) for v in self.start_position],
            "start_rotation": [round(v, 6) for v in self.start_rotation],
            "goals": [g.to_dict() for g in self.goals],
            "distractors": [g.to_dict() for g in self.distractors],
            "info": {
                "geodesic_distances": [round(d, 4) for d in self.geodesic_distances],
                "geodesic_distance": round(self.geodesic_distance, 4),
                "euclidean_distance": round(self.euclidean_distance, 4),
                "seed": self.seed,
            },
        }


@dataclass(frozen=True)
class EpisodeSet:
    """Episodes loaded from one file, with the file's content hash (for reproducible runs) and
    the style of the scenes it was made for (None in files from before styles) and the challenge
    track it was made for (None: any; eval refuses a file made for another track than its own)."""

    path: str
    episodes: tuple[Episode, ...]
    sha256: str
    scene_style: str | None = None
    track: str | None = None


def yaw_rotation(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion [x, y, z, w] of a yaw about z, rounded as files store it."""
    return (0.0, 0.0, round(math.sin(yaw / 2), 6), round(math.cos(yaw / 2), 6))


def save_episodes(episodes: list[Episode], path: str | Path, scene_style: str | None = None,
                  distractors: int | None = None, track: str | None = None) -> None:
    """Write episodes as JSON, gzip-compressed when the name ends in .gz (byte-stable), with the
    style of the scenes they were drawn in (so that eval can refuse another world's scenes),
    the number of distractors each episode places, when the set was drawn with one, and the
    track they were made for, when one was named."""
    doc = {"episodes": [e.to_dict() for e in episodes], "category_to_task_category_id": CATEGORY_IDS}
    if scene_style is not None:
        doc["scene_style"] = scene_style
    if distractors is not None:
        doc["distractors"] = distractors
    if track is not None:
        doc["track"] = track
    write_json(doc, path)


def load_episodes(path: str | Path, scenes_root: str | Path | None = None) -> EpisodeSet:
    """Load and validate an episode file; with scenes_root, also check that every scene exists
    and, when the file names the style of its scenes, that every scene is of that style."""
    path = Path(path)
    raw, doc = read_json_file(path, fix=EPISODES_FIX)
    episodes = parse_episodes(doc, str(path))
    style = doc.get("scene_style")
    if style is not None and not isinstance(style, str):
        raise InputError(path, f"expected the name of a scene style, got {style!r:.40}", field="scene_style")
    track = doc.get("track")
    if track is not None and not isinstance(track, str):
        raise InputError(path, f"expected the name of a track, got {track!r:.40}", field="track",
                         fix="name a track of `sgolam eval --help`, or drop the field")
    if scenes_root is not None:
        for i, ep in enumerate(episodes):
            xml = scene_dir(scenes_root, ep.scene_id) / "scene.xml"
            if not xml.is_file():
                raise InputError(path, f"scene {ep.scene_id!r} not found (no {xml})",
                                 field=f"episodes[{i}].scene_id",
                                 fix="generate it with `sgolam scenes generate` or pass --root")
        if style is not None:
            check_scene_styles(path, style, scenes_root, {ep.scene_id for ep in episodes})
    return EpisodeSet(str(path), tuple(episodes), hashlib.sha256(raw).hexdigest(), style, track)


def check_scene_styles(path: Path, style: str, scenes_root: str | Path, scene_ids: set[str]) -> None:
    """Refuses scenes of another style than the file was made for (a clean val run in realistic
    scenes of the same names would measure nothing meaningful)."""
    for scene_id in sorted(scene_ids):
        found = load_layout(scenes_root, scene_id).style.name
        if found != style:
            raise InputError(path, f"made for {style!r} scenes, but {scene_id} under {scenes_root} is {found!r}",
                             field="scene_style", fix=f"pass the --root of the {style} scenes")


def parse_episodes(doc: Any, source: str) -> list[Episode]:
    """Validates an episode document (the parsed JSON of an episode file) field by field.

    Raises:
        InputError: naming ``source``, the field at fault and the fix.
    """
    return _EpisodeParser(source).document(doc)


# How an episode file words its faults (the same wording since before the reader was shared).
EPISODE_WORDING = Wording(wrong_type="expected {want}, got {got} {value!r:.40}",
                          not_a_number="expected a finite number within +-{hi:g}, got {value!r:.40}")


class _EpisodeParser(FieldReader):
    """Validates an episode document field by field, naming the field of every problem."""

    def __init__(self, source: str):
        super().__init__(source, EPISODE_WORDING)

    def episode_id(self, value: Any, fld: str) -> str:
        text = str(value)
        if not is_plain_id(text):
            raise self.fail(fld, f"episode id {text!r:.60} is not a plain name", fix=PLAIN_ID_FIX)
        return text

    def cylinder(self, obj: Any, fld: str) -> Goal:
        if not isinstance(obj, dict):
            raise self.fail(fld, "expected an object with object_category and position")
        cat = self.one_of(obj, "object_category", fld, CATEGORIES, "category")
        pos = self.vector(obj, "position", fld, 3, *BOUNDS)
        radius = self.number(obj.get("radius", CYLINDER_RADIUS), f"{fld}.radius", *BOUNDS)
        if not 0.01 <= radius <= 1.0:
            raise self.fail(f"{fld}.radius", f"{radius} m is outside [0.01, 1.0]")
        return Goal(cat, pos, radius)

    def document(self, doc: Any) -> list[Episode]:
        if not isinstance(doc, dict) or "episodes" not in doc:
            raise self.fail("episodes", "missing: the file must be an object with an 'episodes' list")
        if not isinstance(doc["episodes"], list) or not doc["episodes"]:
            raise self.fail("episodes", "expected a non-empty list of episodes")
        mapping = doc.get("category_to_task_category_id", CATEGORY_IDS)
        if mapping != CATEGORY_IDS:
            raise self.fail("category_to_task_category_id", f"{mapping!r:.80} differs from the benchmark's",
                            fix="use " + json.dumps(CATEGORY_IDS))
        distractors = doc.get("distractors")
        if distractors is not None and not is_integer(distractors):
            raise self.fail("distractors", f"expected the number of distractors per episode, got {distractors!r:.40}")
        episodes, seen = [], {}
        for i, e in enumerate(doc["episodes"]):
            ep = self.episode(e, f"episodes[{i}]")
            if distractors is not None and len(ep.distractors) != distractors:
                raise self.fail(f"episodes[{i}].distractors", f"{len(ep.distractors)} distractors; the file says "
                                f"every episode has {distractors}")
            if ep.episode_id in seen:
                raise self.fail(f"episodes[{i}].episode_id", f"duplicate id {ep.episode_id!r} "
                                f"(also episodes[{seen[ep.episode_id]}])", fix="make episode ids unique")
            seen[ep.episode_id] = i
            episodes.append(ep)
        return episodes

    def episode(self, e: Any, fld: str) -> Episode:
        if not isinstance(e, dict):
            raise self.fail(fld, "expected an episode object")
        episode_id = self.episode_id(self.get(e, "episode_id", fld, (str, int)), f"{fld}.episode_id")
        scene_id = check_scene_id(self.get(e, "scene_id", fld, str), self.source, f"{fld}.scene_id")
        start = self.vector(e, "start_position", fld, 3, *BOUNDS)
        qx, qy, qz, qw = self.vector(e, "start_rotation", fld, 4, *BOUNDS)
        norm = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
        if abs(norm - 1) > 1e-3 or math.hypot(qx, qy) > 1e-3:
            raise self.fail(f"{fld}.start_rotation", f"[{qx}, {qy}, {qz}, {qw}] is not a unit rotation about z",
                            fix="give [0, 0, sin(yaw/2), cos(yaw/2)]")
        goals = self.get(e, "goals", fld, list)
        if not 1 <= len(goals) <= len(CATEGORIES):
            raise self.fail(f"{fld}.goals", f"{len(goals)} goals; an episode has 1 to {len(CATEGORIES)}")
        goals = tuple(self.cylinder(g, f"{fld}.goals[{j}]") for j, g in enumerate(goals))
        distractors = tuple(self.cylinder(g, f"{fld}.distractors[{j}]")
                            for j, g in enumerate(self.get(e, "distractors", fld, list)))
        names = [c.category for c in goals + distractors]
        dup = next((n for n in names if names.count(n) > 1), None)
        if dup:
            raise self.fail(f"{fld}.goals", f"category {dup!r} appears twice among goals and distractors",
                            fix="each cylinder colour exists once per episode")
        info = self.get(e, "info", fld, dict)
        legs = self.get(info, "geodesic_distances", f"{fld}.info", list)
        if len(legs) != len(goals):
            raise self.fail(f"{fld}.info.geodesic_distances", f"{len(legs)} legs for {len(goals)} goals",
                            fix="one distance per goal: start -> g1, g1 -> g2, ...")
        legs = tuple(self.number(d, f"{fld}.info.geodesic_distances[{j}]", *BOUNDS) for j, d in enumerate(legs))
        if any(d <= 0 for d in legs):
            raise self.fail(f"{fld}.info.geodesic_distances", f"{list(legs)} has a non-positive leg")
        seed = self.get(info, "seed", f"{fld}.info", int)
        if not 0 <= seed < SEED_LIMIT:
            raise self.fail(f"{fld}.info.seed", f"seed {seed!r:.40} is outside [0, 2**63)", fix="use a non-negative seed")
        euclid = self.number(info.get("euclidean_distance", 0.0), f"{fld}.info.euclidean_distance", *BOUNDS)
        return Episode(episode_id, scene_id, start, (qx, qy, qz, qw), goals, distractors,
                       legs, euclid, seed)
