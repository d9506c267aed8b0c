"""Highlights that stay under full scale on ordinary surfaces (``photo_surfaces``).

Matterport3D's meshes are photographs that Habitat draws unlit: a white wall there is its
photograph's value, and exact white (1, 1, 1) only appears where a photograph was blown out
(windows, lamps). Our scenes are lit, and lit white paint would clip to exactly the white goal's
colour. So every ordinary material gets a camera-like shoulder instead: its colour is scaled so that
the brightest pixel it can give lands on a curve that never reaches full scale. Light sources
(materials of emission 1: lamps, windows) stay clipped, and the goals are calibrated apart.

The bound. MuJoCo lights as OpenGL's fixed pipeline does, per vertex, with no global ambient
(tests/world/test_highlights.py measures it):

    colour = rgba * (emission + sum over lights of att * spot * (ambient + diffuse * max(0, n . l)))

clamped to 1 per channel at each vertex, interpolated over the face, then multiplied by the texel.
A directional light (the headlight, the daylight) has att = spot = 1; the headlight shines along
the camera's view, which is level here, so on a face of normal n its n . l <= sqrt(1 - n_z^2).
A spot light has att = 1 / (a0 + a1 d + a2 d^2), spot <= 1 and n . l <= 1, and lights nothing
behind the plane through it across its direction (its cutoff is under 90 degrees). Every vertex of
a face lies on the face, so over a face of normal n and points P the light is at most

    S = emission + sum_directional (ambient + diffuse * max(0, n . l)) + A_head + D_head sqrt(1 - n_z^2)
        + sum_spot [some point of P in front of it] (ambient + diffuse) / (a0 + a1 d + a2 d^2),

d the distance from the spot to P's bounding box. A material's pixels are then at most
peak = t * max over channels of rgba * S, over the faces of its geoms that a camera at the agent's
height can face (a level face above the camera shows it only its underside, one below only its
top), t the brightest texel of its texture.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterator

import numpy as np

FULL_SCALE = 254 / 255  # an ordinary surface's brightest pixel rounds to at most 254 of 255
KNEE = 0.8  # where the shoulder begins: a material whose peak is below it keeps its colour exactly
_LEVEL = 0.999  # |n_z| above this: a level face (floor, ceiling, table top)


def shoulder(peak: float) -> float:
    """A camera's highlight roll-off: the identity up to KNEE, then a tanh curve of slope 1 at the
    knee that approaches FULL_SCALE and never reaches it."""
    if peak <= KNEE:
        return peak
    room = FULL_SCALE - KNEE
    return KNEE + room * math.tanh((peak - KNEE) / room)


def material_peaks(root: ET.Element, assets: dict[str, bytes], texture_peaks: dict[str, float],
                   camera_z: float, exclude: frozenset[str]) -> dict[str, float]:
    """The brightest pixel each ordinary material of the scene can give (the module's bound), by
    material name. Left out: ``exclude``, light sources (emission >= 1) and unused materials.

    Args:
        root: the scene's MJCF tree, complete (lights, materials, every geom of the world body).
        assets: the scene's files by name (the OBJ files of its meshes).
        texture_peaks: each texture's brightest texel in [0, 1]; a texture not named counts as 1.
        camera_z: the height of the agent's camera [m].
    """
    lights = _Lights(root)
    materials = {m.get("name"): m for m in root.iter("material")}
    peaks: dict[str, float] = {}
    for geom in root.find("worldbody").findall("geom"):  # the goals' and agent's geoms sit in bodies
        name = geom.get("material")
        material = materials.get(name)
        if material is None or name in exclude or float(material.get("emission", "0")) >= 1.0:
            continue
        light = max((lights.bound(n, pts, float(material.get("emission", "0")))
                     for n, pts in _faces(geom, root, assets) if _faceable(n, pts, camera_z)),
                    key=lambda s: float(s.max()), default=None)
        if light is None:
            continue
        rgb = np.array([float(v) for v in material.get("rgba", "1 1 1 1").split()[:3]])
        texel = texture_peaks.get(material.get("texture", ""), 1.0)
        peaks[name] = max(peaks.get(name, 0.0), texel * float((rgb * light).max()))
    return peaks


class _Lights:
    """The scene's lights, read from the MJCF tree, and the bound S on one face."""

    def __init__(self, root: ET.Element):
        head = root.find("visual/headlight")
        self.head_ambient = _rgb(head, "ambient", 0.1) if head is not None else np.full(3, 0.1)
        self.head_diffuse = _rgb(head, "diffuse", 0.4) if head is not None else np.full(3, 0.4)
        self.directional: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (towards light, ambient, diffuse)
        # (pos, dir, att, ambient + diffuse, whether its cone lies in front of it)
        self.spots: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, bool]] = []
        for light in root.iter("light"):
            direction = _vec3(light.get("dir", "0 0 -1"))
            direction /= np.linalg.norm(direction)
            ambient, diffuse = _rgb(light, "ambient", 0.0), _rgb(light, "diffuse", 0.7)
            if light.get("type") == "directional" or light.get("directional") == "true":
                self.directional.append((-direction, ambient, diffuse))
            else:
                att = _vec3(light.get("attenuation", "1 0 0"))
                narrow = float(light.get("cutoff", "45")) < 90.0
                self.spots.append((_vec3(light.get("pos", "0 0 0")), direction, att, ambient + diffuse, narrow))

    def bound(self, normal: np.ndarray, points: np.ndarray, emission: float) -> np.ndarray:
        """S per channel on a face of this normal through these points (the module's formula)."""
        s = emission + self.head_ambient + self.head_diffuse * math.sqrt(max(0.0, 1.0 - normal[2] ** 2))
        for towards, ambient, diffuse in self.directional:
            s = s + ambient + diffuse * max(0.0, float(normal @ towards))
        low, high = points.min(axis=0), points.max(axis=0)
        for pos, direction, (a0, a1, a2), light, narrow in self.spots:
            if narrow and float(((points - pos) @ direction).max()) <= 0.0:  # all of it behind the spot
                continue
            d = float(np.linalg.norm(np.clip(pos, low, high) - pos))
            s = s + light / (a0 + a1 * d + a2 * d * d)
        return s


