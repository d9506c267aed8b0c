"""Furniture made of parts (the ``furniture_parts`` switch): legs, overhanging tops, seats and
backs, wall-hung cabinets, low objects, each part a box (or an octagonal prism) in its own z range.

Every generator gets the piece's frame (where it stands and which way it faces: its back, the
frame's -front side, is against the wall), the piece's drawn height and the rng, and returns its
parts, all inside the frame's rectangle, the body (whose material gives the piece its colour)
first. Two rules keep collisions and geodesics exact and simple:

- Legs and plinths stand under a top or body that reaches into the agent's band, so what blocks
  is the union of the band's parts, never a gap between legs that the agent could enter but not
  leave: a table blocks its top's rectangle (its top, at 0.75 m, is inside the 1.5 m body).
- Wall-hung parts start at 1.0-1.4 m (WALL_MOUNT: inside the body, above the 0.88 m camera, so
  they block) or at 1.62 m and more (pictures, a shelf's upper board: they don't). Nothing starts
  between 1.45 and 1.62 m, nor ends between 1 and 3 cm, so no part sits on the band's edges.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from sgolam_cli.world.layout import Part

WALL_MOUNT = (1.0, 1.4)  # [m] bottoms of wall cabinets and shelves: they block
ABOVE_BAND = (1.62, 1.8)  # [m] bottoms of pictures and upper boards: they don't

Box = tuple[float, float, float, float]  # u0, u1 (along the frame), v0, v1 (back to front) [m]


@dataclass(frozen=True)
class Frame:
    """A placed rectangle: centre, unit axis along its length, unit normal (its front)."""

    center: np.ndarray
    along: np.ndarray
    front: np.ndarray
    length: float
    depth: float

    def polygon(self) -> Polygon:
        a, f = self.along * self.length / 2, self.front * self.depth / 2
        c = self.center
        return Polygon([c - a - f, c + a - f, c + a + f, c - a + f])

    def outline(self) -> tuple[tuple[float, float], ...]:
        """The rectangle as a counter-clockwise polygon."""
        return self.rect((-self.length / 2, self.length / 2, -self.depth / 2, self.depth / 2))

    def rect(self, box: Box) -> tuple[tuple[float, float], ...]:
        u0, u1, v0, v1 = box
        return self._points([(u0, v0), (u1, v0), (u1, v1), (u0, v1)])

    def octagon(self, apothem: float) -> tuple[tuple[float, float], ...]:
        """A regular octagon at the centre, flat sides apothem from it (a pot, a cushion, foliage)."""
        r = apothem / math.cos(math.pi / 8)
        return self._points([(r * math.cos(a), r * math.sin(a))
                             for a in (math.pi / 8 + k * math.pi / 4 for k in range(8))])

    def _points(self, uv: list[tuple[float, float]]) -> tuple[tuple[float, float], ...]:
        xy = [self.center + self.along * u + self.front * v for u, v in uv]
        ring = orient(Polygon(xy), 1.0).exterior.coords[:-1]
        return tuple((float(x), float(y)) for x, y in ring)


def parts_of(kind: str, frame: Frame, height: float, rng: np.random.Generator) -> tuple[Part, ...]:
    """The parts of a piece of this kind in this frame, its body (of MAIN_MATERIAL[kind]) first."""
    generator, material = _GENERATORS[kind]
    return tuple(generator(_Builder(frame), height, rng, material))


class _Builder:
    """Collects the parts of one piece in its frame's coordinates."""

    def __init__(self, frame: Frame):
        self.frame = frame
        self.u, self.v = frame.length / 2, frame.depth / 2  # half sizes
        self.parts: list[Part] = []

    def add(self, name: str, box: Box, z_bottom: float, z_top: float, material: str) -> None:
        self.solid(name, self.frame.rect(box), z_bottom, z_top, material)

    def solid(self, name: str, footprint: tuple[tuple[float, float], ...], z_bottom: float,
              z_top: float, material: str) -> None:
        self.parts.append(Part(name, footprint, float(z_bottom), float(z_top), material))

    def legs(self, size: float, inset: float, z_top: float, material: str) -> None:
        """Four square legs, inset from the frame's corners."""
        for su in (-1, 1):
            for sv in (-1, 1):
                u, v = su * (self.u - inset), sv * (self.v - inset)
                self.add("leg", (min(u, u - su * size), max(u, u - su * size),
                                 min(v, v - sv * size), max(v, v - sv * size)), 0.0, z_top, material)

    def full(self) -> Box:
        return (-self.u, self.u, -self.v, self.v)


def _table(b: _Builder, h: float, rng: np.random.Generator, main: str,
           thickness: tuple[float, float] = (0.03, 0.05)) -> list[Part]:
    """A top on four thin legs, overhanging them (tables, desks, workbenches; footstools with a
    thick fabric top)."""
    top = rng.uniform(*thickness)
    leg = rng.uniform(0.035, 0.06)
    overhang = min(rng.uniform(0.03, 0.12), min(b.u, b.v) / 3)
    b.add("top", b.full(), h - top, h, main)
    b.legs(leg, overhang, h - top, "metal" if rng.random() < 0.3 else "wood")
    return b.parts


