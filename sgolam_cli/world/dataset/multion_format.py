"""Episode files in the original MultiON layout (Habitat, y up): read them and write them.

MultiON's episodes are Habitat episode records, in two versions that differ in what their
loaders accept (Habitat builds each record with keyword-only attrs classes, so an unknown field
is an error):

- ``multion2021``, the 2021 challenge's (saimwani/multiON, ``MultiNavDatasetV1`` building
  ``MultiGoalNavEpisode`` and ``MultiGoal``): ``episode_id``, ``scene_id`` (a Matterport3D
  ``.glb`` path), ``start_position`` [x, y, z], ``start_rotation`` [x, y, z, w], ``info``,
  ``goals`` (each ``object_category``, ``position``, ``radius``), ``object_category`` (the goal
  names), ``shortest_paths`` and ``start_room`` (null); at the top
  ``category_to_task_category_id`` and ``category_to_mp3d_category_id``. It has no distractors.
- ``multion2022``, MultiON 2.0's, which the 2022 challenge ran (``MultiObjectNavDatasetV1``
  building ``MultiObjectGoalNavEpisode``): the same episode fields plus ``distractors`` (as
  goals) and ``object_index`` (which its dataclass requires; the challenge's loader sets it to
  0 itself); at the top only ``category_to_task_category_id``.

``multion`` names ``multion2021``. tests/world/test_multion_format.py checks both field by field
against the loaders' code.

Coordinates. Habitat's world frame is right-handed with y up, and an agent with the identity
rotation looks along -z. Ours is right-handed with z up, the floor at z = 0, and yaw 0 looks
along +x. So, as a proper rotation (90 deg about x):

    ours (x, y, z) = habitat (x, -z, y)        habitat (x, y, z) = ours (x, z, -y)

A rotation about Habitat's y is the same rotation about our z, and Habitat's identity heading
(-z, which is our +y) is our yaw 90 deg: ``yaw = habitat_yaw + 90 deg``. With quaternions,
habitat [0, sin(t/2), 0, cos(t/2)] for yaw t + 90 deg is ours [0, 0, (s + c)/sqrt 2, (c - s)/sqrt 2]
with s = sin(t/2), c = cos(t/2); the map is linear, so a round trip is exact.

Heights. Our scenes have one floor at z = 0, so an import drops heights: every point must lie
within ``FLOOR_TOLERANCE`` of the start's height (MultiON places a whole episode on one floor),
and gets z = 0. An export writes y = 0.

Categories. The colours are the same eight, by name; MultiON calls magenta "pink" and numbers
them differently (red 0, green 1, blue 2, yellow 3, white 4, pink 5, black 6, cyan 7; the table
is ``categories.MULTION_CATEGORIES``). Names are translated; an export writes MultiON's
numbering, an import takes names only.

What an export keeps that MultiON has no field for goes into ``info``, which both loaders keep
as it is: ``info.geodesic_distances`` (per leg), ``info.seed`` and, for multion2021,
``info.distractors``. An import reads either version; it uses these when present, otherwise it
computes the legs with our exact geodesics in the scene (so the scene must exist under the
scenes root) and derives a seed from the scene and episode ids.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any

from sgolam_cli.categories import FROM_MULTION, MULTION_CATEGORY_IDS, TO_MULTION
from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import FieldReader, Wording, is_integer, is_real
from sgolam_cli.json_files import read_json, write_json
from sgolam_cli.world.dataset.generator import scene_samplers, scene_style
from sgolam_cli.world.dataset.episodes import CATEGORY_IDS, CYLINDER_RADIUS, EPISODES_FIX, Episode, Goal, parse_episodes
from sgolam_cli.world.scene_store import check_scene_id, load_layout, scene_xml

FLOOR_TOLERANCE = 1.0  # [m]: how far a point's height may be from the start's (one floor)
SQRT_HALF = math.sqrt(0.5)
MULTION_FORMATS = ("multion2021", "multion2022")
FORMAT_ALIASES = {"multion": "multion2021"}  # what --format multion meant before there were two

# Computes the legs of an episode in our frame: (scene_id, start xy, goals, distractors) -> [m]
LegsFunction = Callable[[str, tuple[float, float], tuple[Goal, ...], tuple[Goal, ...]], list[float]]


# --- coordinates ---

def to_habitat_position(p: Sequence[float]) -> list[float]:
    """Habitat [x, y, z] (y up) of our (x, y, z) (z up) [m]."""
    x, y, z = p
    return [x, z, 0.0 - y]


def from_habitat_position(p: Sequence[float]) -> tuple[float, float, float]:
    """Our (x, y, z) (z up) of a Habitat [x, y, z] (y up) [m]."""
    x, y, z = p
    return (x, 0.0 - z, y)


def to_habitat_rotation(q: Sequence[float]) -> list[float]:
    """Habitat's [x, y, z, w] rotation about y of our [x, y, z, w] rotation about z."""
    s, c = q[2], q[3]  # sin and cos of half our yaw
    return [0.0, (s - c) * SQRT_HALF, 0.0, (s + c) * SQRT_HALF]


