"""Skipping hidden geoms: only geoms that truly cannot show are skipped (brute-force geometry), and
a frame drawn without them is the same to the bit, colour, depth and segmentation."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import shapely

from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.sim.hidden_geoms import behind_walls, frustum_normals, outside_frustum
from sgolam_cli.sim.renderer import SceneRenderer

REPO = Path(__file__).resolve().parents[2]
WALL = np.array([[2.0, -1.0, 2.0, 1.0, 0.05, 0.0, 2.5]])  # x = 2, y in [-1, 1], 0.1 m thick, 2.5 m tall
CAMERA = np.array([0.0, 0.0, 0.88])


def boxes(*rows):
    """(centres, half sizes) of boxes given as (x, y, z, hx, hy, hz)."""
    array = np.array(rows, float)
    return array[:, :3], array[:, 3:]


def test_a_box_right_behind_a_wall_is_hidden_and_one_past_its_end_or_top_is_not():
    centres, half = boxes((3.0, 0.0, 0.4, 0.2, 0.2, 0.4),  # behind the middle: hidden
                          (3.0, 1.3, 0.4, 0.2, 0.2, 0.4),  # past the wall's end, in its wedge's edge
                          (3.0, 0.0, 3.0, 0.2, 0.2, 1.0),  # seen over the wall's top
                          (3.0, 0.0, 2.4, 0.2, 0.2, 0.3),  # above the top, but seen from below it: hidden
                          (1.0, 0.0, 0.4, 0.2, 0.2, 0.4),  # on the camera's side
                          (2.3, 0.0, 0.0, 0.2, 0.2, 0.01))  # a flat rug right behind: rays cross at the foot
    assert behind_walls(CAMERA, centres, half, WALL, 0.003).tolist() == [True, False, False, True, False, False]


def test_a_camera_against_the_wall_hides_nothing():
    centres, half = boxes((3.0, 0.0, 0.4, 0.2, 0.2, 0.4))
    assert behind_walls(np.array([1.9, 0.0, 0.88]), centres, half, WALL, 0.003).tolist() == [False]
    assert behind_walls(np.array([1.5, 0.0, 0.88]), centres, half, WALL, 0.003).tolist() == [True]


def _segment_crosses_box(start: np.ndarray, end: np.ndarray, wall: np.ndarray) -> bool:
    """Slab test: does the segment pass through the inside of the wall's box?"""
    ax, ay, bx, by, half_t, z0, z1 = wall
    along = np.array([bx - ax, by - ay]) / math.hypot(bx - ax, by - ay)
    across = np.array([-along[1], along[0]])
    centre = np.array([(ax + bx) / 2, (ay + by) / 2])
    half_len = math.hypot(bx - ax, by - ay) / 2
    low, high = 0.0, 1.0
    for origin, direction, lo, hi in (
            ((start[:2] - centre) @ along, (end[:2] - start[:2]) @ along, -half_len, half_len),
            ((start[:2] - centre) @ across, (end[:2] - start[:2]) @ across, -half_t, half_t),
            (start[2], end[2] - start[2], z0, z1)):
        if abs(direction) < 1e-12:
            if not lo < origin < hi:
                return False
            continue
        t0, t1 = sorted(((lo - origin) / direction, (hi - origin) / direction))
        low, high = max(low, t0), min(high, t1)
    return low < high


def test_every_box_it_hides_is_behind_the_wall_from_all_its_corners_and_edges():
    rng = np.random.default_rng(7)
    n = 3000
    centres = np.column_stack([rng.uniform(-1, 6, n), rng.uniform(-3, 3, n), rng.uniform(0, 2.5, n)])
    half = rng.uniform(0.02, 0.6, (n, 3))
    hidden = behind_walls(CAMERA, centres, half, WALL, 0.003)
    assert 50 < hidden.sum() < n - 50  # both answers occur
    for centre, h in zip(centres[hidden], half[hidden]):
        points = centre + h * rng.uniform(-1, 1, (40, 3))
        corners = centre + h * np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        for point in np.concatenate([points, corners]):
            assert _segment_crosses_box(CAMERA, point, WALL[0]), (centre, h, point)


