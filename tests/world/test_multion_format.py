"""Episodes in MultiON's own layout (Habitat, y up): the frame conventions, names, the fields each
MultiON version's loader accepts, and round trips.

The loaders' fields, read from their code (Habitat builds each record with keyword-only attrs
classes: a field the class does not declare is a TypeError, a declared one without a default
must be there, and a ``not_none_validator`` one must not be null):

- multion2021: saimwani/multiON, habitat/datasets/multi_nav/multi_nav_dataset.py
  (``MultiNavDatasetV1.from_json``: reads ``category_to_task_category_id`` and
  ``category_to_mp3d_category_id``, asserting both with the same keys; sets ``object_index``
  and ``currGoalIndex`` on each episode, then builds ``MultiGoalNavEpisode(**episode)`` and
  ``MultiGoal(**goal)`` for its goals), with the classes in habitat/tasks/nav/multi_nav_task.py
  (``MultiGoalNavEpisode``, ``MultiGoal``), habitat/tasks/nav/nav.py (``NavigationEpisode``,
  ``NavigationGoal``) and habitat/core/dataset.py (``Episode``). ``MultiGoalSensor`` looks every
  goal's ``object_category`` up in ``category_to_task_category_id``.
- multion2022: sonia-raychaudhuri/multion2.0 (MultiON 2.0, the code the 2022 challenge ran; the
  challenge repository 3dlg-hcvc/multion-challenge is not in the index searched),
  habitat/datasets/multi_object_nav/multi_object_nav_dataset.py (``MultiObjectNavDatasetV1``:
  reads ``category_to_task_category_id``, builds ``MultiObjectGoalNavEpisode(**episode)``, without
  setting ``object_index``, and ``MultiObjectGoal(**goal)``), with the classes in
  habitat/tasks/nav/multi_object_nav_task.py (``MultiObjectGoalNavEpisode`` adds ``distractors``
  and ``current_goal_index``; ``MultiObjectNavigationTask.reset`` places each goal and distractor
  by its ``object_category`` and ``position``) and habitat/tasks/nav/nav.py.
"""

from __future__ import annotations

import copy
import json
import math
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from sgolam_cli.errors import InputError
from sgolam_cli.world.dataset.generator import SceneSampler
from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.world.dataset.multion_format import (
    MULTION_CATEGORY_IDS, MULTION_FORMATS, from_habitat_position, from_habitat_rotation, from_multion,
    scene_map_lookup, to_habitat_position, to_habitat_rotation, to_multion)
from sgolam_cli.world.scene_store import load_layout

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"
WITH_DISTRACTORS = REPO / "episodes" / "clean" / "minival.json"  # the clean world places all 8 cylinders
EPISODE_BASE = {"episode_id", "scene_id", "start_position", "start_rotation", "info",  # Episode
                "goals", "start_room", "shortest_paths"}  # NavigationEpisode
NOT_NULL = {"episode_id", "scene_id", "start_position", "start_rotation", "goals"}  # not_none_validator
GOAL_FIELDS = {"position", "radius", "object_category", "room_id", "room_name"}  # MultiGoal / MultiObjectGoal


@dataclass(frozen=True)
class Loader:
    """What a MultiON loader accepts, as read from its code (see the module docstring)."""

    top_keys: frozenset[str]  # the top-level keys it reads, all needed here
    episode_fields: frozenset[str]  # the episode class's fields
    required: frozenset[str]  # fields the file must give: no default, and not set by the loader
    goal_lists: tuple[str, ...]  # episode fields holding goal records


LOADERS = {
    "multion2021": Loader(
        frozenset({"episodes", "category_to_task_category_id", "category_to_mp3d_category_id"}),
        frozenset(EPISODE_BASE | {"object_category", "object_index", "currGoalIndex"}),
        frozenset(NOT_NULL), ("goals",)),  # object_index, currGoalIndex: set by the loader
    "multion2022": Loader(
        frozenset({"episodes", "category_to_task_category_id"}),
        frozenset(EPISODE_BASE | {"object_category", "object_index", "current_goal_index", "distractors"}),
        frozenset(NOT_NULL | {"object_index"}), ("goals", "distractors")),
}


