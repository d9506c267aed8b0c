"""The dashed legs of a top-down picture: each leg's shortest path, drawn in dashes."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sgolam_cli.eval.pictures.topdown import dash_segments
from sgolam_cli.world.dataset.generator import episode_leg_paths
from sgolam_cli.world.dataset.episodes import load_episodes
from sgolam_cli.world.nav.navigation import NavigationMap
from sgolam_cli.world.scene_store import load_layout

REPO = Path(__file__).resolve().parents[2]


def test_dashes_run_on_across_corners_and_cover_the_dash_share_of_the_line():
    line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 14.0]])  # 24 px, a corner at 10
    dashes = dash_segments(line, dash=5.0, gap=3.0)
    lengths = [float(np.hypot(*(b - a))) for a, b in dashes]
    assert abs(sum(lengths) - 15.0) < 1e-9  # 3 whole periods of 8 px, 5 px drawn in each
    # the dash over the corner (8..13 along the line) is cut there and goes on after it
    assert np.allclose(dashes[1][0], [8, 0]) and np.allclose(dashes[1][1], [10, 0])
    assert np.allclose(dashes[2][0], [10, 0]) and np.allclose(dashes[2][1], [10, 3])


def test_leg_paths_are_as_long_as_the_legs_the_episode_file_records():
    episode = load_episodes(REPO / "episodes/minival.json", REPO / "scenes").episodes[0]
    nav = NavigationMap(load_layout(REPO / "scenes", episode.scene_id).free_floor())
    paths = episode_leg_paths(nav, episode)
    assert len(paths) == episode.num_goals
    for path, recorded in zip(paths, episode.geodesic_distances):
        length = float(np.hypot(*np.diff(path, axis=0).T).sum())
        assert abs(length - recorded) <= 0.005 * recorded
    assert np.allclose(paths[0][0], episode.start_position[:2], atol=0.05)
    assert np.allclose(paths[-1][-1], episode.goals[-1].position[:2], atol=0.05)