def from_habitat_rotation(q: Sequence[float]) -> tuple[float, float, float, float]:
    """Our [x, y, z, w] rotation about z of Habitat's [x, y, z, w] rotation about y."""
    s, c = q[1], q[3]  # sin and cos of half Habitat's yaw
    return (0.0, 0.0, (s + c) * SQRT_HALF, (c - s) * SQRT_HALF)


# --- export ---

def to_multion(episodes: Sequence[Episode], version: str = "multion2021") -> dict[str, Any]:
    """The MultiON document of our episodes in a version's fields (one of MULTION_FORMATS; see the
    module docstring)."""
    if version not in MULTION_FORMATS:
        raise ValueError(f"unknown MultiON version {version!r}; expected one of {MULTION_FORMATS}")
    later = version == "multion2022"

    def cylinder(g: Goal) -> dict[str, Any]:
        return {"object_category": TO_MULTION[g.category], "position": to_habitat_position(g.position),
                "radius": g.radius}

    def episode(ep: Episode) -> dict[str, Any]:
        distractors = [cylinder(g) for g in ep.distractors]
        info = {"geodesic_distance": round(ep.geodesic_distance, 4), "euclidean_distance": ep.euclidean_distance,
                "geodesic_distances": list(ep.geodesic_distances), "seed": ep.seed}
        doc = {"episode_id": ep.episode_id, "scene_id": ep.scene_id,
               "start_position": to_habitat_position(ep.start_position),
               "start_rotation": to_habitat_rotation(ep.start_rotation),
               "info": info if later else {**info, "distractors": distractors},
               "goals": [cylinder(g) for g in ep.goals],
               "object_category": [TO_MULTION[g.category] for g in ep.goals],
               "shortest_paths": None, "start_room": None}
        return {**doc, "distractors": distractors, "object_index": 0} if later else doc

    categories = {"category_to_task_category_id": MULTION_CATEGORY_IDS}
    if not later:
        categories["category_to_mp3d_category_id"] = MULTION_CATEGORY_IDS  # 2021's loader asserts both
    return {"episodes": [episode(ep) for ep in episodes], **categories}


def save_multion(episodes: Sequence[Episode], path: str | Path, version: str = "multion2021") -> Path:
    """Writes episodes in a MultiON version's layout, gzip-compressed when the name ends in .gz (byte-stable)."""
    return write_json(to_multion(episodes, version), path)


# --- import ---

def scene_map_lookup(scene_map: Mapping[str, str], scene_id: str) -> str:
    """Our scene id for a MultiON scene id: its entry by full id, else by file stem, else itself.

    The stem of ``mp3d/2azQ1b91cZZ/2azQ1b91cZZ.glb`` is ``2azQ1b91cZZ``.
    """
    if scene_id in scene_map:
        return scene_map[scene_id]
    stem = PurePosixPath(scene_id.replace("\\", "/")).name.split(".")[0]
    return scene_map.get(stem, scene_id)


def from_multion(doc: Any, source: str, scene_map: Mapping[str, str] | None = None,
                 legs: LegsFunction | None = None) -> list[Episode]:
    """Our episodes from a MultiON document, validated as our episode files are.

    Args:
        doc: the parsed JSON of a MultiON episode file.
        source: its name, for error messages.
        scene_map: MultiON scene id (or its file stem) -> our scene id; ids not in it are kept.
        legs: computes the legs of an episode that does not record them (``info.geodesic_distances``);
            without it such an episode is an error.

    Raises:
        InputError: naming the source, the field and the fix.
    """
    reader = _MultiONReader(source, scene_map or {}, legs)
    return parse_episodes(reader.document(doc), source)


