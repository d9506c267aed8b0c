"""Layout -> MJCF: the MuJoCo scene that the renderer draws and that geo_check reads.

Conventions (the contract with ``sgolam_cli.sim`` and ``/work/shared/tools/geo_check.py``):

- World frame: metres, z up, floor at z = 0. Every static geom (floor, ceiling, outer wall shell,
  interior wall pieces, door lintels, furniture) is a plain collidable geom in group 0, so an
  independent reader of the compiled model sees exactly the layout's obstacles. The floor and
  ceiling lie outside the agent's 0..1.5 m band; lintels span LINTEL_BOTTOM (2.0 m) to the wall top.
- Rectangles (wall pieces, lintels, rectangular furniture) are boxes. The outer shell and
  non-rectangular furniture are extruded polygons (prisms) written as small OBJ files beside
  scene.xml, with texture coordinates and unshared side vertices (flat shading).
- Textures are 2D and scaled in metres (texuniform): meshes carry texture coordinates, and a box
  gets its 2D texture projected along its local z axis, so wall boxes are oriented with local x
  along the wall, y up and z across it and their faces carry the texture undistorted. (Cube
  textures would shrink-wrap from each object's centre instead.) In llvmpipe texturing costs
  about 1.2 to 1.7 ms per 256 x 256 frame, of about 3.5 ms in all.
- Eight mocap bodies ``cylinder_<colour>`` (category ids 0..7 in ``GOAL_COLORS`` order), each
  with one cylinder geom (radius 0.15 m, height 1 m, group 1) whose base is at the body origin.
  They are parked at ``PARK_Z`` below the floor until an episode moves them via ``data.mocap_pos``.
- A mocap body ``agent`` (no geom) carries the camera ``agent_camera`` at MultiON's height above
  its origin (``sgolam_cli.embodiment``), looking level along the body's +x axis.
- Clean style: goal materials are emissive and exact; every other material is lit and textured
  with colours kept inside [SURFACE_MIN, SURFACE_MAX] so that no shaded pixel comes near a goal
  colour.

The realistic style (``layout.style``, world/style.py; docs/realistic-style.md) changes what its
switches own, and nothing else, so a clean layout's scene.xml stays byte for byte as it was:

- ``lit_goals``: goals are shaded by the scene's lights (headlight, two directional lights, room
  lamps) plus a view-independent GOAL_EMISSION, clamped at 1, with the albedos LIT_GOAL_ALBEDO
  that reproduce the goal pixels Habitat drew (HABITAT_GOAL_MEANS): red, magenta and white
  saturate where lit, green and blue are dark, and black stays black. So it
  was in Habitat: MultiON's ``Env.reset`` inserted the goals with ``add_object``, whose default
  ``light_setup_key`` DEFAULT_LIGHTING_KEY named ``gfx::getDefaultLights()`` of habitat-sim's
  src/esp/gfx/LightSetup.cpp in 2020-21 (v0.1.x): two directional lights in the world frame,
  towards (1, 1, 0) of colour 0.75 and towards (-0.5, 0, 1) of colour 0.4 (y up), shaded per
  pixel by Magnum's Phong shader with the object's own colours, while the Matterport3D mesh
  itself was drawn flat (its photographs carry their light). The SGoLAM entry's prototypes
  (red (1, 0, 0.0017), yellow (1, 0.931, 0): saturated) and its 0.1 / 0.5 thresholds are what
  that gave; benchmarks/goal_pixels.py measures ours.
- ``photo_surfaces``: PNG textures (world.textures) with light baked in, per-room exposure and
  baked emission (BAKED_LIGHT), per-piece wall brightness, ceiling lamps (emissive fixtures, and
  up to LAMPS_MAX spot lights), screens and contact shadows (world.fixtures); and highlights that
  roll off under full scale on ordinary surfaces (world.mjcf.highlights), lamps and windows
  staying clipped.
- ``confounders``: per-room wall and ceiling paints at the rates of real homes
  (world.materials), and layout colours as given instead of kept inside the safe range.
- ``depth_holes``: windows cut into the outer wall above a sill (the wall's full footprint stays
  in the agent's band), each with a transparent pane that MuJoCo draws without depth, so the
  renderer reads 0 there (DEPTH_HOLES_FLAG; the far plane moves beyond the house).
- Fixtures (panes, lamps, screens, shadows) are visual only: group VISUAL_GROUP, no collisions,
  skipped by geo_check; the renderer draws that group.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point, Polygon, box
from shapely.geometry.polygon import orient

from sgolam_cli.categories import CATEGORIES, CATEGORY_RGB, COLOURS, CYLINDER_HEIGHT, CYLINDER_RADIUS
from sgolam_cli.embodiment import MULTION_CAMERA
from sgolam_cli.world.mjcf import fixtures, highlights
from sgolam_cli.world.mjcf import textures
from sgolam_cli.world.houses.furniture_parts import MAIN_MATERIAL
from sgolam_cli.world.layout import Layout, polygonal_part
from sgolam_cli.world.mjcf.materials import layout_rng, room_looks

GOAL_COLORS: dict[str, tuple[int, int, int]] = dict(zip(COLOURS, CATEGORY_RGB))
CYLINDER_NAMES = CATEGORIES  # index = category id
PARK_Z = -50.0  # [m] where cylinders wait, far below the floor
AGENT_BODY = "agent"
AGENT_CAMERA = "agent_camera"
LINTEL_BOTTOM = 2.0  # [m] door openings are free below this
ZNEAR, ZFAR = 0.02, 20.0  # [m]
SLAB = 0.1  # [m] thickness of floor and ceiling boxes
# Lit surfaces use colour components in this range, and the lights below keep the illumination
# within about [0.55, 1.0]: over 300 random views of a house with pure red, black and white
# furniture, the darkest pixel's brightest channel was 31 and the brightest pixel's darkest
# channel 189, so every lit pixel stays at least 31/255 from every goal colour (goal colours
# are made of 0s and 255s only).
SURFACE_MIN, SURFACE_MAX = 0.25, 0.8
MESH_DECIMALS = 4  # OBJ coordinates rounded to 0.1 mm

_WALL_RGB = (0.74, 0.70, 0.62)
_WALL_MARK = (0.60, 0.56, 0.49)
_FLOOR_RGB1, _FLOOR_RGB2 = (0.52, 0.40, 0.29), (0.44, 0.33, 0.24)
_CEILING_RGB, _CEILING_MARK = (0.72, 0.72, 0.69), (0.64, 0.64, 0.61)
_TEX_REPEAT = {"wall": 0.5, "floor": 1.0, "ceiling": 0.5, "furniture": 1.0}  # tiles per metre
_HEADLIGHT_AMBIENT, _HEADLIGHT_DIFFUSE = (0.45,) * 3, (0.3,) * 3
_LIGHT_AMBIENT, _LIGHT_DIFFUSE = (0.05,) * 3, (0.15,) * 3
_SOLID = {"group": "0"}
VISUAL_GROUP = 3  # fixtures that are only seen: no collisions, and geo_check skips them
_VISUAL = {"contype": "0", "conaffinity": "0", "group": str(VISUAL_GROUP)}
DEPTH_HOLES_FLAG = "depth_holes"  # a custom numeric: the renderer reports background as depth 0

# The realistic style (docs/realistic-style.md).
GOAL_EMISSION = 0.15  # lit goals: the part of their light that does not depend on the view
# lit_goals: the goal pixels Habitat drew, as the SGoLAM entry measured them (its prototypes,
# agents/dstar_sgolam_walker.py fill_features, and its mean of cyan pixels; spec/benchmark.md):
# green and blue far darker than their primaries, cyan with some red.
HABITAT_GOAL_MEANS: dict[str, tuple[float, float, float]] = {
    "red": (1.0, 0.0, 0.0017), "green": (0.0, 0.1897, 0.0), "blue": (0.0018, 0.0037, 0.5288),
    "cyan": (0.169, 0.872, 0.869), "magenta": (0.969, 0.0001, 1.0), "yellow": (1.0, 0.931, 0.0),
    "black": (0.0, 0.0, 0.0), "white": (1.0, 1.0, 1.0),
}
# The lit goals' albedos that give those means under our lights (GOAL_EMISSION, the headlight,
# the daylight and the lamps): `python benchmarks/goal_pixels.py --calibrate scenes/train` on
# the train houses of `make train-data`.
LIT_GOAL_ALBEDO: dict[str, tuple[float, float, float]] = {  # 100 views of each of 4 train houses
    "red": (1.0, 0.0, 0.0018), "green": (0.0, 0.1766, 0.0), "blue": (0.0018, 0.0022, 0.4918),
    "cyan": (0.1572, 0.8125, 0.8091), "magenta": (0.9693, 0.0016, 1.0), "yellow": (1.0, 0.8882, 0.0),
    "black": (0.0, 0.0, 0.0), "white": (1.0, 1.0, 1.0),
}
# lit_goals: habitat-sim's default light setup (getDefaultLights, v0.1.x: towards (1, 1, 0) of
# 0.75 and towards (-0.5, 0, 1) of 0.4, y up), in our z-up frame as MuJoCo light directions (from
# the light), at HABITAT_LIGHT_SCALE of its strength: our headlight lights every side as well.
HABITAT_LIGHT_SCALE = 0.5
_HABITAT_LIGHTS = [((-1.0, 0.0, -1.0), (0.75 * HABITAT_LIGHT_SCALE,) * 3),
                   ((0.5, 1.0, 0.0), (0.4 * HABITAT_LIGHT_SCALE,) * 3)]
BAKED_LIGHT = 0.25  # photo_surfaces: light baked into a surface (times the room's exposure)
_WALL_JITTER = (0.88, 1.05)  # each wall piece's brightness, as photographed apart
_WINDOW_RGBA = (0.93, 0.96, 1.0, 0.99)  # alpha < 0.995: MuJoCo draws it last, writing no depth
_PANE_HALF_THICKNESS = 0.005  # [m]
_PHOTO_FIXTURES = (  # material, RGBA, emission
    ("mat_lamp", (1.0, 0.97, 0.9, 1.0), 1.0),
    ("mat_screen", (0.025, 0.025, 0.03, 1.0), 0.0),
    ("mat_shadow", (0.05, 0.04, 0.03, 0.55), 0.0),  # transparent: darkens the floor it lies on
)
_LAMP_HALF_SIDE, _LAMP_HALF_HEIGHT = 0.2, 0.025  # [m] a square flush ceiling lamp
_LAMP_CUTOFF = 80.0  # [deg] of its spot light
_LAMP_ATTENUATION = (1.0, 0.0, 0.15)  # 1 / (1 + 0.15 d^2): half as bright 2.6 m away
LAMP_RGB = (1.0, 0.95, 0.85)  # warm white
_SCREEN_HALF_DEPTH = 0.015  # [m]
_SHADOW_Z = (0.001, 0.002)  # [m]
_FLOOR_TEXTURES = {"wood": ("tex_wood", textures.PLANK_PERIOD_M), "tiles": ("tex_tiles", textures.TILE_PERIOD_M),
                   "carpet": ("tex_fabric", textures.FABRIC_PERIOD_M)}
_FURNITURE_TEXTURES = {"wood": "wood", "fabric": "fabric", "carpet": "fabric"}  # part material: texture


def safe_surface_color(rgb: tuple[float, float, float]) -> tuple[float, float, float]:
    """Maps a layout colour in [0, 1] into [SURFACE_MIN, SURFACE_MAX], keeping its hue."""
    lo, hi = SURFACE_MIN, SURFACE_MAX
    return tuple(lo + (hi - lo) * min(max(float(c), 0.0), 1.0) for c in rgb)


def build_mjcf(layout: Layout, image_size: tuple[int, int] = (256, 256)) -> tuple[str, dict[str, bytes]]:
    """Returns the MJCF text of a layout's scene and its mesh assets {file name: bytes}.

    Args:
        layout: the house.
        image_size: (width, height) of the agent's images [px]; sizes the offscreen buffer and
            sets the camera's vertical field of view for a 79 degree horizontal one.
    """
    return _SceneBuilder(layout, image_size).build()


def write_scene(layout: Layout, scene_dir: str | Path, image_size: tuple[int, int] = (256, 256)) -> Path:
    """Writes ``scene_dir/scene.xml`` and its mesh and texture files; returns the scene.xml path.

    Mesh and texture files of an earlier write that the new scene does not use are removed.
    """
    scene_dir = Path(scene_dir)
    scene_dir.mkdir(parents=True, exist_ok=True)
    xml, assets = build_mjcf(layout, image_size)
    for old in [*scene_dir.glob("mesh_*.obj"), *scene_dir.glob("tex_*.png")]:
        if old.name not in assets:
            old.unlink()
    for name, data in assets.items():
        (scene_dir / name).write_bytes(data)
    path = scene_dir / "scene.xml"
    path.write_text(xml)
    return path


def _num(x: float) -> str:
    x = float(x)
    return "0" if abs(x) < 1e-12 else f"{x:.9g}"


def _vec(*xs: float) -> str:
    return " ".join(_num(x) for x in xs)


def _yaw_quat(yaw: float) -> str:
    return _vec(math.cos(yaw / 2), 0, 0, math.sin(yaw / 2))


def _as_rectangle(poly: Polygon) -> tuple[tuple[float, float], float, float, float] | None:
    """(centre, length, width, yaw) if the polygon is a rectangle (any orientation), else None."""
    pts = np.asarray(poly.simplify(0).exterior.coords[:-1], float)
    if len(pts) != 4:
        return None
    e = np.roll(pts, -1, axis=0) - pts
    lengths = np.linalg.norm(e, axis=1)
    if lengths.min() < 1e-9:
        return None
    u = e / lengths[:, None]
    corner_cos = np.abs(np.einsum("ij,ij->i", u, np.roll(u, -1, axis=0)))
    if corner_cos.max() > 1e-7:
        return None
    return (tuple(pts.mean(axis=0)), float(lengths[0]), float(lengths[1]),
            math.atan2(e[0, 1], e[0, 0]))


def _obj_bytes(vertices: np.ndarray, texcoords: np.ndarray, faces: np.ndarray) -> bytes:
    """A compact Wavefront OBJ: rounded vertices, one texture coordinate per vertex, triangles."""
    lines = [f"v {_vec(*np.round(v, MESH_DECIMALS))}" for v in vertices]
    lines += [f"vt {_vec(*np.round(t, MESH_DECIMALS))}" for t in texcoords]
    lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in faces + 1]
    return ("\n".join(lines) + "\n").encode()


def _prism(poly: Polygon, z0: float, z1: float, tex_scale: float,
           sides: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A polygon (holes allowed) extruded from z0 to z1: (vertices, texcoords, faces).

    The caps are triangulated with trimesh (earcut); every side quad has its own four vertices,
    so normals stay flat. Texture coordinates are metres times tex_scale: (x, y) on the caps,
    (distance along the ring, z) on the sides. sides=False leaves the sides out (a film on the
    floor, whose sides no one sees).
    """
    import trimesh  # 0.8 s to import: here, so that renderers and eval workers never pay for it

    poly = orient(poly, 1.0)  # exterior counter-clockwise, holes clockwise: outward side normals
    cap_v, cap_f = trimesh.creation.triangulate_polygon(poly)
    n = len(cap_v)
    verts = [np.column_stack([cap_v, np.full(n, z0)]), np.column_stack([cap_v, np.full(n, z1)])]
    uvs = [cap_v, cap_v]
    faces = [cap_f[:, ::-1], cap_f + n]  # bottom faces down, top faces up
    count = 2 * n
    for ring in [poly.exterior, *poly.interiors] if sides else []:
        pts = np.asarray(ring.coords, float)  # closed: last == first
        a, b = pts[:-1], pts[1:]
        s0 = np.concatenate([[0.0], np.cumsum(np.linalg.norm(b - a, axis=1))[:-1]])
        s1 = s0 + np.linalg.norm(b - a, axis=1)
        m = len(a)
        quad = np.stack([np.column_stack([a, np.full(m, z0)]), np.column_stack([b, np.full(m, z0)]),
                         np.column_stack([b, np.full(m, z1)]), np.column_stack([a, np.full(m, z1)])],
                        axis=1).reshape(-1, 3)
        quv = np.stack([np.column_stack([s0, np.full(m, z0)]), np.column_stack([s1, np.full(m, z0)]),
                        np.column_stack([s1, np.full(m, z1)]), np.column_stack([s0, np.full(m, z1)])],
                       axis=1).reshape(-1, 2)
        base = count + 4 * np.arange(m)[:, None]
        faces.append(np.concatenate([base + [0, 1, 2], base + [0, 2, 3]]))
        verts.append(quad)
        uvs.append(quv)
        count += 4 * m
    return (np.concatenate(verts), np.concatenate(uvs) * tex_scale,
            np.concatenate(faces).astype(np.int64))


