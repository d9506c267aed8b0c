"""Shared test set-up: the GL backend is chosen before any test module imports mujoco, and the
cache is a temporary folder."""

from __future__ import annotations

import atexit
import math
import os
import shutil
import tempfile
from pathlib import Path

import pytest

from sgolam_cli.sim import gl_backend
from sgolam_cli.world.nav.array_cache import DIR_VAR, OFF_VAR

gl_backend.configure()  # must precede `import mujoco` anywhere in the test session

# The session's caches (the navigation graphs) go to a folder of its own, empty at the start as in
# a fresh CI clone, never the user's; workers and subprocesses inherit it.
os.environ[DIR_VAR] = tempfile.mkdtemp(prefix="sgolam-test-cache-")
os.environ.pop(OFF_VAR, None)
atexit.register(shutil.rmtree, os.environ[DIR_VAR], True)

from sgolam_cli.task.scene import LoadedScene  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402
from sgolam_cli.world.layout import Door, Furniture, Layout, Wall, rectangle  # noqa: E402


def make_two_rooms() -> Layout:
    """A 6 x 4 m house: a wall at x = 4 with a 1 m door centred at y = 2, one table."""
    return Layout(
        id="two_rooms",
        boundary=rectangle(0, 0, 6, 4),
        walls=(Wall((4, 0), (4, 4), 0.1, (Door(2.0, 1.0),)),),
        furniture=(Furniture("table", rectangle(1.0, 0.2, 2.0, 0.8), 0.75, (1.0, 0.0, 0.0)),),
    )


def make_house() -> Layout:
    """An L-shaped house of four rooms with doors and furniture of several shapes and colours."""
    c, s = math.cos(0.5), math.sin(0.5)
    rotated = tuple((7.5 + x * c - y * s, 6 + x * s + y * c)
                    for x, y in [(-0.6, -0.3), (0.6, -0.3), (0.6, 0.3), (-0.6, 0.3)])
    hexagon = tuple((7.5 + 0.5 * math.cos(a), 2 + 0.5 * math.sin(a))
                    for a in [i * math.pi / 3 for i in range(6)])
    l_sofa = ((1, 5), (3, 5), (3, 5.8), (1.8, 5.8), (1.8, 7), (1, 7))
    return Layout(
        id="test_house",
        boundary=((0, 0), (10, 0), (10, 8), (4, 8), (4, 10), (0, 10)),
        walls=(Wall((5, 0), (5, 8), 0.1, (Door(2.0, 0.9), Door(6.0, 1.0))),
               Wall((0, 4), (5, 4), 0.12, (Door(2.5, 1.0),)),
               Wall((0, 8), (4, 8), 0.1, (Door(1.5, 0.8),))),
        furniture=(
            Furniture("table", rectangle(1, 1, 2.2, 1.8), 0.75, (1.0, 0.0, 0.0)),
            Furniture("shelf", rotated, 1.8, (0.0, 0.0, 0.0)),
            Furniture("ottoman", hexagon, 0.45, (1.0, 1.0, 1.0)),
            Furniture("sofa", l_sofa, 0.9, (0.2, 0.8, 0.3)),
            Furniture("bed", rectangle(6, 6.8, 9.9, 7.9), 0.6, (0.0, 1.0, 1.0)),
            Furniture("desk", rectangle(0.5, 8.5, 1.7, 9.1), 0.75, (1.0, 1.0, 0.0)),
        ),
    )


@pytest.fixture
def two_rooms() -> Layout:
    return make_two_rooms()


@pytest.fixture
def house() -> Layout:
    return make_house()


@pytest.fixture
def two_room_layout() -> Layout:
    from tests.layouts import wide_two_rooms

    return wide_two_rooms()


@pytest.fixture(scope="module")
def realistic_scene():
    """The first minival episode's scene (the realistic style) with its cylinders placed, and the
    episode; one per test module."""
    repo = Path(__file__).resolve().parents[1]
    episode = load_episodes(repo / "episodes/minival.json", repo / "scenes").episodes[0]
    scene = LoadedScene.from_disk(repo / "scenes", episode.scene_id)
    scene.place_cylinders(episode.cylinders)
    yield scene, episode
    scene.close()