def load_multion(path: str | Path, scene_map: Mapping[str, str] | None = None,
                 legs: LegsFunction | None = None) -> list[Episode]:
    """Our episodes from a MultiON episode file (.json or .json.gz); see :func:`from_multion`."""
    doc = read_json(path, fix=EPISODES_FIX)
    return from_multion(doc, str(path), scene_map, legs)


@dataclass(frozen=True)
class MultiONImport:
    """The episodes of a MultiON file in our scenes, how many scenes computed legs for them, the
    style of those scenes and the distractors per episode (None when episodes differ), so that
    the file we write says what ours say."""

    episodes: list[Episode]
    scenes_computed: int
    scene_style: str
    distractors: int | None


def import_multion(path: str | Path, scene_map: Mapping[str, str], scenes_root: str | Path) -> MultiONImport:
    """Our episodes from a MultiON file whose scenes exist under scenes_root; the legs the file
    does not record are computed in their scene (each scene loaded once, only when needed)."""
    sampler = scene_samplers(scenes_root)

    def legs(scene_id, start, goals, distractors):
        return sampler(scene_id).legs(start, goals, distractors)

    episodes = load_multion(path, scene_map, legs)
    scene_ids = list(dict.fromkeys(ep.scene_id for ep in episodes))
    for scene_id in scene_ids:
        scene_xml(scenes_root, scene_id)  # a clear error when a scene is missing
    style = scene_style((load_layout(scenes_root, scene_id) for scene_id in scene_ids), scenes_root)
    counts = {len(ep.distractors) for ep in episodes}
    return MultiONImport(episodes, sampler.cache_info().currsize, style, counts.pop() if len(counts) == 1 else None)


# How a MultiON file words its faults (the same wording since before the reader was shared):
# a field left out reads as null, as MultiON's files often write one.
MULTION_WORDING = Wording(wrong_type="expected {want}, got {value!r:.40}",
                          not_a_number="expected a finite number, got {value!r:.40}",
                          wrong_length="expected a list of {size} numbers, got {value!r:.60}",
                          missing=None, vector_as_list=True)