def loader_problems(loader: Loader, doc: dict) -> list[str]:
    """What the loader would refuse in a document (an empty list: it loads)."""
    problems = [f"top-level {k!r} missing" for k in sorted(loader.top_keys - set(doc))]
    problems += [f"top-level {k!r} not read" for k in sorted(set(doc) - loader.top_keys)]
    categories = doc.get("category_to_task_category_id", {})
    for e in doc["episodes"]:
        problems += [f"episode field {k!r} unknown" for k in sorted(set(e) - loader.episode_fields)]
        problems += [f"episode field {k!r} missing or null" for k in sorted(loader.required) if e.get(k) is None]
        for key in loader.goal_lists:
            for g in e.get(key, []):
                problems += [f"{key} field {k!r} unknown" for k in sorted(set(g) - GOAL_FIELDS)]
                if g.get("position") is None:
                    problems.append(f"{key} without a position")
                if g.get("object_category") not in categories:
                    problems.append(f"{key} category {g.get('object_category')!r} not in the ids")
    return problems


def habitat_episode(**changes) -> dict:
    """A MultiON episode as Habitat writes it: y up, floor at y = 0.07, no per-leg distances."""
    ep = {
        "episode_id": 7,
        "scene_id": "mp3d/abc123/abc123.glb",
        "start_position": [1.0, 0.07, -2.0],
        "start_rotation": [0.0, 0.0, 0.0, 1.0],
        "info": {"geodesic_distance": 9.0},
        "goals": [{"object_category": "cylinder_pink", "position": [3.0, 0.07, -4.5], "radius": None},
                  {"object_category": "cylinder_red", "position": [2.0, 0.5, -1.0], "radius": 0.2}],
        "object_category": ["cylinder_pink", "cylinder_red"],
        "shortest_paths": None,
    }
    ep.update(changes)
    return ep


def yaw(rotation) -> float:
    return 2 * math.atan2(rotation[2], rotation[3])


def test_habitat_points_map_to_z_up_and_back():
    assert from_habitat_position([1.0, 0.5, -2.0]) == (1.0, 2.0, 0.5)
    assert to_habitat_position((1.0, 2.0, 0.5)) == [1.0, 0.5, -2.0]


@pytest.mark.parametrize("habitat_deg, ours_deg", [(0, 90), (90, 180), (-90, 0), (180, -90), (30, 120)])
def test_habitat_yaw_is_ours_minus_90_degrees(habitat_deg, ours_deg):
    # Habitat's agent looks along -z at yaw 0, which is our +y (yaw 90 deg); yaw 90 about y
    # turns -z to -x, our yaw 180 deg.
    t = math.radians(habitat_deg)
    ours = from_habitat_rotation([0.0, math.sin(t / 2), 0.0, math.cos(t / 2)])
    assert ours[:2] == (0.0, 0.0)
    assert math.hypot(ours[2], ours[3]) == pytest.approx(1.0)
    heading = yaw(ours)
    assert (math.cos(heading), math.sin(heading)) == pytest.approx(
        (math.cos(math.radians(ours_deg)), math.sin(math.radians(ours_deg))), abs=1e-12)
    back = to_habitat_rotation(ours)
    assert back == pytest.approx([0.0, math.sin(t / 2), 0.0, math.cos(t / 2)], abs=1e-12)


def test_forward_direction_agrees_in_both_frames():
    # Facing direction in Habitat: R_y(t) applied to -z is (-sin t, 0, -cos t); mapped to our
    # frame it must be the direction of our yaw.
    for t in (0.3, 1.9, -2.4):
        forward_habitat = [-math.sin(t), 0.0, -math.cos(t)]
        fx, fy, fz = from_habitat_position(forward_habitat)
        heading = yaw(from_habitat_rotation([0.0, math.sin(t / 2), 0.0, math.cos(t / 2)]))
        assert (fx, fy, fz) == pytest.approx((math.cos(heading), math.sin(heading), 0.0), abs=1e-12)


