"""The offscreen renderer: exact goal colours, metric depth, image orientation, no false goals."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.task.scene import LoadedScene
from sgolam_cli.task.spec import TaskInfo
from sgolam_cli.world.layout import Layout, rectangle
from sgolam_cli.world.mjcf.builder import CYLINDER_NAMES, GOAL_COLORS, build_mjcf

SIZE = 128  # small images keep the tests fast; the conventions do not depend on size
CAMERA = CameraSpec(SIZE, SIZE)
MAX_DEPTH = MULTION_CAMERA.max_depth


def compile_layout(layout: Layout, size: int = SIZE) -> mujoco.MjModel:
    xml, assets = build_mjcf(layout, (size, size))
    return mujoco.MjModel.from_xml_string(xml, assets)


@pytest.fixture
def two_rooms_renderer(two_rooms):
    renderer = SceneRenderer(compile_layout(two_rooms), CAMERA)
    yield renderer
    renderer.close()


@pytest.fixture(scope="module")
def house_renderer():
    from conftest import make_house

    renderer = SceneRenderer(compile_layout(make_house()), CAMERA)
    yield renderer
    renderer.close()


def geom_id(model, name: str) -> int:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)


def test_red_cylinder_two_metres_ahead_is_exactly_red(two_rooms_renderer):
    r = two_rooms_renderer
    r.place_cylinders({0: (3.0, 2.0)})
    rgb, depth = r.render((1.0, 2.0), 0.0)
    seg = r.render_segmentation((1.0, 2.0), 0.0)
    red = seg == geom_id(r.model, "cylinder_red")
    assert red.sum() > 200
    assert (rgb[red] == (255, 0, 0)).all()
    centre = SIZE // 2
    assert red[centre, centre]
    # The pixel centre ray is 0.5 px off the axis; the cylinder's front is 1.85 m ahead.
    assert depth[centre, centre] == pytest.approx(1.85, abs=0.01)
    assert not (rgb[~red] == (255, 0, 0)).all(axis=-1).any()


def test_every_goal_colour_is_exact(two_rooms_renderer):
    r = two_rooms_renderer
    r.place_cylinders({k: (3.0, 0.5 + 0.4 * k) for k in range(8)})  # a row across the view
    rgb, _ = r.render((0.3, 2.0), 0.0)
    seg = r.render_segmentation((0.3, 2.0), 0.0)
    for name, colour in zip(CYLINDER_NAMES, GOAL_COLORS.values()):
        mask = seg == geom_id(r.model, name)
        assert mask.sum() > 20, name
        assert (rgb[mask] == colour).all(), name


def test_wall_depth_is_metric_z_depth(two_rooms_renderer):
    r = two_rooms_renderer
    r.park_cylinders()
    rgb, depth = r.render((0.5, 2.0), 0.0)  # facing the interior wall at x = 4 - 0.05 through a door
    seg = r.render_segmentation((0.5, 2.0), 0.0)
    wall = np.isin(seg, [geom_id(r.model, "wall_0_0"), geom_id(r.model, "wall_0_1")])
    assert wall.sum() > 500
    # Every pixel of the wall's face is at the same z-depth, 3.45 m, whatever its ray angle.
    assert np.abs(depth[wall] - 3.45).max() < 0.01
    shell = seg == geom_id(r.model, "outer_shell")
    far = shell[:, SIZE // 2 - 2:SIZE // 2 + 2]  # the far wall at x = 6, seen through the door
    assert np.abs(depth[:, SIZE // 2 - 2:SIZE // 2 + 2][far] - 5.5).max() < 0.01


def ray_depth_errors(r: SceneRenderer, depth: np.ndarray, pos, yaw: float, hfov_deg: float,
                     camera_height: float, max_depth: float, count: int = 300) -> list[float]:
    """|rendered depth - mj_ray's distance along the axis| at random pixels, for rays built from
    the given intrinsics (what an agent is told), where the ray hits within max_depth."""
    height, width = depth.shape
    rng = np.random.default_rng(0)
    rows, cols = rng.integers(0, height, count), rng.integers(0, width, count)
    focal = (width / 2) / math.tan(math.radians(hfov_deg) / 2)
    forward = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    left = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    origin = np.array([pos[0], pos[1], camera_height])
    geomid = np.zeros(1, np.int32)
    errors = []
    for row, col in zip(rows, cols):
        x = (col + 0.5 - width / 2) / focal  # image right
        y = (height / 2 - row - 0.5) / focal  # image up
        ray = forward - x * left + y * np.array([0, 0, 1.0])
        dist = mujoco.mj_ray(r.model, r.data, origin, ray / np.linalg.norm(ray), None, 1, -1, geomid)
        z = dist * (ray / np.linalg.norm(ray)) @ forward
        if dist > 0 and z < max_depth - 0.1:
            errors.append(abs(depth[row, col] - z))
    return errors


def test_depth_matches_ray_casting(house_renderer):
    """Random pixels: the renderer's depth equals mj_ray's distance projected on the axis."""
    r = house_renderer
    r.park_cylinders()
    pos, yaw = (3.0, 2.5), 0.4
    _, depth = r.render(pos, yaw)
    errors = ray_depth_errors(r, depth, pos, yaw, CAMERA.hfov_deg, CAMERA.height_m, CAMERA.max_depth)
    assert len(errors) > 250
    assert np.median(errors) < 0.002 and np.percentile(errors, 99) < 0.03  # edges can miss by a px


def test_a_custom_camera_renders_what_the_agent_is_told(tmp_path):
    """Another FOV, height, depth clip and image shape: the images agree with TaskInfo's
    intrinsics (rays from its hfov and camera height hit where the depth says), and the clip."""
    from conftest import make_house
    from sgolam_cli.world.scene_store import save_scene

    house = make_house()
    save_scene(house, tmp_path, f"val/{house.id}", image_size=(160, 120))
    camera = CameraSpec(width=160, height=120, hfov_deg=60.0, height_m=1.2, max_depth=4.0)
    scene = LoadedScene.from_disk(tmp_path, f"val/{house.id}", camera=camera)
    try:
        r = scene.renderer
        r.park_cylinders()
        pos, yaw = (3.0, 2.5), 0.4
        rgb, depth = r.render(pos, yaw)
        info = TaskInfo(goals=(0,), image_size=(camera.height, camera.width), hfov_deg=camera.hfov_deg,
                        camera_height=camera.height_m, max_depth=camera.max_depth)
        assert rgb.shape == (120, 160, 3) and depth.shape == (120, 160)
        assert depth.max() <= 4.0 and (depth == 4.0).any()
        errors = ray_depth_errors(r, depth, pos, yaw, info.hfov_deg, info.camera_height, info.max_depth)
        assert len(errors) > 100
        assert np.median(errors) < 0.002 and np.percentile(errors, 95) < 0.03
        # The default intrinsics would not fit these images: the check can fail.
        wrong = ray_depth_errors(r, depth, pos, yaw, 79.0, 0.88, info.max_depth)
        assert np.median(wrong) > 0.02
    finally:
        scene.close()


def test_a_camera_beyond_the_far_plane_is_refused(two_rooms):
    with pytest.raises(ValueError, match="far plane"):
        SceneRenderer(compile_layout(two_rooms), CameraSpec(SIZE, SIZE, max_depth=500.0))


def test_depth_is_clipped_at_ten_metres():
    corridor = Layout(id="corridor", boundary=rectangle(0, 0, 30, 3))
    with SceneRenderer(compile_layout(corridor), CAMERA) as r:
        rgb, depth = r.render((1.0, 1.5), 0.0)
    assert depth.dtype == np.float32 and depth.shape == (SIZE, SIZE)
    assert rgb.dtype == np.uint8 and rgb.shape == (SIZE, SIZE, 3)
    assert depth.max() == MAX_DEPTH and depth.min() >= 0
    assert (depth[SIZE // 2 - 3:SIZE // 2 + 3, SIZE // 2 - 3:SIZE // 2 + 3] == MAX_DEPTH).all()


def test_image_is_right_way_up_and_not_mirrored(two_rooms_renderer):
    r = two_rooms_renderer
    r.place_cylinders({"cylinder_blue": (2.5, 2.8)})  # ahead and to the left
    seg = r.render_segmentation((1.0, 2.0), 0.0)
    model = r.model
    assert (seg[-1] == geom_id(model, "floor")).mean() > 0.5
    assert (seg[0] == geom_id(model, "ceiling")).mean() > 0.5
    cols = np.nonzero((seg == geom_id(model, "cylinder_blue")).any(axis=0))[0]
    assert len(cols) and cols.max() < SIZE // 2


def test_surfaces_never_look_like_goals(house_renderer):
    """No pixel of a wall, floor, ceiling or furniture (pure red, black, white, cyan, yellow in the
    layout) comes within 10/255 of a goal colour, and nothing shows the empty background."""
    from conftest import make_house
    from shapely.geometry import Point, Polygon

    r, house = house_renderer, make_house()
    r.park_cylinders()
    goals = np.array(list(GOAL_COLORS.values()), int)
    free = house.free_floor().buffer(-0.15)
    worst = 255
    for i, item in enumerate(house.furniture):  # look at each piece from about 1.6 m
        centre = Polygon(item.footprint).centroid
        for angle in np.linspace(0, 2 * math.pi, 24, endpoint=False):
            pos = (centre.x + 1.6 * math.cos(angle), centre.y + 1.6 * math.sin(angle))
            if free.contains(Point(pos)):
                break
        yaw = angle + math.pi
        rgb, _ = r.render(pos, yaw)
        seg = r.render_segmentation(pos, yaw)
        assert (seg == geom_id(r.model, f"furniture_{i}")).sum() > 100
        assert (seg >= 0).all()
        px = rgb.reshape(-1, 1, 3).astype(int)
        worst = min(worst, int(np.abs(px - goals[None]).max(axis=-1).min()))
    assert worst > 10


def test_place_cylinders_by_name_or_id_and_parking(two_rooms_renderer):
    r = two_rooms_renderer
    r.place_cylinders({"cylinder_green": (1.0, 1.0), 7: (2.0, 2.0)})
    mocap = r.data.mocap_pos
    green = r.model.body("cylinder_green").mocapid[0]
    white = r.model.body("cylinder_white").mocapid[0]
    red = r.model.body("cylinder_red").mocapid[0]
    assert list(mocap[green]) == [1.0, 1.0, 0.0] and list(mocap[white]) == [2.0, 2.0, 0.0]
    assert mocap[red][2] < -1
    r.place_cylinders({0: (3.0, 3.0)}, park_others=False)
    assert list(mocap[green]) == [1.0, 1.0, 0.0] and list(mocap[red]) == [3.0, 3.0, 0.0]
    with pytest.raises(ValueError, match="unknown cylinder 'cylinder_pink'"):
        r.place_cylinders({"cylinder_pink": (0, 0)})
    with pytest.raises(ValueError, match="outside 0..7"):
        r.place_cylinders({8: (0, 0)})


def test_image_larger_than_the_buffer_is_refused(two_rooms):
    with pytest.raises(ValueError, match="exceeds the scene's offscreen buffer"):
        SceneRenderer(compile_layout(two_rooms, 64), CameraSpec(128, 128))


def test_closed_renderer_refuses_to_render(two_rooms):
    r = SceneRenderer(compile_layout(two_rooms), CAMERA)
    r.close()
    r.close()  # idempotent
    with pytest.raises(RuntimeError, match="closed"):
        r.render((1.0, 2.0), 0.0)
