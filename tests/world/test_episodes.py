"""Episode files: round trips, the generation rules, and every kind of bad file."""

from __future__ import annotations

import copy
import gzip
import json
import math
from itertools import combinations

import pytest
from shapely.geometry import Point

from sgolam_cli.errors import InputError
from sgolam_cli.world.dataset.checks import episode_problems
from sgolam_cli.world.dataset.generator import SceneSampler, generate_episodes
from sgolam_cli.world.dataset.episodes import CATEGORIES, load_episodes, save_episodes
from tests.layouts import wide_two_rooms


@pytest.fixture(scope="module")
def sampler() -> SceneSampler:
    return SceneSampler("minival/two_rooms", wide_two_rooms())


@pytest.fixture(scope="module")
def episodes(sampler):
    return generate_episodes([sampler], 3, 6, seed=11, prefix="t")


def test_generated_episodes_follow_the_rules(sampler, episodes):
    for ep in episodes:
        assert ep.num_goals == 3 and len(ep.distractors) == 5
        assert sorted(c.category for c in ep.cylinders) == sorted(CATEGORIES)
        assert all(2.0 <= d <= 20.0 for d in ep.geodesic_distances)
        for a, b in combinations(ep.cylinders, 2):
            assert math.dist(a.position[:2], b.position[:2]) >= 1.0
        # No cylinder within 0.9 m of the door's centre (5, 2).
        assert all(math.dist(c.position[:2], (5.0, 2.0)) >= 0.9 for c in ep.cylinders)
        # No pinch: the gap from a cylinder to the nearest wall or furniture is not 0.17-0.30 m.
        walls = sampler.layout.free_floor().boundary
        for c in ep.cylinders:
            gap = walls.distance(Point(c.position[:2])) - c.radius
            assert gap >= 0.05 and not 0.17 < gap < 0.30, (c, gap)
        assert episode_problems(ep, sampler) == []


def test_generation_is_deterministic_per_seed(sampler, episodes, tmp_path):
    again = generate_episodes([sampler], 3, 6, seed=11, prefix="t")
    save_episodes(episodes, tmp_path / "a.json.gz")
    save_episodes(again, tmp_path / "b.json.gz")
    assert (tmp_path / "a.json.gz").read_bytes() == (tmp_path / "b.json.gz").read_bytes()
    other = generate_episodes([sampler], 3, 6, seed=12, prefix="t")
    assert [e.to_dict() for e in other] != [e.to_dict() for e in episodes]
    assert len({e.seed for e in episodes}) == len(episodes)


@pytest.mark.parametrize("name", ["eps.json", "eps.json.gz"])
def test_round_trip(episodes, tmp_path, name):
    save_episodes(episodes, tmp_path / name)
    loaded = load_episodes(tmp_path / name).episodes
    assert [e.to_dict() for e in loaded] == [e.to_dict() for e in episodes]
    assert loaded[0].start_yaw == pytest.approx(episodes[0].start_yaw, abs=1e-5)


def test_problems_are_reported(sampler, episodes, tmp_path):
    doc = episodes[0].to_dict()
    doc["info"]["geodesic_distances"][0] *= 1.1
    doc["goals"][1]["position"] = [5.0, 3.0, 0.0]  # inside the wall at x = 5
    (tmp_path / "e.json").write_text(json.dumps({"episodes": [doc]}))
    bad = load_episodes(tmp_path / "e.json").episodes[0]
    problems = episode_problems(bad, sampler)
    assert any("not on the navigable floor" in p for p in problems)
    assert any("leg 1: recorded" in p for p in problems)


def mutate(episodes, change):
    doc = {"episodes": [copy.deepcopy(episodes[0].to_dict())]}
    change(doc)
    return doc


BAD = [
    (lambda d: d["episodes"][0].pop("scene_id"), r"episodes\[0\]\.scene_id: missing field"),
    (lambda d: d["episodes"][0].update(scene_id="/etc/val"), "is absolute"),
    (lambda d: d["episodes"][0].update(scene_id="val/../../etc"), "not a plain relative path"),
    (lambda d: d["episodes"][0].update(start_position=[1, "x", 0]), r"start_position\[1\]: expected a finite number"),
    (lambda d: d["episodes"][0].update(start_position=[1, float("nan"), 0]), r"start_position\[1\]: expected a finite"),
    (lambda d: d["episodes"][0].update(start_position=[1, 2]), "expected 3 numbers"),
    (lambda d: d["episodes"][0].update(start_rotation=[0.5, 0, 0, 0.5]), "not a unit rotation about z"),
    (lambda d: d["episodes"][0]["goals"][0].update(object_category="cylinder_pink"), "unknown category"),
    (lambda d: d["episodes"][0]["goals"][1].update(object_category="cylinder_" + d["episodes"][0]["goals"][0]["object_category"][9:]),
     "appears twice"),
    (lambda d: d["episodes"][0].update(goals=[]), "0 goals; an episode has 1 to 8"),
    (lambda d: d["episodes"][0]["goals"].extend([d["episodes"][0]["goals"][0]] * 6), "9 goals"),
    (lambda d: d["episodes"][0]["info"].update(geodesic_distances=[1.0]), "1 legs for 3 goals"),
    (lambda d: d["episodes"][0].update(info="x"), r"info: expected dict"),
    (lambda d: d.update(episodes=[]), "non-empty list"),
    (lambda d: d["episodes"].append(copy.deepcopy(d["episodes"][0])), "duplicate id"),
    (lambda d: d.update(category_to_task_category_id={"cylinder_red": 3}), "differs from the benchmark"),
    (lambda d: d["episodes"][0].update(start_position=[1e308, 2, 0]), r"start_position\[0\]: expected a finite number within"),
    (lambda d: d["episodes"][0].update(start_position=[10**400, 2, 0]), r"start_position\[0\]: expected a finite number within"),
    (lambda d: d["episodes"][0]["info"].update(seed=-1), r"info\.seed: seed -1 is outside"),
    (lambda d: d["episodes"][0]["info"].update(seed=2**64), r"info\.seed: seed .* is outside"),
    (lambda d: d["episodes"][0].update(episode_id="../../../../tmp/x"), r"episode_id: episode id .* is not a plain name"),
    (lambda d: d["episodes"][0].update(episode_id="x" * 300), "is not a plain name"),
    (lambda d: d["episodes"][0].update(episode_id=""), "is not a plain name"),
    (lambda d: d["episodes"][0].update(episode_id="NaN"), "is not a plain name"),
    (lambda d: d["episodes"][0].update(episode_id="a b"), "is not a plain name"),
    (lambda d: d["episodes"][0].update(episode_id=-3), "is not a plain name"),
]


