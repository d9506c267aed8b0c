"""Highlights on ordinary surfaces stay under full scale (world.mjcf.highlights): MuJoCo lights as
the bound says, the shoulder never reaches 1, and a lit realistic house shows exact white only on
its lamps and windows while its goals keep their calibrated colours."""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest
import shapely

from sgolam_cli.embodiment import MULTION_CAMERA
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.world.mjcf import highlights
from sgolam_cli.world.mjcf.builder import LIT_GOAL_ALBEDO, build_mjcf
from tests.world.test_realistic_mjcf import house_with_rooms, styled

SPOT = ('<light type="spot" pos="1 0 0" dir="1 0 0" attenuation="1 0 0.15" cutoff="80" ambient="0.05 0.05 0.05" '
        'diffuse="0.4 0.4 0.4" specular="0 0 0" castshadow="false"/>')
CAMERA = dataclasses.replace(MULTION_CAMERA, width=64, height=64)
FLAT_SPOT = SPOT.replace('cutoff="80"', 'cutoff="80" exponent="0"')  # as bright across its cone
DAYLIGHT = ('<light type="directional" dir="1 0 0" ambient="0.1 0.1 0.1" diffuse="0.3 0.3 0.3" specular="0 0 0" '
            'castshadow="false"/>')


def wall_scene(emission: float, head: tuple[float, float], lights: str, half_side: float) -> str:
    """A grey wall 2.9 m ahead of a level camera, facing it; per-vertex lighting (one quad a face)."""
    return f"""<mujoco><visual><global offwidth="32" offheight="32"/><quality numquads="1"/>
<headlight ambient="{head[0]} {head[0]} {head[0]}" diffuse="{head[1]} {head[1]} {head[1]}" specular="0 0 0"/>
</visual><asset><material name="m" rgba="0.5 0.5 0.5 1" emission="{emission}" specular="0" shininess="0"/>
</asset><worldbody>{lights}<geom name="wall" type="box" size="0.1 {half_side} {half_side}" pos="3 0 0" material="m"/>
<camera name="c" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="20"/></worldbody></mujoco>"""


def centre_pixel(xml: str) -> int:
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    with mujoco.Renderer(model, 32, 32) as renderer:
        renderer.update_scene(data, "c")
        return int(renderer.render()[16, 16, 0])


@pytest.mark.parametrize("emission, head, lights", [
    (0.0, (0.45, 0.3), ""),  # the headlight head-on: ambient + diffuse
    (0.2, (0.0, 0.0), ""),  # emission alone: no global ambient
    (0.0, (0.0, 0.0), DAYLIGHT),  # a directional light head-on
    (0.0, (0.0, 0.0), FLAT_SPOT),  # a spot light 1.9 m away, on its axis
    (0.25, (0.45, 0.3), DAYLIGHT + FLAT_SPOT),  # all of them add up
])
def test_mujoco_lights_a_face_as_the_bound_says(emission, head, lights):
    """A small face seen head-on reaches the bound (to one 8-bit level), so the bound is MuJoCo's
    sum and not a loose guess."""
    xml = wall_scene(emission, head, lights, 0.2)
    root = ET.fromstring(xml)
    front = next((n, p) for n, p in highlights._faces(root.find("worldbody/geom"), root, {}) if n[0] < -0.99)
    bound = highlights._Lights(root).bound(*front, emission)
    assert abs(centre_pixel(xml) - 255 * 0.5 * float(bound[0])) <= 1


def test_mujoco_lights_per_vertex():
    """A wide wall, whose corners lie far off the spot's axis (its default exponent makes them
    dark), gets nothing of it at its centre: light is computed at the vertices, so a bound over
    the face's points holds."""
    assert centre_pixel(wall_scene(0.0, (0.0, 0.0), SPOT, 3.0)) == 0


def test_shoulder_is_the_identity_below_the_knee_and_never_reaches_full_scale():
    peaks = np.linspace(0.0, 10.0, 2001)
    out = np.array([highlights.shoulder(p) for p in peaks])
    below = peaks <= highlights.KNEE
    assert np.array_equal(out[below], peaks[below])
    assert np.all(np.diff(out) >= 0) and out.max() <= highlights.FULL_SCALE
    assert round(255 * highlights.shoulder(1e6)) <= 254


def exact_white_sources(layout) -> dict[str, int]:
    """Exactly white pixels over many views of the layout, by the material of the geom they show."""
    xml, assets = build_mjcf(layout, (64, 64))
    model = mujoco.MjModel.from_xml_string(xml, assets)
    free = layout.free_floor().buffer(-0.15)
    shapely.prepare(free)
    rng = np.random.default_rng(0)
    x0, y0, x1, y1 = free.bounds
    counts: dict[str, int] = {}
    with SceneRenderer(model, CAMERA) as renderer:
        views = 0
        while views < 40:
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            if not shapely.contains_xy(free, x, y):
                continue
            yaw = views * 2 * math.pi / 40
            rgb, _ = renderer.render((x, y), yaw)
            seg = renderer.render_segmentation((x, y), yaw)
            for geom in seg[(rgb == 255).all(axis=2)]:
                material = model.material(model.geom_matid[geom]).name if geom >= 0 else "background"
                counts[material] = counts.get(material, 0) + 1
            views += 1
    return counts


def test_only_lamps_and_windows_render_exactly_white():
    """The realistic test house has white paint, white ceilings and lamps on: before the shoulder
    its lit walls and ceilings clipped to (1, 1, 1), the white goal's colour."""
    counts = exact_white_sources(styled(house_with_rooms()))
    assert set(counts) <= {"mat_lamp", "mat_window"}, counts


def test_goals_keep_their_calibrated_albedos():
    xml, _ = build_mjcf(styled(house_with_rooms()))
    root = ET.fromstring(xml)
    for colour, albedo in LIT_GOAL_ALBEDO.items():
        rgba = [float(v) for v in root.find(f"asset/material[@name='mat_goal_{colour}']").get("rgba").split()]
        assert rgba[:3] == pytest.approx(albedo)
