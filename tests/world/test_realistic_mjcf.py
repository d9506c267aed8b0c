"""The MJCF writer's realistic style: each switch changes what it owns, the clean style nothing,
fixtures never block the agent, and one layout always gives the same bytes."""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.util
from pathlib import Path

import mujoco
import numpy as np
import pytest
import shapely

from sgolam_cli.categories import COLOURS
from sgolam_cli.world.mjcf import fixtures
from sgolam_cli.world.layout import Layout, Room, rectangle
from sgolam_cli.world.mjcf.materials import CEILING_WHITE, WALL_PAINTS, WHITE_CEILING_RATE, room_looks
from sgolam_cli.world.mjcf.builder import (DEPTH_HOLES_FLAG, GOAL_EMISSION, LIT_GOAL_ALBEDO, VISUAL_GROUP, ZFAR, build_mjcf,
                                   write_scene)
from sgolam_cli.world.style import CLEAN, REALISTIC, SceneStyle
from tests.layouts import wide_two_rooms

GEO_CHECK = Path("/work/shared/tools/geo_check.py")
# sha256 of scene.xml and its files as the writer made them before the realistic style existed:
# the clean style must keep them byte for byte.
CLEAN_DIGESTS = {"test_house": "cdb1810e090be04bd30e8a7024095bdd5489ba49c764642a0f3a432d89da0319",
                 "two_rooms": "875188e966f84de65871124ed168347014f6ba6249f98a1445503cc516912ce2"}


def styled(layout: Layout, *switches: str) -> Layout:
    return dataclasses.replace(layout, style=SceneStyle("test", frozenset(switches)) if switches else REALISTIC)


def digest(xml: str, assets: dict[str, bytes]) -> str:
    h = hashlib.sha256(xml.encode())
    for name in sorted(assets):
        h.update(name.encode())
        h.update(assets[name])
    return h.hexdigest()


def compile_scene(layout: Layout) -> mujoco.MjModel:
    xml, assets = build_mjcf(layout)
    return mujoco.MjModel.from_xml_string(xml, assets)


def names(model: mujoco.MjModel, prefix: str) -> list[str]:
    found = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]
    return [n for n in found if n.startswith(prefix)]


def house_with_rooms() -> Layout:
    """The test house (conftest.make_house) with its four rooms named."""
    from conftest import make_house

    rooms = (Room("kitchen", rectangle(0, 0, 5, 4)), Room("living_room", rectangle(0, 4, 5, 8)),
             Room("bedroom", rectangle(5, 0, 10, 8)), Room("bathroom", rectangle(0, 8, 4, 10)))
    return dataclasses.replace(make_house(), rooms=rooms)


@pytest.fixture(scope="module")
def realistic_house():
    return styled(house_with_rooms())


def test_clean_scenes_are_byte_identical_to_before(house):
    for layout in (house, wide_two_rooms()):
        assert layout.style == CLEAN
        assert digest(*build_mjcf(layout)) == CLEAN_DIGESTS[layout.id]