@pytest.mark.parametrize("change, message", BAD)
def test_bad_episode_files_name_the_field(episodes, tmp_path, change, message):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(mutate(episodes, change)))
    with pytest.raises(InputError, match=message) as err:
        load_episodes(path)
    assert str(path) in str(err.value)


def test_ids_that_are_plain_names_load(episodes, tmp_path):
    path = tmp_path / "ok.json"
    path.write_text(json.dumps(mutate(episodes, lambda d: d["episodes"][0].update(episode_id=17))))
    assert load_episodes(path).episodes[0].episode_id == "17"  # MultiON's ids are numbers
    path.write_text(json.dumps(mutate(episodes, lambda d: d["episodes"][0].update(episode_id="Val_2.x-" + "9" * 92))))
    assert len(load_episodes(path).episodes[0].episode_id) == 100


def test_truncated_and_corrupt_files(episodes, tmp_path):
    save_episodes(episodes, tmp_path / "e.json.gz")
    raw = (tmp_path / "e.json.gz").read_bytes()
    (tmp_path / "cut.json.gz").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(InputError, match="(truncated|corrupt) gzip"):
        load_episodes(tmp_path / "cut.json.gz")
    (tmp_path / "cut.json").write_text(gzip.decompress(raw).decode()[:300])
    with pytest.raises(InputError, match="not valid JSON"):
        load_episodes(tmp_path / "cut.json")
    with pytest.raises(InputError, match="file not found"):
        load_episodes(tmp_path / "missing.json")


def test_missing_scene_folder_is_reported(episodes, tmp_path):
    save_episodes(episodes, tmp_path / "e.json")
    with pytest.raises(InputError, match="scene 'minival/two_rooms' not found"):
        load_episodes(tmp_path / "e.json", scenes_root=tmp_path / "scenes")


def test_a_file_names_the_style_of_its_scenes_and_eval_holds_it(episodes, tmp_path, two_rooms):
    """Episodes made for one world are refused in scenes of another world of the same names."""
    from dataclasses import replace

    from sgolam_cli.world.scene_store import save_scene
    from sgolam_cli.world.style import REALISTIC

    clean, realistic = tmp_path / "clean", tmp_path / "realistic"
    save_scene(replace(wide_two_rooms()), clean, "minival/two_rooms")
    save_scene(replace(wide_two_rooms(), style=REALISTIC), realistic, "minival/two_rooms")
    path = tmp_path / "e.json"
    save_episodes(list(episodes), path, scene_style="clean")
    assert load_episodes(path, clean).scene_style == "clean"
    with pytest.raises(InputError, match="made for 'clean' scenes, but minival/two_rooms .* is 'realistic'") as e:
        load_episodes(path, realistic)
    assert e.value.field == "scene_style"
    save_episodes(list(episodes), path)  # a file from before styles: no check
    assert load_episodes(path, realistic).scene_style is None


def test_distractors_as_asked_and_recorded(sampler, episodes, tmp_path):
    """None places every other colour (our first val), a number places that many (MultiON 2021: 0)."""
    assert all(len(ep.distractors) == 5 for ep in episodes)
    none = generate_episodes([sampler], 3, 4, seed=11, prefix="t", distractors=0)
    two = generate_episodes([sampler], 2, 4, seed=11, prefix="t", distractors=2)
    assert all(not ep.distractors for ep in none) and all(len(ep.distractors) == 2 for ep in two)
    assert all(2.0 <= d <= 20.0 for ep in none + two for d in ep.geodesic_distances)
    with pytest.raises(ValueError, match="distractors must be 0..6 beside 2 goals"):
        generate_episodes([sampler], 2, 1, seed=1, prefix="t", distractors=7)
    path = tmp_path / "two.json"
    save_episodes(two, path, distractors=2)
    assert json.loads(path.read_text())["distractors"] == 2
    doc = json.loads(path.read_text())
    doc["episodes"][1]["distractors"].pop()
    path.write_text(json.dumps(doc))
    with pytest.raises(InputError, match=r"episodes\[1\]\.distractors: 1 distractors; the file says every episode has 2"):
        load_episodes(path)