class _MultiONReader(FieldReader):
    """Turns a MultiON document into our document layout, naming the field of every problem;
    the result then goes through our own validation."""

    def __init__(self, source: str, scene_map: Mapping[str, str], legs: LegsFunction | None):
        super().__init__(source, MULTION_WORDING)
        self.scene_map, self.legs = scene_map, legs

    def document(self, doc: Any) -> dict[str, Any]:
        if not isinstance(doc, dict) or not isinstance(doc.get("episodes"), list) or not doc["episodes"]:
            raise self.fail("episodes", "missing: a MultiON file is an object with a non-empty 'episodes' list")
        mapping = doc.get("category_to_task_category_id", MULTION_CATEGORY_IDS)
        unknown = sorted(set(mapping) - set(FROM_MULTION) - set(CATEGORY_IDS)) if isinstance(mapping, dict) else None
        if unknown is None or unknown:
            raise self.fail("category_to_task_category_id", f"unknown categories {unknown or mapping!r:.80}",
                            fix="only the 8 MultiON cylinders: " + ", ".join(MULTION_CATEGORY_IDS))
        return {"episodes": [self.episode(e, f"episodes[{i}]") for i, e in enumerate(doc["episodes"])],
                "category_to_task_category_id": CATEGORY_IDS}

    def cylinder(self, obj: Any, fld: str, floor: float) -> dict[str, Any]:
        if not isinstance(obj, dict):
            raise self.fail(fld, "expected an object with object_category and position")
        name = obj.get("object_category")
        if not isinstance(name, str) or name not in FROM_MULTION and name not in CATEGORY_IDS:
            raise self.fail(f"{fld}.object_category", f"unknown category {name!r:.40}",
                            fix="use one of " + ", ".join(MULTION_CATEGORY_IDS))
        x, y, _ = from_habitat_position(self.vector(obj, "position", fld, 3))
        self.same_floor(obj["position"][1], floor, f"{fld}.position")
        radius = obj.get("radius")
        cyl = {"object_category": FROM_MULTION.get(name, name), "position": [round(x, 4), round(y, 4), 0.0]}
        if radius is not None:  # MultiON often leaves it null: then our cylinder radius
            cyl["radius"] = radius
        return cyl

    def same_floor(self, height: float, floor: float, fld: str) -> None:
        if abs(height - floor) > FLOOR_TOLERANCE:
            raise self.fail(fld, f"height {height:.2f} m is {abs(height - floor):.2f} m from the start's "
                            f"{floor:.2f} m: another floor", fix="our scenes have one floor; drop this episode")

    def episode(self, e: Any, fld: str) -> dict[str, Any]:
        if not isinstance(e, dict):
            raise self.fail(fld, "expected an episode object")
        episode_id = self.get(e, "episode_id", fld, (str, int), want="a string or an integer")
        scene_id = self.get(e, "scene_id", fld, str, want="a string")
        ours = scene_map_lookup(self.scene_map, scene_id)
        try:
            check_scene_id(ours, self.source, f"{fld}.scene_id")
        except InputError as e:
            raise self.fail(f"{fld}.scene_id", e.problem, fix=f"map it to one of our scenes: --scene-map "
                            f"{PurePosixPath(scene_id).name.split('.')[0]}=val/house_0000") from None
        start_h = self.vector(e, "start_position", fld, 3)
        sx, sy, _ = from_habitat_position(start_h)
        qx, qy, qz, qw = self.vector(e, "start_rotation", fld, 4)
        if math.hypot(qx, qz) > 1e-3:
            raise self.fail(f"{fld}.start_rotation", f"[{qx}, {qy}, {qz}, {qw}] is not a rotation about y (up)",
                            fix="give [0, sin(yaw/2), 0, cos(yaw/2)]")
        rotation = [round(v, 6) + 0.0 for v in from_habitat_rotation((qx, qy, qz, qw))]
        goals = e.get("goals")
        if not isinstance(goals, list) or not goals:
            raise self.fail(f"{fld}.goals", "expected a non-empty list of goals")
        info = e.get("info") if isinstance(e.get("info"), dict) else {}
        # multion2022 has them as a field; multion2021 has none, so an export of ours keeps them in info
        where = f"{fld}.distractors" if "distractors" in e else f"{fld}.info.distractors"
        distractors = e.get("distractors", info.get("distractors")) or []
        if not isinstance(distractors, list):
            raise self.fail(where, f"expected a list, got {type(distractors).__name__}")
        goal_docs = [self.cylinder(g, f"{fld}.goals[{j}]", start_h[1]) for j, g in enumerate(goals)]
        distractor_docs = [self.cylinder(g, f"{where}[{j}]", start_h[1]) for j, g in enumerate(distractors)]
        start = [round(sx, 4) + 0.0, round(sy, 4) + 0.0, 0.0]
        legs = info.get("geodesic_distances")
        if not (isinstance(legs, list) and len(legs) == len(goals)):
            legs = self.computed_legs(ours, start, goal_docs, distractor_docs, f"{fld}.info.geodesic_distances")
        chain = [start[:2]] + [g["position"][:2] for g in goal_docs]
        euclid = info.get("euclidean_distance")
        if not is_real(euclid):
            euclid = round(sum(math.dist(a, b) for a, b in zip(chain, chain[1:])), 4)
        seed = info.get("seed")
        if not is_integer(seed):
            seed = zlib.crc32(f"{scene_id}/{episode_id}".encode())
        return {"episode_id": str(episode_id), "scene_id": ours, "start_position": start,
                "start_rotation": rotation, "goals": goal_docs, "distractors": distractor_docs,
                "info": {"geodesic_distances": legs, "euclidean_distance": euclid, "seed": seed}}

    def computed_legs(self, scene_id: str, start: list[float], goals: list[dict], distractors: list[dict],
                      fld: str) -> list[float]:
        if self.legs is None:
            raise self.fail(fld, "missing, and no scenes to compute it from",
                            fix="pass the scenes folder (--root) so the legs are computed in the scene")

        def as_goal(doc: dict) -> Goal:
            return Goal(doc["object_category"], tuple(doc["position"]), doc.get("radius", CYLINDER_RADIUS))

        legs = self.legs(scene_id, (start[0], start[1]), tuple(map(as_goal, goals)), tuple(map(as_goal, distractors)))
        if not all(math.isfinite(d) and d > 0 for d in legs):
            raise self.fail(fld, f"legs {[round(d, 2) for d in legs]} in scene {scene_id}: a goal is unreachable "
                            "from the start or the previous goal", fix="check the --scene-map and the positions")
        return [round(d, 4) for d in legs]