def test_a_habitat_episode_imports_with_names_heights_and_computed_legs():
    layout = load_layout(SCENES, "minival/house_0000")
    sampler = SceneSampler("minival/house_0000", layout)
    ours = load_episodes(REPO / "episodes" / "minival.json").episodes[0]
    doc = to_multion([ours], "multion2022")
    raw = doc["episodes"][0]
    raw["scene_id"] = "mp3d/abc123/abc123.glb"
    assert raw["goals"][1]["object_category"] == "cylinder_pink"  # MultiON's name for magenta
    raw["goals"][0]["radius"] = None  # MultiON leaves it null
    for point in [raw["start_position"]] + [g["position"] for g in raw["goals"] + raw["distractors"]]:
        point[1] = 0.07  # Habitat's floor is seldom at 0
    del raw["info"]["geodesic_distances"], raw["info"]["seed"]
    calls = []

    def legs(scene_id, start, goals, distractors):
        calls.append(scene_id)
        return sampler.legs(start, goals, distractors)

    (ep,) = from_multion(doc, "multion.json", {"abc123": "minival/house_0000"}, legs)
    assert calls == ["minival/house_0000"]
    assert ep.scene_id == "minival/house_0000" and ep.episode_id == ours.episode_id
    assert ep.start_position == ours.start_position and ep.start_position[2] == 0.0
    assert ep.goals[1].category == "cylinder_magenta" and ep.goals[0].radius == 0.15
    assert [g.position for g in ep.cylinders] == [g.position for g in ours.cylinders]
    assert ep.geodesic_distances == pytest.approx(ours.geodesic_distances, abs=1e-4)
    assert yaw(ep.start_rotation) == pytest.approx(yaw(ours.start_rotation), abs=1e-6)
    again = from_multion(doc, "multion.json", {"abc123": "minival/house_0000"}, legs)[0]
    assert again.seed == ep.seed  # derived from the ids, stable


@pytest.mark.parametrize("version", MULTION_FORMATS)
def test_export_writes_what_the_versions_loader_accepts(version):
    episodes = load_episodes(REPO / "episodes" / "val.json").episodes
    doc = json.loads(json.dumps(to_multion(episodes, version)))
    assert loader_problems(LOADERS[version], doc) == []
    other = LOADERS[next(v for v in MULTION_FORMATS if v != version)]
    assert loader_problems(other, doc)  # and not exactly what the other one does


def test_the_loader_reading_refuses_what_the_loaders_refuse():
    """The reading itself: the old export's distractors field fails 2021's loader (the issue-6 note)."""
    doc = json.loads(json.dumps(to_multion(load_episodes(WITH_DISTRACTORS).episodes)))
    doc["episodes"][0]["distractors"] = []
    assert loader_problems(LOADERS["multion2021"], doc) == ["episode field 'distractors' unknown"]
    del doc["episodes"][0]["distractors"], doc["episodes"][0]["goals"][0]["position"]
    assert loader_problems(LOADERS["multion2021"], doc) == ["goals without a position"]
    assert "top-level 'category_to_mp3d_category_id' missing" in loader_problems(
        LOADERS["multion2021"], to_multion([], "multion2022"))


@pytest.mark.parametrize("version", MULTION_FORMATS)
def test_export_writes_multion_names_ids_and_layout(version):
    episodes = load_episodes(WITH_DISTRACTORS).episodes
    doc = json.loads(json.dumps(to_multion(episodes, version)))
    assert doc["category_to_task_category_id"] == MULTION_CATEGORY_IDS
    first, ours = doc["episodes"][0], episodes[0]
    distractors = first["distractors"] if version == "multion2022" else first["info"]["distractors"]
    names = {g["object_category"] for g in first["goals"] + distractors}
    assert "cylinder_pink" in names and "cylinder_magenta" not in names and len(names) == 8
    assert first["start_position"] == [ours.start_position[0], 0.0, -ours.start_position[1]]
    assert first["object_category"] == [g["object_category"] for g in first["goals"]]
    qx, qy, qz, qw = first["start_rotation"]
    assert qx == qz == 0.0 and math.hypot(qy, qw) == pytest.approx(1.0)


