"""Furniture in scene.xml: one static geom per part at its z range, its materials and colours;
clean scenes stay byte for byte what was committed."""

from __future__ import annotations

import dataclasses
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from sgolam_cli.world.mjcf import builder as mjcf
from sgolam_cli.world.dataset.generator import episode_seed
from sgolam_cli.world.houses.furnish import furnish
from sgolam_cli.world.houses.generate import generate_house
from sgolam_cli.world.mjcf.builder import build_mjcf, safe_surface_color, write_scene
from sgolam_cli.world.style import REALISTIC
from tests.world.overhangs import table_on_legs
from tests.world.test_mjcf import geom_z_range

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def house():
    plan = dataclasses.replace(generate_house(13, "house_13", furnished=False), style=REALISTIC)
    return dataclasses.replace(plan, furniture=tuple(furnish(plan, np.random.default_rng(13))))


@pytest.fixture(scope="module")
def compiled(house, tmp_path_factory):
    model = mujoco.MjModel.from_xml_path(str(write_scene(house, tmp_path_factory.mktemp("house"))))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return model, data


def test_one_static_geom_per_part_at_its_heights(house, compiled):
    model, data = compiled
    meshes = 0
    for i, piece in enumerate(house.furniture):
        for j, part in enumerate(piece.parts):
            g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"furniture_{i}_{j}")
            assert g >= 0 and model.geom_group[g] == 0 and model.geom_contype[g] == 1
            assert geom_z_range(model, data, g) == pytest.approx((part.z_bottom, part.z_top), abs=1e-4)
            is_mesh = model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH
            assert is_mesh == (len(part.footprint) != 4)  # octagons are prisms, rectangles boxes
            meshes += is_mesh
    assert meshes  # plant foliage, round cushions
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "furniture_0") == -1


def part_colours(xml: str) -> dict[str, tuple[float, ...]]:
    """The RGB of every furniture geom's material, by geom name."""
    root = ET.fromstring(xml)
    rgba = {m.get("name"): tuple(float(c) for c in m.get("rgba").split()[:3])
            for m in root.iter("material") if m.get("rgba")}
    return {g.get("name"): rgba[g.get("material")] for g in root.iter("geom")
            if g.get("name").startswith("furniture_")}


def test_each_part_shows_its_colour_kept_with_confounders_and_muted_without(house):
    # Without the highlight roll-off, which scales the colours afterwards (tests/world/test_highlights.py).
    unrolled = REALISTIC.without("photo_surfaces")
    shown = part_colours(build_mjcf(dataclasses.replace(house, style=unrolled))[0])
    muted = part_colours(build_mjcf(dataclasses.replace(house, style=unrolled.without("confounders")))[0])
    own = 0
    for i, piece in enumerate(house.furniture):
        for j, part in enumerate(piece.parts):
            colour = part.color or piece.color
            own += part.color is not None
            assert shown[f"furniture_{i}_{j}"] == pytest.approx(colour, abs=1e-8)
            assert muted[f"furniture_{i}_{j}"] == pytest.approx(safe_surface_color(colour), abs=1e-8)
    assert own  # legs, cushions, screens, pots of their own colours


def test_a_material_takes_its_texture_when_the_scene_has_one(monkeypatch):
    add_textures = mjcf._SceneBuilder._materials

    def with_wood(self):
        add_textures(self)
        ET.SubElement(self.asset, "texture", name="tex_furniture_wood", type="2d", builtin="flat",
                      width="8", height="8")

    monkeypatch.setattr(mjcf._SceneBuilder, "_materials", with_wood)
    xml, _ = build_mjcf(table_on_legs())
    assert '<material name="mat_furniture_0" texture="tex_furniture_wood"' in xml
    assert '<material name="mat_furniture_1" texture="tex_furniture"' in xml  # the rug: carpet


def test_committed_clean_scenes_are_what_the_code_makes():
    """The clean style draws what it always drew: minival rebuilt from its seeds (Makefile)."""
    for i, footprint in ((0, 95), (1, 95)):
        layout = generate_house(episode_seed(100, i), f"house_{i:04d}", max_footprint=footprint)
        folder = REPO / "scenes" / "clean" / "minival" / f"house_{i:04d}"
        xml, assets = build_mjcf(layout)
        assert xml == (folder / "scene.xml").read_text()
        assert all((folder / name).read_bytes() == data for name, data in assets.items())
        committed = json.loads((folder / "layout.json").read_text())
        assert json.loads(json.dumps(layout.to_dict())) == committed
