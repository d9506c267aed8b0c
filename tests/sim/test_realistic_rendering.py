"""What the realistic style's switches do to the images: shaded goals within a documented
distance of their colour, near-white windows that return depth 0, depth unchanged elsewhere."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from sgolam_cli.embodiment import CameraSpec
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.world.layout import Layout, Room, rectangle
from sgolam_cli.world.mjcf.builder import GOAL_COLORS, GOAL_EMISSION, HABITAT_GOAL_MEANS, LIT_GOAL_ALBEDO, build_mjcf
from sgolam_cli.world.style import REALISTIC
from tests.layouts import wide_two_rooms

SIZE = 128
CAMERA = CameraSpec(SIZE, SIZE)
LIGHT_FLOOR = 0.55  # the headlight's and the two directional lights' ambient: lit on every side
# No lit goal channel falls below GOAL_EMISSION + LIGHT_FLOOR of its albedo (docs/realistic-style.md).
DARKEST = GOAL_EMISSION + LIGHT_FLOOR


def renderer_of(layout: Layout) -> SceneRenderer:
    xml, assets = build_mjcf(layout, (SIZE, SIZE))
    return SceneRenderer(mujoco.MjModel.from_xml_string(xml, assets), CAMERA)


def geom_names(r: SceneRenderer, seg: np.ndarray) -> np.ndarray:
    lookup = {g: mujoco.mj_id2name(r.model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in np.unique(seg)}
    return np.vectorize(lambda g: lookup[g])(seg)


@pytest.fixture(scope="module")
def rooms():
    clean = wide_two_rooms()
    real = dataclasses.replace(clean, style=REALISTIC)
    with renderer_of(clean) as a, renderer_of(real) as b:
        yield a, b


def goal_pixels(r: SceneRenderer, category: int, spot, pose) -> np.ndarray:
    r.place_cylinders({category: spot})
    rgb, _ = r.render(*pose)
    seg = r.render_segmentation(*pose)
    return rgb[seg == r.model.geom(f"cylinder_{list(GOAL_COLORS)[category]}").id].astype(float) / 255


def test_lit_goals_are_habitats_goal_pixels(rooms):
    """Each lit goal is its albedo under the light: no channel below the darkest light's share of
    it, the mean near the pixels Habitat drew; black stays black, the lit side of white saturates."""
    _, r = rooms
    pose = ((1.0, 2.0), 0.0)
    for category, colour in enumerate(GOAL_COLORS):
        albedo, habitat = np.array(LIT_GOAL_ALBEDO[colour]), np.array(HABITAT_GOAL_MEANS[colour])
        px = goal_pixels(r, category, (3.0, 2.4), pose)
        assert len(px) > 200
        assert (px >= DARKEST * albedo - 1.5 / 255).all(), colour
        assert np.abs(px.mean(axis=0) - habitat).max() < 0.1, (colour, px.mean(axis=0))
        assert np.mean(px.std(axis=0)) > 0 or colour == "black"  # shaded, not flat
    assert (goal_pixels(r, 6, (3.0, 2.4), pose) == 0).all()  # black stays black (the entry: 0.0001)
    white = goal_pixels(r, 7, (3.0, 2.4), pose)
    assert 0.2 < np.mean((white == 1).all(axis=1)) < 1  # exact white where lit, as the entry matched it


def test_lit_goals_change_with_the_view(rooms):
    _, r = rooms
    near = goal_pixels(r, 0, (2.0, 2.0), ((1.0, 2.0), 0.0))[:, 0].mean()
    side = goal_pixels(r, 0, (2.0, 2.0), ((2.0, 0.8), math.pi / 2))[:, 0].mean()
    assert abs(near - side) > 1 / 255


def test_clean_goals_stay_exact(rooms):
    r, _ = rooms
    px = goal_pixels(r, 0, (3.0, 2.4), ((1.0, 2.0), 0.0))
    assert len(px) > 200 and (px == (1, 0, 0)).all()


def test_a_window_reads_depth_zero_and_near_white(rooms):
    """The kitchen's window in the outer wall at x = 10 (y 1.5 to 2.5, 0.9 to 2.1 m high)."""
    clean, real = rooms
    pose = ((6.0, 2.0), 0.0)
    rgb, depth = real.render(*pose)
    names = geom_names(real, real.render_segmentation(*pose))
    window = np.char.startswith(names.astype(str), "window_")
    assert window.sum() > 50
    assert (depth[window] == 0).all()
    assert (rgb[window] >= 230).all()
    assert (depth[~window] > 0).all()
    _, clean_depth = clean.render(*pose)
    assert (clean_depth > 0).all()
    # Everything but the window and its reveal (the shell) is where it was.
    same = ~window & (names != "outer_shell")
    assert same.sum() > 0.3 * SIZE * SIZE
    assert np.abs(depth[same] - clean_depth[same]).max() < 0.002


def test_far_walls_are_not_holes():
    """The far plane lies beyond the house: a wall 29 m away reads max_depth, not 0 (the corridor's
    end is too narrow for a window)."""
    corridor = Layout(id="corridor", boundary=rectangle(0, 0, 30, 1.4),
                      rooms=(Room("hallway", rectangle(0, 0, 30, 1.4)),), style=REALISTIC)
    with renderer_of(corridor) as r:
        _, depth = r.render((1.0, 0.7), 0.0)
    centre = depth[SIZE // 2 - 3:SIZE // 2 + 3, SIZE // 2 - 3:SIZE // 2 + 3]
    assert (centre == CAMERA.max_depth).all()
