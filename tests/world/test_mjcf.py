"""The MJCF writer: names, conventions, geometry an independent reader sees, file sizes."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
import shapely

from sgolam_cli.embodiment import MULTION_CAMERA, CameraSpec
from sgolam_cli.world.mjcf.builder import (AGENT_BODY, AGENT_CAMERA, CYLINDER_NAMES,
                                   GOAL_COLORS, LINTEL_BOTTOM, SURFACE_MAX, SURFACE_MIN,
                                   build_mjcf, safe_surface_color, write_scene)

GEO_CHECK = Path("/work/shared/tools/geo_check.py")


@pytest.fixture
def house_model(house, tmp_path):
    path = write_scene(house, tmp_path / "house")
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return model, data


def geom_z_range(model, data, geom: int) -> tuple[float, float]:
    """Lowest and highest z of a box or mesh geom in the world frame."""
    if model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_MESH:
        mid = model.geom_dataid[geom]
        v = model.mesh_vert[model.mesh_vertadr[mid]:model.mesh_vertadr[mid] + model.mesh_vertnum[mid]]
        z = v @ data.geom_xmat[geom].reshape(3, 3)[2] + data.geom_xpos[geom][2]
        return float(z.min()), float(z.max())
    reach = np.abs(data.geom_xmat[geom].reshape(3, 3)[2]) @ model.geom_size[geom]
    return data.geom_xpos[geom][2] - reach, data.geom_xpos[geom][2] + reach


def geom_names(model, prefix: str) -> list[str]:
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]
    return [n for n in names if n.startswith(prefix)]


def test_compiles_with_the_expected_parts(house_model, house):
    model, _ = house_model
    pieces = sum(len(w.solid_pieces()) for w in house.walls)
    doors = sum(len(w.doors) for w in house.walls)
    assert len(geom_names(model, "wall_")) == pieces
    assert len(geom_names(model, "lintel_")) == doors
    assert len(geom_names(model, "furniture_")) == len(house.furniture)
    assert {"floor", "ceiling", "outer_shell"} <= set(geom_names(model, ""))


def test_cylinders_are_named_mocap_bodies_that_move_without_recompiling(house_model):
    model, data = house_model
    assert list(GOAL_COLORS) == ["red", "green", "blue", "cyan", "magenta", "yellow", "black", "white"]
    for k, name in enumerate(CYLINDER_NAMES):
        body = model.body(name)
        assert body.mocapid[0] >= 0
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == body.id]
        assert len(geoms) == 1
        g = geoms[0]
        assert model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CYLINDER
        assert model.geom_size[g][:2] == pytest.approx([0.15, 0.5])
        assert data.geom_xpos[g][2] + 0.5 < -1.0  # parked below the floor
        data.mocap_pos[body.mocapid[0]] = (2.0 + k, 3.0, 0.0)
    mujoco.mj_kinematics(model, data)
    for k, name in enumerate(CYLINDER_NAMES):
        g = model.geom(name).id
        assert data.geom_xpos[g] == pytest.approx([2.0 + k, 3.0, 0.5])  # standing on the floor


def test_goal_materials_are_exact_and_emissive(house_model):
    model, _ = house_model
    for colour, rgb in GOAL_COLORS.items():
        mat = model.material(f"mat_goal_{colour}")
        assert mat.rgba[:3] * 255 == pytest.approx(rgb)
        assert (mat.emission[0], mat.specular[0], mat.shininess[0], mat.reflectance[0]) == (1, 0, 0, 0)


def test_surface_colours_stay_away_from_pure_values():
    for rgb in [(1, 0, 0), (0, 0, 0), (1, 1, 1), (0.3, 0.9, 0.1)]:
        safe = safe_surface_color(rgb)
        assert all(SURFACE_MIN <= c <= SURFACE_MAX for c in safe)
    assert SURFACE_MIN >= 0.2 and SURFACE_MAX <= 0.85


def test_agent_camera_is_level_at_088_m_with_79_degree_hfov(house_model):
    model, data = house_model
    body = model.body(AGENT_BODY)
    assert not [g for g in range(model.ngeom) if model.geom_bodyid[g] == body.id]
    cam = model.camera(AGENT_CAMERA)
    assert cam.fovy[0] == pytest.approx(79.0)
    yaw = 0.7
    data.mocap_pos[body.mocapid[0]] = (2.0, 3.0, 0.0)
    data.mocap_quat[body.mocapid[0]] = (math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)
    xmat = data.cam_xmat[cam.id].reshape(3, 3)
    assert data.cam_xpos[cam.id] == pytest.approx([2.0, 3.0, MULTION_CAMERA.height_m])
    assert -xmat[:, 2] == pytest.approx([math.cos(yaw), math.sin(yaw), 0], abs=1e-9)  # looks ahead
    assert xmat[:, 1] == pytest.approx([0, 0, 1], abs=1e-9)  # image up is world up


def test_fovy_follows_the_aspect_ratio():
    assert CameraSpec(256, 256).fovy_deg() == pytest.approx(79.0)
    fovy = CameraSpec(320, 240).fovy_deg()
    assert math.tan(math.radians(fovy) / 2) == pytest.approx(math.tan(math.radians(79) / 2) * 0.75)


def test_visual_settings(two_rooms):
    xml, assets = build_mjcf(two_rooms, (160, 120))
    model = mujoco.MjModel.from_xml_string(xml, assets)
    assert (model.vis.global_.offwidth, model.vis.global_.offheight) == (160, 120)
    assert model.vis.quality.offsamples == 0
    assert model.vis.map.znear * model.stat.extent == pytest.approx(0.02, rel=1e-6)
    assert model.vis.map.zfar * model.stat.extent == pytest.approx(20.0, rel=1e-6)
    assert all(model.light_castshadow == 0)


def test_lintels_span_door_tops_only(house_model, house):
    model, data = house_model
    lintels = geom_names(model, "lintel_")
    assert lintels
    for name in lintels:
        lo, hi = geom_z_range(model, data, model.geom(name).id)
        assert lo == pytest.approx(LINTEL_BOTTOM) and lo > 1.5
        assert hi == pytest.approx(house.wall_height)


def test_static_geoms_are_collidable_group_0(house_model):
    model, data = house_model
    cylinders = {model.geom(n).id for n in CYLINDER_NAMES}
    for g in range(model.ngeom):
        if g in cylinders:
            continue
        assert model.geom_group[g] == 0
        assert model.geom_contype[g] != 0 and model.geom_conaffinity[g] != 0
        lo, hi = geom_z_range(model, data, g)
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g)
        if name.startswith(("wall_", "outer_shell", "furniture_")):
            assert lo == pytest.approx(0.0, abs=1e-6)


def test_rectangles_are_boxes_and_other_footprints_meshes(house_model, house):
    model, _ = house_model
    kinds = {i: model.geom_type[model.geom(f"furniture_{i}").id] for i in range(len(house.furniture))}
    box, mesh = mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_MESH
    assert [kinds[i] for i in range(6)] == [box, box, mesh, mesh, box, box]  # shelf is rotated


def test_scene_files_are_small_and_stale_meshes_removed(house, two_rooms, tmp_path):
    scene_dir = tmp_path / "scene"
    write_scene(house, scene_dir)
    files = sorted(p.name for p in scene_dir.iterdir())
    assert files == ["mesh_furniture_2.obj", "mesh_furniture_3.obj", "mesh_outer_shell.obj",
                     "scene.xml"]
    assert sum(p.stat().st_size for p in scene_dir.iterdir()) < 50_000
    write_scene(two_rooms, scene_dir)  # rectangles only: no furniture meshes
    assert sorted(p.name for p in scene_dir.iterdir()) == ["mesh_outer_shell.obj", "scene.xml"]


def test_build_is_deterministic(house):
    assert build_mjcf(house) == build_mjcf(house)


def test_geo_check_sees_the_layout_obstacles(house, tmp_path):
    """The independent checker's free space equals the layout's (walls, doors, furniture)."""
    pytest.importorskip("skfmm")
    spec = importlib.util.spec_from_file_location("geo_check", GEO_CHECK)
    geo_check = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(geo_check)
    scene = geo_check.Scene(str(write_scene(house, tmp_path / "house")))
    import cv2

    occupied = scene.static.astype(bool)
    _, labels = cv2.connectedComponents((~occupied).astype(np.uint8), connectivity=4)
    reached = labels == labels[scene.cell((3.0, 2.5))]
    x, y = scene.X.ravel(), scene.Y.ravel()
    free = shapely.contains_xy(house.free_floor(), x, y).reshape(scene.shape)
    obstacles = shapely.union_all([house.outer_shell(), *house.obstacles()])
    near_edge = (shapely.distance(obstacles.boundary, shapely.points(x, y)) <= 0.015)
    mismatch = (reached != free) & ~near_edge.reshape(scene.shape)
    assert free.sum() > 50 / 0.01 ** 2  # the whole house is one free component, doors open
    assert mismatch.sum() == 0