def _faceable(normal: np.ndarray, points: np.ndarray, camera_z: float) -> bool:
    """Whether a camera at camera_z can be in front of the face: a level face facing up shows only
    to a camera above it, one facing down only to a camera below it."""
    if normal[2] > _LEVEL:
        return camera_z > float(points[:, 2].min())
    if normal[2] < -_LEVEL:
        return camera_z < float(points[:, 2].max())
    return True


def _faces(geom: ET.Element, root: ET.Element, assets: dict[str, bytes]) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """(unit outward normal, corner points) of each face of a box or mesh geom, in the world."""
    pos = _vec3(geom.get("pos", "0 0 0"))
    if geom.get("type") == "box":
        axes = _frame(geom)  # columns: the box's axes in the world
        half = _vec3(geom.get("size"))
        for k in range(3):
            i, j = (k + 1) % 3, (k + 2) % 3
            for side in (1.0, -1.0):
                centre = pos + side * half[k] * axes[:, k]
                corners = np.array([centre + a * half[i] * axes[:, i] + b * half[j] * axes[:, j]
                                    for a in (1, -1) for b in (1, -1)])
                yield side * axes[:, k], corners
        return
    if geom.get("type") == "mesh":
        mesh = root.find(f"asset/mesh[@name='{geom.get('mesh')}']")
        vertices, faces = _obj(assets[mesh.get("file")])
        tri = vertices[faces] + pos
        normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        lengths = np.linalg.norm(normals, axis=1)
        for n, length, corners in zip(normals, lengths, tri):
            if length > 1e-12:
                yield n / length, corners
        return
    raise ValueError(f"geom {geom.get('name')!r}: no highlight bound for type {geom.get('type')!r}")


def _frame(geom: ET.Element) -> np.ndarray:
    """A geom's rotation (columns: its axes in the world) from its xyaxes or quat (w, x, y, z)."""
    if geom.get("xyaxes"):
        v = np.array([float(x) for x in geom.get("xyaxes").split()])
        x, y = v[:3] / np.linalg.norm(v[:3]), v[3:] / np.linalg.norm(v[3:])
        return np.column_stack([x, y, np.cross(x, y)])
    w, x, y, z = (float(c) for c in geom.get("quat", "1 0 0 0").split())
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _obj(data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and triangles (0-based) of an OBJ file of ``v`` and ``f a/b c/d e/f`` lines."""
    vertices, faces = [], []
    for line in data.decode().splitlines():
        kind, _, rest = line.partition(" ")
        if kind == "v":
            vertices.append([float(x) for x in rest.split()])
        elif kind == "f":
            faces.append([int(x.split("/")[0]) - 1 for x in rest.split()])
    return np.array(vertices), np.array(faces, dtype=np.int64)


def _vec3(text: str) -> np.ndarray:
    return np.array([float(x) for x in text.split()], dtype=float)


def _rgb(element: ET.Element, attribute: str, default: float) -> np.ndarray:
    """A light's colour attribute; MuJoCo's default where it is not set."""
    text = element.get(attribute)
    return np.full(3, default) if text is None else _vec3(text)[:3]
