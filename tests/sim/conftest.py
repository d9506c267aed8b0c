"""Shared fixtures of the simulator tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.world.episodes import load_episodes

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def realistic_scene():
    """The first minival episode's scene (the realistic style), its cylinders placed, and the episode."""
    episode = load_episodes(REPO / "episodes/minival.json", REPO / "scenes").episodes[0]
    scene = LoadedScene.from_disk(REPO / "scenes", episode.scene_id)
    scene.place_cylinders(episode.cylinders)
    yield scene, episode
    scene.close()
