"""Property-based: any broken episode or layout file gives an InputError, never another exception."""

from __future__ import annotations

import copy
import gzip
import json
import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sgolam_cli.errors import InputError
from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.world.layout import Layout
from tests.layouts import wide_two_rooms

EPISODE = {
    "episode_id": "e-0", "scene_id": "minival/two_rooms", "start_position": [1.0, 2.0, 0.0],
    "start_rotation": [0.0, 0.0, 0.0, 1.0],
    "goals": [{"object_category": "cylinder_red", "position": [3.0, 2.0, 0.0], "radius": 0.15},
              {"object_category": "cylinder_blue", "position": [8.0, 0.5, 0.0], "radius": 0.15}],
    "distractors": [{"object_category": "cylinder_white", "position": [1.0, 3.5, 0.0], "radius": 0.15}],
    "info": {"geodesic_distances": [2.0, 5.5], "geodesic_distance": 7.5, "euclidean_distance": 7.0, "seed": 1},
}

JUNK = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.text(max_size=8),
                 st.sampled_from([math.nan, math.inf, -math.inf, 1e308]), st.lists(st.integers(), max_size=4),
                 st.dictionaries(st.text(max_size=4), st.integers(), max_size=2))


def paths(doc, prefix=()):
    """Every (path, value) inside a JSON document."""
    yield prefix, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from paths(v, prefix + (i,))


def mutate(doc, data):
    """Replace or delete one node of a copy of doc with hypothesis-chosen junk."""
    doc = copy.deepcopy(doc)
    targets = [p for p, _ in paths(doc) if p]
    path = data.draw(st.sampled_from(targets))
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    if data.draw(st.booleans()) and isinstance(parent, dict):
        del parent[path[-1]]
    else:
        parent[path[-1]] = data.draw(JUNK)
    return doc


def write(tmp_path, text: str, gz: bool):
    path = tmp_path / ("e.json.gz" if gz else "e.json")
    path.write_bytes(gzip.compress(text.encode()) if gz else text.encode())
    return path


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_mutated_episode_files(tmp_path, data):
    doc = mutate({"episodes": [EPISODE]}, data)
    path = write(tmp_path, json.dumps(doc), data.draw(st.booleans()))
    try:
        load_episodes(path)
    except InputError as e:
        assert str(path) in str(e)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(cut=st.floats(0.0, 0.999), gz=st.booleans())
def test_truncated_episode_files(tmp_path, cut, gz):
    text = json.dumps({"episodes": [EPISODE]})
    raw = gzip.compress(text.encode()) if gz else text.encode()
    path = tmp_path / ("e.json.gz" if gz else "e.json")
    path.write_bytes(raw[: int(len(raw) * cut)])
    try:
        load_episodes(path)
    except InputError as e:
        assert "gzip" in str(e) or "JSON" in str(e) or "episodes" in str(e)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_mutated_layout_files(tmp_path, data):
    doc = mutate(wide_two_rooms().to_dict(), data)
    path = tmp_path / "layout.json"
    path.write_text(json.dumps(doc))
    try:
        layout = Layout.load(path)
    except InputError as e:
        assert str(path) in str(e)
    else:
        layout.free_floor()  # whatever loads must also be usable geometry