@pytest.mark.parametrize("version", MULTION_FORMATS)
@pytest.mark.parametrize("name", ["minival.json", "val.json", "1_ON/val.json"])
def test_round_trip_gives_the_same_episodes(name, version):
    episodes = load_episodes(REPO / "episodes" / name).episodes
    doc = json.loads(json.dumps(to_multion(episodes, version)))  # through JSON text, as a file holds it
    assert tuple(from_multion(doc, name)) == episodes


def sgolam(*args):
    return subprocess.run([sys.executable, "-m", "sgolam_cli.cli", *args], capture_output=True, text=True,
                          cwd=REPO, timeout=300)


@pytest.mark.parametrize("fmt", ["multion2021", "multion2022", "multion"])
def test_cli_round_trip_is_byte_identical(tmp_path, fmt):
    exported, back = tmp_path / "multion.json.gz", tmp_path / "back.json"
    r = sgolam("episodes", "export", "episodes/minival.json", "--format", fmt, "--out", str(exported))
    assert r.returncode == 0, r.stderr
    r = sgolam("episodes", "import", str(exported), "--format", fmt, "--out", str(back))
    assert r.returncode == 0, r.stderr
    assert back.read_bytes() == (REPO / "episodes" / "minival.json").read_bytes()


def test_cli_refuses_bad_formats_and_scene_maps(tmp_path):
    exported, back = tmp_path / "multion.json.gz", tmp_path / "back.json"
    r = sgolam("episodes", "export", "episodes/minival.json", "--format", "habitat", "--out", str(exported))
    assert r.returncode == 2 and "multion2021 or multion2022" in r.stderr and not exported.exists()
    assert sgolam("episodes", "export", "episodes/minival.json", "--out", str(exported)).returncode == 0
    r = sgolam("episodes", "import", str(exported), "--out", str(back), "--root", str(tmp_path))
    assert r.returncode == 2 and "minival/house_0000" in r.stderr and "Traceback" not in r.stderr
    r = sgolam("episodes", "import", str(exported), "--out", str(back), "--scene-map", "nonsense")
    assert r.returncode == 2 and "MULTION_SCENE=OUR_SCENE" in r.stderr


def test_scene_map_matches_full_ids_then_stems():
    mapping = {"mp3d/x/x.glb": "val/house_0001", "abc": "val/house_0002"}
    assert scene_map_lookup(mapping, "mp3d/x/x.glb") == "val/house_0001"
    assert scene_map_lookup(mapping, "data/scene_datasets/mp3d/abc/abc.glb") == "val/house_0002"
    assert scene_map_lookup(mapping, "val/house_0003") == "val/house_0003"


def test_bad_multion_input_names_the_field():
    good = habitat_episode(scene_id="minival/house_0000")
    cases = [
        ({"start_rotation": [0.3, 0.0, 0.0, 0.954]}, r"episodes\[0\]\.start_rotation: .* not a rotation about y"),
        ({"goals": [{"object_category": "cylinder_orange", "position": [0, 0, 0]}]},
         r"episodes\[0\]\.goals\[0\]\.object_category: unknown category 'cylinder_orange'"),
        ({"goals": [{"object_category": "cylinder_red", "position": [3.0, 3.2, -4.5]}]},
         r"episodes\[0\]\.goals\[0\]\.position: height 3.20 m .* another floor"),
        ({"start_position": [1.0, "up", -2.0]}, r"episodes\[0\]\.start_position\[1\]: expected a finite number"),
        ({"start_position": [1.0, 10**400, -2.0]}, r"episodes\[0\]\.start_position\[1\]: expected a finite number"),
        ({}, r"episodes\[0\]\.info\.geodesic_distances: missing, and no scenes"),
    ]
    for change, message in cases:
        with pytest.raises(InputError, match=message):
            from_multion({"episodes": [habitat_episode(**{**copy.deepcopy(good), **change})]}, "m.json")
    with pytest.raises(InputError, match="m.json: episodes: missing"):
        from_multion({"episodes": []}, "m.json")
    with pytest.raises(InputError, match=r"scene_id 'mp3d/abc123/abc123.glb' is not a plain relative path "
                       r"\(fix: map it to one of our scenes: --scene-map abc123="):
        from_multion({"episodes": [habitat_episode(info={"geodesic_distances": [3.0, 4.0], "seed": 1})]}, "m.json")