class _SceneBuilder:
    """Builds the MJCF tree of one layout."""

    def __init__(self, layout: Layout, image_size: tuple[int, int]):
        width, height = (int(v) for v in image_size)
        if width < 1 or height < 1:
            raise ValueError(f"image_size must be positive (width, height), got {image_size!r}")
        self.layout, self.width, self.height = layout, width, height
        self.style = layout.style
        # Rooms get their own floors, walls and ceilings when a switch gives them their own look.
        self.looks = (room_looks(layout, _WALL_RGB, _CEILING_RGB)
                      if self.style.on("photo_surfaces") or self.style.on("confounders") else None)
        self.windows = fixtures.windows(layout) if self.style.on("depth_holes") else []
        self.wall_rng = layout_rng(layout, "walls")
        self.periods: dict[str, float] = {}  # material: metres per texture tile, for meshes
        self.texture_peaks: dict[str, float] = {}  # texture: its brightest texel, for world.mjcf.highlights
        self.assets: dict[str, bytes] = {}
        self.root = ET.Element("mujoco", model=f"sgolam_{layout.id}")
        self.asset = None
        self.world = None

    def build(self) -> tuple[str, dict[str, bytes]]:
        lay = self.layout
        x0, y0, x1, y1 = lay.bounds()
        extent = max(1.0, 0.5 * math.hypot(x1 - x0, y1 - y0))
        root = self.root
        ET.SubElement(root, "compiler", angle="radian", autolimits="true")
        option = ET.SubElement(root, "option", timestep="0.01")
        ET.SubElement(option, "flag", contact="disable", gravity="disable", constraint="disable",
                      equality="disable", actuation="disable")
        ET.SubElement(root, "statistic", extent=_num(extent),
                      center=_vec((x0 + x1) / 2, (y0 + y1) / 2, lay.wall_height / 2))
        visual = ET.SubElement(root, "visual")
        ET.SubElement(visual, "global", offwidth=str(self.width), offheight=str(self.height))
        # Realistic scenes light every vertex with up to 8 lights: a box face is drawn as one
        # quad (not 4 x 4) and a cylinder in 4 stacks (not 16), a third of the frame's cost.
        # Under directional light a flat face looks the same.
        ET.SubElement(visual, "quality", offsamples="0", shadowsize="0",
                      **(dict(numquads="1", numstacks="4") if self.style.switches else {}))
        # With depth holes the far plane lies beyond the house: only a hole shows background.
        far = max(ZFAR, 2 * extent) if self.style.on("depth_holes") else ZFAR
        ET.SubElement(visual, "map", znear=_num(ZNEAR / extent), zfar=_num(far / extent))
        ET.SubElement(visual, "headlight", ambient=_vec(*_HEADLIGHT_AMBIENT),
                      diffuse=_vec(*_HEADLIGHT_DIFFUSE), specular="0 0 0", active="1")
        if self.style.on("depth_holes"):
            custom = ET.SubElement(root, "custom")
            ET.SubElement(custom, "numeric", name=DEPTH_HOLES_FLAG, data="1")
        self.asset = ET.SubElement(root, "asset")
        self.world = ET.SubElement(root, "worldbody")
        self._materials()
        self._lights(extent)
        self._floor_and_ceiling((x0, y0, x1, y1))
        self._outer_shell()
        self._interior_walls()
        self._furniture()
        self._fixtures()
        self._cylinders()
        self._agent()
        if self.style.on("photo_surfaces"):
            self._roll_off_highlights()
        ET.indent(root, space=" ")
        return ET.tostring(root, encoding="unicode") + "\n", self.assets

    # --- assets ---

    def _materials(self) -> None:
        a, lit = self.asset, dict(specular="0", shininess="0", reflectance="0")
        builtins = {  # name: (builtin, rgb1, rgb2 or mark colour, repeats per metre)
            "wall": ("flat", _WALL_RGB, _WALL_MARK, _TEX_REPEAT["wall"]),
            "floor": ("checker", _FLOOR_RGB1, _FLOOR_RGB2, _TEX_REPEAT["floor"]),
            "ceiling": ("flat", _CEILING_RGB, _CEILING_MARK, _TEX_REPEAT["ceiling"]),
            # Furniture: a light grey pattern that each piece's material colour multiplies.
            "furniture": ("flat", (1.0, 1.0, 1.0), (0.86, 0.86, 0.86), _TEX_REPEAT["furniture"]),
        }
        for name, (builtin, rgb1, rgb2, repeat) in builtins.items():
            colours = (dict(rgb1=_vec(*rgb1), rgb2=_vec(*rgb2)) if builtin == "checker" else
                       dict(rgb1=_vec(*rgb1), mark="random", random="0.04", markrgb=_vec(*rgb2)))
            ET.SubElement(a, "texture", name=f"tex_{name}", type="2d", builtin=builtin,
                          width="64", height="64", **colours)
            self.texture_peaks[f"tex_{name}"] = max(*rgb1, *rgb2)
            if name != "furniture":
                ET.SubElement(a, "material", name=f"mat_{name}", texture=f"tex_{name}",
                              texuniform="true", texrepeat=_vec(repeat, repeat), **lit)
        lit_goals = self.style.on("lit_goals")
        for colour, rgb in GOAL_COLORS.items():
            albedo = LIT_GOAL_ALBEDO[colour] if lit_goals else tuple(c / 255 for c in rgb)
            ET.SubElement(a, "material", name=f"mat_goal_{colour}", rgba=_vec(*albedo, 1),
                          emission=_num(GOAL_EMISSION if lit_goals else 1.0), **lit)
        if self.style.on("photo_surfaces"):
            self._photo_textures()
            for name, rgba, emission in _PHOTO_FIXTURES:
                ET.SubElement(a, "material", name=name, rgba=_vec(*rgba), emission=_num(emission), **lit)
        if self.windows:
            ET.SubElement(a, "material", name="mat_window", rgba=_vec(*_WINDOW_RGBA), emission="1", **lit)
        if self.looks is not None:
            self._room_materials()

    def _photo_textures(self) -> None:
        """The PNG textures of photo_surfaces (world.textures), and the furniture's textures by
        what a part is made of (``tex_furniture_<material>``, which ``_furniture`` looks up)."""
        rng = layout_rng(self.layout, "textures")
        images = {"plaster": textures.wall_plaster(rng, self.layout.wall_height), "wood": textures.wood_planks(rng),
                  "tiles": textures.floor_tiles(rng), "fabric": textures.woven_fabric(rng)}
        for kind, image in images.items():
            self.assets[f"tex_{kind}.png"] = textures.png_bytes(image)
            self.texture_peaks[f"tex_{kind}"] = float(image.max()) / 255
            ET.SubElement(self.asset, "texture", name=f"tex_{kind}", type="2d", file=f"tex_{kind}.png")
        for made_of, kind in _FURNITURE_TEXTURES.items():
            ET.SubElement(self.asset, "texture", name=f"tex_furniture_{made_of}", type="2d", file=f"tex_{kind}.png")
            self.texture_peaks[f"tex_furniture_{made_of}"] = self.texture_peaks[f"tex_{kind}"]

    def _room_materials(self) -> None:
        """Per room: a floor, a ceiling and its wall paint (``mat_floor_<i>``, ``mat_ceiling_<i>``),
        and ``mat_shell`` for the outer walls and lintels in the paint of the largest room."""
        photo = self.style.on("photo_surfaces")
        # What no room covers keeps the house's floor and ceiling (a mesh, so it needs periods).
        self.periods.update(mat_floor=2 / _TEX_REPEAT["floor"], mat_ceiling=2 / _TEX_REPEAT["ceiling"])
        for i, look in enumerate(self.looks):
            texture, period = _FLOOR_TEXTURES[look.floor] if photo else ("tex_floor", 2 / _TEX_REPEAT["floor"])
            self._surface_material(f"mat_floor_{i}", texture, period, look.floor_rgb, look.exposure)
            self._surface_material(f"mat_ceiling_{i}", "tex_furniture", 2 / _TEX_REPEAT["ceiling"],
                                   look.ceiling_rgb, look.exposure)
        areas = [Polygon(room.polygon).area for room in self.layout.rooms]
        house = self.looks[int(np.argmax(areas))] if areas else None  # the largest room's
        self._wall_material("mat_shell", house.wall_rgb if house else _WALL_RGB, house.exposure if house else 1.0)

    def _surface_material(self, name: str, texture: str, period: float, rgb: tuple[float, float, float],
                          exposure: float) -> None:
        """A lit, textured material for boxes; with photo_surfaces it glows with the room's baked
        light. period: metres per texture tile (a box's texrepeat r tiles every 2 / r metres)."""
        emission = BAKED_LIGHT * exposure if self.style.on("photo_surfaces") else 0.0
        self.periods[name] = period
        ET.SubElement(self.asset, "material", name=name, texture=texture, texuniform="true",
                      texrepeat=_vec(2 / period, 2 / period), rgba=_vec(*(min(c, 1.0) for c in rgb), 1),
                      emission=_num(emission), specular="0", shininess="0", reflectance="0")

    def _wall_material(self, name: str, rgb: tuple[float, float, float], exposure: float) -> None:
        """Wall paint: with photo_surfaces on the plaster texture, one tile per wall height (its
        light profile spans the wall, floor to ceiling); else on the furniture's grey pattern."""
        if self.style.on("photo_surfaces"):
            self._surface_material(name, "tex_plaster", self.layout.wall_height, rgb, exposure)
        else:
            self._surface_material(name, "tex_furniture", 2 / _TEX_REPEAT["wall"], rgb, exposure)

    def _lights(self, extent: float) -> None:
        daylight = (_HABITAT_LIGHTS if self.style.on("lit_goals")
                    else [((0.5, 0.3, -1.0), _LIGHT_DIFFUSE), ((-0.4, -0.6, -1.0), _LIGHT_DIFFUSE)])
        for i, (direction, diffuse) in enumerate(daylight):
            ET.SubElement(self.world, "light", name=f"light_{i}", type="directional",
                          castshadow="false", pos=_vec(0, 0, self.layout.wall_height + extent),
                          dir=_vec(*direction), ambient=_vec(*_LIGHT_AMBIENT),
                          diffuse=_vec(*diffuse), specular="0 0 0")
        if not self.style.on("photo_surfaces"):
            return
        h = self.layout.wall_height
        for i, (look, (x, y)) in enumerate(zip(self.looks, fixtures.lamp_positions(self.layout))):
            if look.lamp > 0:  # a spot light straight down from the lamp; it fades with distance
                ET.SubElement(self.world, "light", name=f"lamp_{i}", type="spot", castshadow="false",
                              pos=_vec(x, y, h - 2 * _LAMP_HALF_HEIGHT), dir="0 0 -1", cutoff=_num(_LAMP_CUTOFF),
                              attenuation=_vec(*_LAMP_ATTENUATION), ambient="0 0 0",
                              diffuse=_vec(*(look.lamp * c for c in LAMP_RGB)), specular="0 0 0")

    def _roll_off_highlights(self) -> None:
        """Scale each ordinary material's colour so that its brightest possible pixel sits on the
        camera-like shoulder of world.mjcf.highlights, under full scale; lamps, windows and the goals
        (calibrated apart) keep theirs."""
        goals = frozenset(f"mat_goal_{colour}" for colour in GOAL_COLORS)
        peaks = highlights.material_peaks(self.root, self.assets, self.texture_peaks, MULTION_CAMERA.height_m, goals)
        for name, peak in peaks.items():
            if peak > highlights.KNEE:
                material = self.asset.find(f"material[@name='{name}']")
                *rgb, alpha = (float(v) for v in material.get("rgba", "1 1 1 1").split())
                scale = highlights.shoulder(peak) / peak
                material.set("rgba", _vec(*(c * scale for c in rgb), alpha))

    # --- static geometry ---

    def _static_box(self, name: str, centre: tuple[float, float, float],
                    half: tuple[float, float, float], yaw: float, material: str,
                    upright_texture: bool = False, visual: bool = False) -> None:
        """A box of half sizes (along the yaw direction, across it, up).

        upright_texture: orient the box's local z across it (x along, y up) so that a 2D texture
        lands undistorted on its two big vertical faces (walls), not on its top.
        visual: a fixture that is only seen (VISUAL_GROUP, no collisions), never an obstacle.
        """
        if upright_texture:
            hx, hy, hz = half
            c, s = math.cos(yaw), math.sin(yaw)
            frame = dict(xyaxes=_vec(c, s, 0, 0, 0, 1), size=_vec(hx, hz, hy))
        else:
            frame = dict(quat=_yaw_quat(yaw), size=_vec(*half))
        ET.SubElement(self.world, "geom", name=name, type="box", pos=_vec(*centre), **frame,
                      material=material, **(_VISUAL if visual else _SOLID))

    def _static_prism(self, name: str, polys: list[Polygon], height: float, material: str,
                      tex_repeat: float) -> None:
        self._mesh_geom(name, [_prism(p, 0.0, height, tex_repeat) for p in polys if p.area > 1e-9], material)

    def _mesh_geom(self, name: str, parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]], material: str,
                   visual: bool = False) -> None:
        """One mesh geom (and its OBJ file) of several (vertices, texcoords, faces) parts."""
        offsets = np.cumsum([0] + [len(v) for v, _, _ in parts[:-1]])
        vertices = np.concatenate([v for v, _, _ in parts])
        texcoords = np.concatenate([t for _, t, _ in parts])
        faces = np.concatenate([f + o for (_, _, f), o in zip(parts, offsets)])
        file = f"mesh_{name}.obj"
        self.assets[file] = _obj_bytes(vertices, texcoords, faces)
        ET.SubElement(self.asset, "mesh", name=f"mesh_{name}", file=file, inertia="shell")
        ET.SubElement(self.world, "geom", name=name, type="mesh", mesh=f"mesh_{name}",
                      material=material, **(_VISUAL if visual else _SOLID))

    def _floor_and_ceiling(self, bounds: tuple[float, float, float, float]) -> None:
        x0, y0, x1, y1 = bounds
        cx, cy, hx, hy = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2
        h = self.layout.wall_height
        if self.looks is None:
            self._static_box("floor", (cx, cy, -SLAB / 2), (hx, hy, SLAB / 2), 0.0, "mat_floor")
            self._static_box("ceiling", (cx, cy, h + SLAB / 2), (hx, hy, SLAB / 2), 0.0, "mat_ceiling")
            return
        # Each room its own floor and ceiling slab; what no room covers keeps the house's.
        pieces = self._room_pieces()
        rest = polygonal_part(box(x0, y0, x1, y1).difference(shapely.union_all([p for _, p in pieces])))
        for slab, bottom in (("floor", -SLAB), ("ceiling", h)):
            self._slab(slab, list(rest.geoms), bottom, f"mat_{slab}")
            for i, piece in pieces:
                self._slab(f"{slab}_{i}", list(piece.geoms), bottom, f"mat_{slab}_{i}")

    def _room_pieces(self) -> list[tuple[int, MultiPolygon]]:
        """Each room's share of the floor, not overlapping an earlier room's (rooms may overlap)."""
        taken, pieces = Polygon(), []
        for i, room in enumerate(self.layout.rooms):
            piece = polygonal_part(Polygon(room.polygon).intersection(self.layout.floor()).difference(taken))
            if piece.area > 1e-6:
                pieces.append((i, piece))
                taken = taken.union(piece)
        return pieces

    def _slab(self, name: str, polys: list[Polygon], bottom: float, material: str) -> None:
        """A floor or ceiling slab (SLAB thick) over polygons: a box if it is one rectangle."""
        rect = _as_rectangle(polys[0]) if len(polys) == 1 and not polys[0].interiors else None
        if rect is not None:
            (cx, cy), length, width, yaw = rect
            self._static_box(name, (cx, cy, bottom + SLAB / 2), (length / 2, width / 2, SLAB / 2), yaw, material)
        else:
            self._mesh_geom(name, [_prism(p, bottom, bottom + SLAB, 1.0) for p in polys if p.area > 1e-9],
                            self._mesh_material(material))

    def _mesh_material(self, material: str) -> str:
        """The variant of a surface material for meshes, whose texture coordinates are metres:
        MuJoCo multiplies a mesh's texture coordinates by texrepeat (and, with texuniform, by a
        factor that depends on the mesh's size), so the variant has texuniform off and texrepeat
        1/period."""
        name, period = f"{material}_mesh", self.periods[material]
        if self.asset.find(f"material[@name='{name}']") is None:
            attrs = dict(self.asset.find(f"material[@name='{material}']").attrib)
            attrs.update(name=name, texuniform="false", texrepeat=_vec(1 / period, 1 / period))
            ET.SubElement(self.asset, "material", **attrs)
        return name

    def _outer_shell(self) -> None:
        shell = self.layout.outer_shell()
        parts = list(shell.geoms) if isinstance(shell, MultiPolygon) else [shell]
        h = self.layout.wall_height
        if self.looks is None and not self.windows:
            self._static_prism("outer_shell", parts, h, "mat_wall", _TEX_REPEAT["wall"])
            return
        material, scale = ((self._mesh_material("mat_shell"), 1.0) if self.looks is not None
                           else ("mat_wall", _TEX_REPEAT["wall"]))
        if not self.windows:
            self._static_prism("outer_shell", parts, h, material, scale)
            return
        # Windows: the full shell up to the sill (so the agent's band sees the whole wall), the
        # shell less the openings up to their top, the full shell above.
        cut = polygonal_part(shell.difference(shapely.union_all(fixtures.window_cuts(self.layout, self.windows))))
        prisms = ([_prism(p, 0.0, fixtures.WINDOW_SILL, scale) for p in parts]
                  + [_prism(p, fixtures.WINDOW_SILL, fixtures.WINDOW_TOP, scale) for p in cut.geoms]
                  + [_prism(p, fixtures.WINDOW_TOP, h, scale) for p in parts])
        self._mesh_geom("outer_shell", prisms, material)

    def _interior_walls(self) -> None:
        h = self.layout.wall_height
        for i, wall in enumerate(self.layout.walls):
            yaw = math.atan2(wall.end[1] - wall.start[1], wall.end[0] - wall.start[0])
            half_t = wall.thickness / 2
            for j, (a, b) in enumerate(wall.solid_pieces()):
                centre = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, h / 2)
                material = self._wall_piece_material(f"mat_wall_{i}_{j}", a, b, half_t)
                self._static_box(f"wall_{i}_{j}", centre, (math.dist(a, b) / 2, half_t, h / 2),
                                 yaw, material, upright_texture=True)
            if h <= LINTEL_BOTTOM + 1e-6:
                continue
            for j, (a, b) in enumerate(wall.door_gaps()):
                centre = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (LINTEL_BOTTOM + h) / 2)
                half = (math.dist(a, b) / 2, half_t, (h - LINTEL_BOTTOM) / 2)
                self._static_box(f"lintel_{i}_{j}", centre, half, yaw,
                                 "mat_wall" if self.looks is None else "mat_shell", upright_texture=True)

    def _wall_piece_material(self, name: str, a: tuple[float, float], b: tuple[float, float],
                             half_thickness: float) -> str:
        """The clean wall, or the paint of the room on the piece's left (else right) side, each
        piece a little lighter or darker with photo_surfaces (each surface photographed apart)."""
        if self.looks is None:
            return "mat_wall"
        jitter = float(self.wall_rng.uniform(*_WALL_JITTER))  # drawn for every piece: switches keep the rest
        (ax, ay), (bx, by) = a, b
        length = math.dist(a, b)
        nx, ny = -(by - ay) / length, (bx - ax) / length
        mid, reach = ((ax + bx) / 2, (ay + by) / 2), half_thickness + 0.05
        room = next((i for side in (1, -1) for i, r in enumerate(self.layout.rooms)
                     if Polygon(r.polygon).contains(Point(mid[0] + side * reach * nx, mid[1] + side * reach * ny))),
                    None)
        if room is None:
            return "mat_shell"
        look = self.looks[room]
        factor = jitter if self.style.on("photo_surfaces") else 1.0
        self._wall_material(name, tuple(c * factor for c in look.wall_rgb), look.exposure)
        return name

    def _furniture(self) -> None:
        """One geom per part (a piece without parts: its footprint from the floor to its height),
        each part of a material and colour not seen before in its piece getting its own material."""
        for i, item in enumerate(self.layout.furniture):
            name = f"furniture_{i}"
            if not item.parts:
                self._furniture_material(f"mat_{name}", item.color, MAIN_MATERIAL.get(item.type, ""))
                self._furniture_solid(name, item.footprint, 0.0, item.height, f"mat_{name}")
                continue
            materials: dict[tuple[str, tuple[float, float, float]], str] = {}
            for j, part in enumerate(item.parts):
                key = (part.material, part.color or item.color)
                if key not in materials:
                    materials[key] = f"mat_{name}_{j}" if materials else f"mat_{name}"
                    self._furniture_material(materials[key], key[1], part.material)
                self._furniture_solid(f"{name}_{j}", part.footprint, part.z_bottom, part.z_top, materials[key])

    def _furniture_material(self, name: str, rgb: tuple[float, float, float], made_of: str) -> None:
        """A furniture material: the texture of what it is made of where there is one
        (``tex_furniture_<material>``), else the furniture texture; its colour kept away from the
        goal colours unless the style wants confounders."""
        texture = f"tex_furniture_{made_of}"
        if self.asset.find(f"texture[@name='{texture}']") is None:
            texture = "tex_furniture"
        repeat = _TEX_REPEAT["furniture"]
        rgb = rgb if self.layout.style.on("confounders") else safe_surface_color(rgb)
        ET.SubElement(self.asset, "material", name=name, texture=texture, texuniform="true",
                      texrepeat=_vec(repeat, repeat), rgba=_vec(*rgb, 1), specular="0",
                      shininess="0", reflectance="0")

    def _furniture_solid(self, name: str, footprint: tuple[tuple[float, float], ...], z_bottom: float,
                         z_top: float, material: str) -> None:
        """A footprint extruded from z_bottom to z_top: a box if it is a rectangle, else a prism
        (its mesh made from 0 up and raised by the geom's position)."""
        poly = Polygon(footprint)
        rect = _as_rectangle(poly)
        if rect is not None:
            (cx, cy), length, width, yaw = rect
            self._static_box(name, (cx, cy, (z_bottom + z_top) / 2),
                             (length / 2, width / 2, (z_top - z_bottom) / 2), yaw, material)
            return
        self._static_prism(name, [poly], z_top - z_bottom, material, _TEX_REPEAT["furniture"])
        if z_bottom:
            self.world.find(f"geom[@name='{name}']").set("pos", _vec(0, 0, z_bottom))

    def _fixtures(self) -> None:
        """Window panes (depth_holes); ceiling lamps, screens and contact shadows (photo_surfaces).
        All visual-only: none of them is an obstacle."""
        for k, w in enumerate(self.windows):
            (ax, ay), (bx, by), (nx, ny) = w.start, w.end, w.outward
            out = self.layout.wall_thickness - _PANE_HALF_THICKNESS  # flush with the outer face: all of
            # the opening (sill, reveals) lies in front of the pane, only the outside behind it
            centre = ((ax + bx) / 2 + nx * out, (ay + by) / 2 + ny * out,
                      (fixtures.WINDOW_SILL + fixtures.WINDOW_TOP) / 2)
            half = (math.dist(w.start, w.end) / 2, _PANE_HALF_THICKNESS,
                    (fixtures.WINDOW_TOP - fixtures.WINDOW_SILL) / 2)
            self._static_box(f"window_{k}", centre, half, math.atan2(by - ay, bx - ax), "mat_window", visual=True)
        if not self.style.on("photo_surfaces"):
            return
        h = self.layout.wall_height
        for i, (x, y) in enumerate(fixtures.lamp_positions(self.layout)):
            self._static_box(f"lamp_{i}", (x, y, h - _LAMP_HALF_HEIGHT), (_LAMP_HALF_SIDE, _LAMP_HALF_SIDE,
                             _LAMP_HALF_HEIGHT), 0.0, "mat_lamp", visual=True)
        for k, screen in enumerate(fixtures.screens(self.layout, self.windows)):
            (x, y), (nx, ny), width = screen.centre, screen.normal, screen.width
            self._static_box(f"screen_{k}", (x + nx * _SCREEN_HALF_DEPTH, y + ny * _SCREEN_HALF_DEPTH,
                                             fixtures.SCREEN_CENTRE_Z),
                             (width / 2, _SCREEN_HALF_DEPTH, width * 9 / 32), math.atan2(nx, -ny),
                             "mat_screen", visual=True)
        shadows = fixtures.contact_shadows(self.layout)
        if shadows:  # a film just above the floor; transparent, so the floor's depth stays
            self._mesh_geom("contact_shadows", [_prism(p, *_SHADOW_Z, 1.0, sides=False) for p in shadows], "mat_shadow",
                            visual=True)

    # --- movable bodies ---

    def _cylinders(self) -> None:
        for k, (colour, name) in enumerate(zip(GOAL_COLORS, CYLINDER_NAMES)):
            body = ET.SubElement(self.world, "body", name=name, mocap="true",
                                 pos=_vec(k, 0, PARK_Z))
            ET.SubElement(body, "geom", name=name, type="cylinder",
                          size=_vec(CYLINDER_RADIUS, CYLINDER_HEIGHT / 2),
                          pos=_vec(0, 0, CYLINDER_HEIGHT / 2), material=f"mat_goal_{colour}",
                          group="1")

    def _agent(self) -> None:
        body = ET.SubElement(self.world, "body", name=AGENT_BODY, mocap="true", pos="0 0 0")
        # Camera axes: image right = body -y, image up = body +z, so it looks along body +x.
        camera = replace(MULTION_CAMERA, width=self.width, height=self.height)
        ET.SubElement(body, "camera", name=AGENT_CAMERA, pos=_vec(0, 0, camera.height_m),
                      xyaxes="0 -1 0 0 0 1", fovy=_num(camera.fovy_deg()))