def test_a_layout_gives_the_same_files_every_time(realistic_house, tmp_path):
    first, second = build_mjcf(realistic_house), build_mjcf(realistic_house)
    assert first == second
    assert any(name.endswith(".png") for name in first[1])
    write_scene(realistic_house, tmp_path / "a")
    write_scene(realistic_house, tmp_path / "b")
    files = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert files == sorted(p.name for p in (tmp_path / "b").iterdir())
    assert all((tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes() for f in files)


def test_turning_a_switch_off_keeps_the_other_choices(realistic_house):
    """Choices are seeded by the layout without its style, so an ablation changes one factor."""
    full = room_looks(realistic_house, (0.5,) * 3, (0.5,) * 3)
    ablated = room_looks(styled(realistic_house, "photo_surfaces", "lit_goals", "depth_holes", "furniture_parts",
                                "matterport_scale"), (0.5,) * 3, (0.5,) * 3)
    assert [look.exposure for look in full] == [look.exposure for look in ablated]
    assert fixtures.windows(realistic_house) == fixtures.windows(dataclasses.replace(realistic_house, style=CLEAN))


def test_lit_goals_are_shaded_not_emissive(house):
    for layout, emission in ((house, 1.0), (styled(house, "lit_goals"), GOAL_EMISSION)):
        model = compile_scene(layout)
        for colour in ("red", "white", "black"):
            assert model.material(f"mat_goal_{colour}").emission[0] == pytest.approx(emission)
    lit, exact = compile_scene(styled(house, "lit_goals")), compile_scene(house)
    for colour in COLOURS:  # Habitat's goal pixels: green and blue far darker than their primaries
        assert list(lit.material(f"mat_goal_{colour}").rgba[:3]) == pytest.approx(LIT_GOAL_ALBEDO[colour], abs=1e-6)
    assert lit.material("mat_goal_green").rgba[1] < 0.25 and lit.material("mat_goal_blue").rgba[2] < 0.6
    assert list(exact.material("mat_goal_green").rgba[:3]) == [0, 1, 0]  # clean: the exact primary


def test_photo_surfaces_add_textures_lamps_screens_and_shadows():
    layout = styled(house_with_rooms(), "photo_surfaces")
    xml, assets = build_mjcf(layout)
    assert {"tex_plaster.png", "tex_wood.png", "tex_tiles.png", "tex_fabric.png"} <= set(assets)
    model = mujoco.MjModel.from_xml_string(xml, assets)
    assert len(names(model, "lamp_")) == len(layout.rooms)
    assert names(model, "contact_shadows")
    assert 0 < model.nlight <= 8 - 1  # the headlight is the eighth
    assert {f"floor_{i}" for i in range(len(layout.rooms))} <= set(names(model, "floor"))


def test_confounders_paint_rooms_at_the_documented_rates():
    """Over many rooms the wall paints and white ceilings come at the documented rates."""
    rooms = tuple(Room("bedroom", rectangle(x, 0, x + 1, 1)) for x in range(400))
    layout = dataclasses.replace(Layout("many", rectangle(0, 0, 400, 1), rooms=rooms), style=REALISTIC)
    looks = room_looks(layout, (0.5,) * 3, (0.5,) * 3)
    for name, (rate, rgb) in WALL_PAINTS.items():
        share = np.mean([look.wall_rgb == rgb for look in looks])
        assert abs(share - rate) < 0.06, name
    assert abs(np.mean([look.ceiling_rgb == CEILING_WHITE for look in looks]) - WHITE_CEILING_RATE) < 0.06
    clean_paint = room_looks(styled(layout, "photo_surfaces"), (0.5,) * 3, (0.4,) * 3)
    assert {look.wall_rgb for look in clean_paint} == {(0.5,) * 3}


def test_confounders_keep_layout_colours(house):
    red_table = house.furniture[0]
    assert red_table.color == (1.0, 0.0, 0.0)
    assert compile_scene(house).material("mat_furniture_0").rgba[0] < 0.85
    assert list(compile_scene(styled(house, "confounders")).material("mat_furniture_0").rgba[:3]) == [1, 0, 0]


def test_depth_holes_cut_windows_above_a_full_sill(house):
    layout = styled(house, "depth_holes")
    model = compile_scene(layout)
    openings = fixtures.windows(layout)
    assert openings and len(names(model, "window_")) == len(openings)
    assert model.vis.map.zfar * model.stat.extent >= ZFAR
    flag = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, DEPTH_HOLES_FLAG)
    assert flag >= 0 and compile_scene(house).nnumeric == 0
    pane = model.geom("window_0")
    assert model.material(pane.matid[0]).rgba[3] < 0.995  # drawn transparent: no depth written
    # The shell below the sill covers the whole wall footprint: the same area as without windows.
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    shell = model.geom("outer_shell").id
    mesh = model.geom_dataid[shell]
    verts = model.mesh_vert[model.mesh_vertadr[mesh]:model.mesh_vertadr[mesh] + model.mesh_vertnum[mesh]]
    world = verts @ data.geom_xmat[shell].reshape(3, 3).T + data.geom_xpos[shell]
    assert set(np.round(world[:, 2], 6)) == {0.0, fixtures.WINDOW_SILL, fixtures.WINDOW_TOP, layout.wall_height}


def test_fixtures_are_visual_only(realistic_house):
    model = compile_scene(realistic_house)
    for prefix in ("window_", "lamp_", "screen_", "contact_shadows"):
        for name in names(model, prefix):
            g = model.geom(name)
            assert (g.group[0], g.contype[0], g.conaffinity[0]) == (VISUAL_GROUP, 0, 0), name


def test_geo_check_sees_the_same_free_space(realistic_house, tmp_path):
    """The independent checker's reachable free space equals the layout's, as in the clean style
    (cells within 1.5 cm of an obstacle's edge may differ by rasterisation)."""
    pytest.importorskip("skfmm")
    import cv2

    spec = importlib.util.spec_from_file_location("geo_check", GEO_CHECK)
    geo_check = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(geo_check)
    scene = geo_check.Scene(str(write_scene(realistic_house, tmp_path / "house")))
    _, labels = cv2.connectedComponents((scene.static == 0).astype(np.uint8), connectivity=4)
    reached = labels == labels[scene.cell((3.0, 2.5))]
    x, y = scene.X.ravel(), scene.Y.ravel()
    free = shapely.contains_xy(realistic_house.free_floor(), x, y).reshape(scene.shape)
    obstacles = shapely.union_all([realistic_house.outer_shell(), *realistic_house.obstacles()])
    near_edge = (shapely.distance(obstacles.boundary, shapely.points(x, y)) <= 0.015).reshape(scene.shape)
    assert free.sum() > 50 / 0.01 ** 2
    assert ((reached != free) & ~near_edge).sum() == 0


def test_rewriting_a_scene_clean_removes_its_textures(realistic_house, tmp_path):
    write_scene(realistic_house, tmp_path)
    assert list(tmp_path.glob("tex_*.png"))
    write_scene(dataclasses.replace(realistic_house, style=CLEAN), tmp_path)
    assert not list(tmp_path.glob("tex_*.png"))