def test_boxes_outside_the_frustum_project_nowhere_into_the_image():
    rng = np.random.default_rng(2)
    yaw = 0.7
    axes = np.array([[math.sin(yaw), 0, -math.cos(yaw)], [-math.cos(yaw), 0, -math.sin(yaw)], [0, 1, 0]])
    half_h = half_v = math.radians(40)
    n = 2000
    centres = rng.uniform(-6, 6, (n, 3))
    rotations = np.linalg.qr(rng.normal(size=(n, 3, 3)))[0]
    half_axes = rotations * rng.uniform(0.02, 1.5, (n, 1, 3))
    outside = outside_frustum(centres, half_axes, CAMERA, frustum_normals(axes, half_h, half_v))
    assert 200 < outside.sum() < n - 200
    for centre, box in zip(centres[outside], half_axes[outside]):
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        points = centre + np.concatenate([rng.uniform(-1, 1, (200, 3)), corners]) @ box.T
        local = (points - CAMERA) @ axes
        ahead = local[:, 2] < 0
        x, y = local[ahead, 0] / -local[ahead, 2], local[ahead, 1] / -local[ahead, 2]
        assert not ((np.abs(x) <= math.tan(half_h)) & (np.abs(y) <= math.tan(half_v))).any()


def _frames_with_and_without_skipping(scene, episode, camera: CameraSpec, count: int) -> list[int]:
    """Renders count random free poses with and without skipping hidden geoms, asserting the
    same colour, depth and segmentation; returns the geoms drawn per frame when skipping."""
    xml = str(REPO / "scenes" / episode.scene_id / "scene.xml")
    skipping = SceneRenderer(mujoco.MjModel.from_xml_path(xml), camera)
    every = SceneRenderer(mujoco.MjModel.from_xml_path(xml), camera, skip_hidden=False)
    drawn = []
    try:
        for renderer in (skipping, every):
            renderer.place_cylinders({g.category_id: g.position[:2] for g in episode.cylinders})
        rng = np.random.default_rng(11)
        (x0, y0, x1, y1) = scene.nav.region.bounds
        while len(drawn) < count:
            position = rng.uniform((x0, y0), (x1, y1))
            if not scene.nav.region.contains(shapely.Point(position)):
                continue
            yaw = rng.uniform(-math.pi, math.pi)
            rgb, depth = skipping.render(position, yaw)
            drawn.append(skipping.drawn_geoms())
            want_rgb, want_depth = every.render(position, yaw)
            assert np.array_equal(rgb, want_rgb) and np.array_equal(depth, want_depth), (position, yaw)
            assert np.array_equal(skipping.render_segmentation(position, yaw),
                                  every.render_segmentation(position, yaw)), (position, yaw)
    finally:
        skipping.close()
        every.close()
    return drawn


def test_frames_without_the_hidden_geoms_are_the_same_to_the_bit(realistic_scene):
    scene, episode = realistic_scene
    drawn = _frames_with_and_without_skipping(scene, episode, MULTION_CAMERA, 60)
    assert np.mean(drawn) < 0.5 * scene.renderer.model.ngeom  # most geoms were left out


def test_a_wide_low_image_from_higher_up_is_the_same_to_the_bit_too(realistic_scene):
    scene, episode = realistic_scene  # the horizontal field of view follows from the aspect
    drawn = _frames_with_and_without_skipping(scene, episode, CameraSpec(160, 96, hfov_deg=100.0, height_m=1.3), 30)
    assert np.mean(drawn) < 0.6 * scene.renderer.model.ngeom


def test_the_model_keeps_its_groups_so_a_later_renderer_of_it_draws_the_same(realistic_scene):
    scene, episode = realistic_scene
    model = mujoco.MjModel.from_xml_path(str(REPO / "scenes" / episode.scene_id / "scene.xml"))
    groups = model.geom_group.copy()
    position, yaw = scene.nav.region.representative_point().coords[0], 0.3
    with SceneRenderer(model, scene.renderer.camera) as first:
        want = first.render(position, yaw)
    assert np.array_equal(model.geom_group, groups)
    with SceneRenderer(model, scene.renderer.camera) as second:
        got = second.render(position, yaw)
    assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1])