def _footstool(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    return _table(b, h, rng, main, thickness=(0.08, 0.14))


def _chair(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """Legs, a seat (sometimes cushioned) and a back on the side away from its table (a chair's
    frame faces away from the table it stands at)."""
    seat_top, seat = rng.uniform(0.44, 0.5), rng.uniform(0.03, 0.05)
    b.add("seat", b.full(), seat_top - seat, seat_top, main)
    b.legs(rng.uniform(0.03, 0.04), 0.02, seat_top - seat, main)
    if rng.random() < 0.5:
        b.add("cushion", (-b.u + 0.02, b.u - 0.02, -b.v + 0.02, b.v - 0.06), seat_top, seat_top + 0.03, "fabric")
    b.add("back", (-b.u, b.u, b.v - rng.uniform(0.03, 0.05), b.v), seat_top, h, main)
    return b.parts


def _sofa(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A base on short legs, a back against the wall and two arms (sofas, armchairs)."""
    seat, legs = rng.uniform(0.4, 0.46), rng.uniform(0.05, 0.12)
    back, arm = rng.uniform(0.15, 0.25), rng.uniform(0.1, 0.2)
    b.add("base", b.full(), legs, seat, main)
    b.add("back", (-b.u, b.u, -b.v, -b.v + back), seat, h, main)
    arm_top = min(h, seat + rng.uniform(0.15, 0.25))
    b.add("arm", (-b.u, -b.u + arm, -b.v + back, b.v), seat, arm_top, main)
    b.add("arm", (b.u - arm, b.u, -b.v + back, b.v), seat, arm_top, main)
    b.legs(0.05, 0.04, legs, "wood")
    return b.parts


def _bed(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A mattress on a frame on legs, a headboard against the wall."""
    legs, mattress = rng.uniform(0.08, 0.15), rng.uniform(0.18, 0.25)
    head = rng.uniform(0.05, 0.08)
    b.add("mattress", (-b.u + 0.03, b.u - 0.03, -b.v + head, b.v - 0.03), h - mattress, h, main)
    b.add("frame", b.full(), legs, h - mattress, "wood")
    b.add("headboard", (-b.u, b.u, -b.v, -b.v + head), legs, rng.uniform(0.9, 1.2), "wood")
    b.legs(0.06, 0.02, legs, "wood")
    return b.parts


def _open_shelf(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """Two sides and boards between them, open at the back and the front."""
    side, board = rng.uniform(0.018, 0.025), rng.uniform(0.018, 0.025)
    b.add("side", (-b.u, -b.u + side, -b.v, b.v), 0.0, h, main)
    b.add("side", (b.u - side, b.u, -b.v, b.v), 0.0, h, main)
    count = max(3, round(h / 0.35) + 1)
    for z in np.linspace(0.05, h - board, count):
        b.add("board", (-b.u + side, b.u - side, -b.v, b.v), z, z + board, main)
    return b.parts


def _case(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A closed body on short legs (nightstands, cabinets, wardrobes): the floor shows under it."""
    legs = rng.uniform(0.06, 0.15)
    b.add("body", b.full(), legs, h, main)
    b.legs(rng.uniform(0.03, 0.05), 0.03, legs, main)
    return b.parts


def _tv_stand(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A low case with a flat screen standing on it, near its back."""
    _case(b, h, rng, main)
    width = min(2 * b.u - 0.1, rng.uniform(0.8, 1.45))
    b.add("screen", (-width / 2, width / 2, -b.v + 0.04, -b.v + 0.09), h, h + 0.56 * width + 0.04, "screen")
    return b.parts


def _counter(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A base under an overhanging worktop and, mostly, a wall cabinet above (inside the
    footprint: it blocks nothing more, but hangs in the band above the camera)."""
    _worktop(b, h, rng, main, front=0.03)
    if rng.random() < 0.6:
        bottom = rng.uniform(1.35, WALL_MOUNT[1])
        b.add("wall_cabinet", (-b.u, b.u, -b.v, -b.v + rng.uniform(0.3, 0.35)), bottom,
              bottom + rng.uniform(0.6, 0.75), main)
    return b.parts


def _vanity(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    return _worktop(b, h, rng, main, front=0.03)


def _island(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A worktop overhanging one long side by a seat's knee room."""
    return _worktop(b, h, rng, main, front=rng.uniform(0.25, 0.3))


def _worktop(b: _Builder, h: float, rng: np.random.Generator, main: str, front: float) -> list[Part]:
    top = rng.uniform(0.03, 0.05)
    b.add("base", (-b.u, b.u, -b.v, b.v - front), 0.0, h - top, main)
    b.add("worktop", b.full(), h - top, h, "ceramic")
    return b.parts


def _solid(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """One block (fridges, washers, bathtubs, toys, rugs)."""
    b.add("body", b.full(), 0.0, h, main)
    return b.parts


def _toilet(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    tank = rng.uniform(0.18, 0.22)
    b.add("bowl", (-b.u + 0.04, b.u - 0.04, -b.v + tank, b.v), 0.0, h, main)
    b.add("tank", (-b.u, b.u, -b.v, -b.v + tank), 0.0, h + rng.uniform(0.3, 0.35), main)
    return b.parts


def _floor_cushion(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    if rng.random() < 0.5:
        b.solid("cushion", b.frame.octagon(min(b.u, b.v)), 0.0, h, main)
    else:
        b.add("cushion", b.full(), 0.0, h, main)
    return b.parts


def _plant(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """Foliage overhanging its pot (an octagon: what blocks is round-ish, not the frame)."""
    size = min(b.u, b.v)
    pot, pot_top = size * rng.uniform(0.45, 0.65), rng.uniform(0.25, 0.45)
    b.solid("foliage", b.frame.octagon(size), pot_top - 0.03, h, main)
    b.add("pot", (-pot, pot, -pot, pot), 0.0, pot_top, "ceramic")
    return b.parts


def _piano(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """An upright piano: the body against the wall, the keys on a keybed on two front legs."""
    body, keys_top = rng.uniform(0.3, 0.36), rng.uniform(0.72, 0.76)
    keybed = keys_top - rng.uniform(0.1, 0.14)
    b.add("body", (-b.u, b.u, -b.v, -b.v + body), 0.0, h, main)
    b.add("keybed", (-b.u, b.u, -b.v + body, b.v), keybed, keys_top, main)
    for u in (-b.u, b.u - 0.06):
        b.add("leg", (u, u + 0.06, b.v - 0.06, b.v), 0.0, keybed, main)
    return b.parts


def _wall_cabinet(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A cabinet hung on the wall at 1.0-1.4 m, the floor free below it."""
    bottom = rng.uniform(*WALL_MOUNT)
    b.add("body", b.full(), bottom, bottom + h, main)
    return b.parts


def _wall_shelf(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A board at 1.0-1.4 m and, half the time, a second one above the band."""
    board, bottom = rng.uniform(0.02, 0.03), rng.uniform(*WALL_MOUNT)
    b.add("board", b.full(), bottom, bottom + board, main)
    if rng.random() < 0.5:
        upper = rng.uniform(*ABOVE_BAND)
        b.add("board", b.full(), upper, upper + board, main)
    return b.parts


def _picture(b: _Builder, h: float, rng: np.random.Generator, main: str) -> list[Part]:
    """A canvas in a frame on the wall, above the band."""
    bottom, border = rng.uniform(*ABOVE_BAND), rng.uniform(0.02, 0.06)
    b.add("canvas", (-b.u + border, b.u - border, b.v - 0.006, b.v), bottom + border, bottom + h - border, main)
    b.add("frame", (-b.u, b.u, -b.v, b.v - 0.006), bottom, bottom + h, "wood" if rng.random() < 0.6 else "metal")
    return b.parts


_Generator = Callable[[_Builder, float, np.random.Generator, str], list[Part]]
_GENERATORS: dict[str, tuple[_Generator, str]] = {  # kind: (generator, the body's material)
    "bed": (_bed, "fabric"), "wardrobe": (_case, "wood"), "nightstand": (_case, "wood"),
    "desk": (_table, "wood"), "shelf": (_open_shelf, "wood"), "sofa": (_sofa, "fabric"),
    "tv_stand": (_tv_stand, "wood"), "cabinet": (_case, "wood"), "counter": (_counter, "wood"),
    "fridge": (_solid, "metal"), "vanity": (_vanity, "wood"), "bathtub": (_solid, "ceramic"),
    "toilet": (_toilet, "ceramic"), "washer": (_solid, "metal"), "workbench": (_table, "wood"),
    "armchair": (_sofa, "fabric"), "coffee_table": (_table, "wood"), "island": (_island, "wood"),
    "dining_table": (_table, "wood"), "table": (_table, "wood"), "chair": (_chair, "wood"),
    "footstool": (_footstool, "fabric"), "floor_cushion": (_floor_cushion, "fabric"),
    "toy": (_solid, "plastic"), "rug": (_solid, "carpet"), "plant": (_plant, "leaf"),
    "piano": (_piano, "wood"), "wall_cabinet": (_wall_cabinet, "wood"),
    "wall_shelf": (_wall_shelf, "wood"), "picture": (_picture, "canvas"),
}
KINDS = tuple(_GENERATORS)
MAIN_MATERIAL = {kind: material for kind, (_, material) in _GENERATORS.items()}
