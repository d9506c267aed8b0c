"""What the surfaces of a realistic house are made of, room by room: floor, wall paint, ceiling
paint, how bright the room's photograph came out and whether its lamp is on. Every choice is
drawn from a generator seeded by the layout (:func:`layout_rng`), so one layout always looks the
same.

Rates (``confounders``; docs/realistic-style.md):

- Wall paint, per room: white 32 %, grey 29 %, beige 21 %, blue 10 %, green 5 %, other 3 % (the
  most popular interior wall colours among US homeowners, GITNUX report "Most popular interior
  paint colors", 2024).
- Ceilings: white in 90 % of rooms, else the room's wall paint (flat white is the usual ceiling
  finish; we found no survey, so this rate is our assumption).
- Floors by room type: tiles in kitchens, bathrooms, laundries, garages and on balconies;
  carpet in 40 % of bedrooms; wood elsewhere, with 20 % tiles in the other rooms (assumed).

Without ``confounders`` the paints are the clean style's greys; without ``photo_surfaces`` there
is no per-room brightness (exposure 1) and no lamp.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon

from sgolam_cli.world.layout import Layout

# name: (rate, RGB of the paint)
WALL_PAINTS = {
    "white": (0.32, (0.94, 0.93, 0.90)),
    "grey": (0.29, (0.70, 0.70, 0.68)),
    "beige": (0.21, (0.85, 0.78, 0.65)),
    "blue": (0.10, (0.60, 0.70, 0.82)),
    "green": (0.05, (0.66, 0.76, 0.58)),
    "other": (0.03, (0.88, 0.62, 0.45)),  # terracotta
}
WHITE_CEILING_RATE = 0.9
CEILING_WHITE = (0.95, 0.95, 0.94)
TILED_ROOMS = frozenset({"kitchen", "bathroom", "laundry", "garage", "balcony"})
BEDROOM_CARPET_RATE = 0.4
OTHER_TILE_RATE = 0.2
FLOOR_TINTS = {"wood": (0.55, 1.25), "tiles": (0.8, 1.0), "carpet": (0.45, 1.0)}  # brightness range
EXPOSURE = (0.75, 1.1)  # how bright a room's photograph came out (its baked light)
LAMPS_MAX = 5  # MuJoCo draws 8 lights; the headlight and the two daylight lights take 3
LAMP_ON_RATE = 0.7


@dataclass(frozen=True)
class RoomLook:
    """One room's surfaces: floor kind ("wood", "tiles" or "carpet") and RGB in [0, 1] of the floor
    tint, wall paint and ceiling paint; exposure multiplies its baked light; lamp is the
    brightness of its ceiling lamp's light (0 when off)."""

    floor: str
    floor_rgb: tuple[float, float, float]
    wall_rgb: tuple[float, float, float]
    ceiling_rgb: tuple[float, float, float]
    exposure: float
    lamp: float


def layout_rng(layout: Layout, purpose: str) -> np.random.Generator:
    """A generator seeded by the layout's content and a purpose (one stream per kind of choice).
    The style is left out: an ablation that turns one switch off keeps every other choice."""
    content = {k: v for k, v in layout.to_dict().items() if k != "style"}
    text = json.dumps(content, sort_keys=True)
    digest = hashlib.sha256(f"{purpose}\n{text}".encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))


def room_looks(layout: Layout, clean_wall: tuple[float, float, float],
               clean_ceiling: tuple[float, float, float]) -> list[RoomLook]:
    """The look of every room of the layout, in its order.

    Args:
        clean_wall, clean_ceiling: the paints to use when ``confounders`` is off.
    """
    style = layout.style
    rng = layout_rng(layout, "rooms")
    names = list(WALL_PAINTS)
    rates = np.array([WALL_PAINTS[n][0] for n in names])
    lit_rooms = _rooms_with_lamps(layout, rng)  # drawn whatever the switches: ablations keep the rest
    looks = []
    for i, room in enumerate(layout.rooms):
        paint = WALL_PAINTS[names[rng.choice(len(names), p=rates / rates.sum())]][1]
        ceiling = CEILING_WHITE if rng.random() < WHITE_CEILING_RATE else paint
        floor = _floor_kind(room.type, rng)
        low, high = FLOOR_TINTS[floor]
        tint = float(rng.uniform(low, high))
        exposure = float(rng.uniform(*EXPOSURE))
        lamp = float(rng.uniform(0.25, 0.45)) if i in lit_rooms else 0.0
        if not style.on("confounders"):
            paint, ceiling, tint = clean_wall, clean_ceiling, 1.0
        if not style.on("photo_surfaces"):
            exposure, lamp = 1.0, 0.0
        looks.append(RoomLook(floor, (tint, tint, tint), paint, ceiling, exposure, lamp))
    return looks


def _floor_kind(room_type: str, rng: np.random.Generator) -> str:
    if room_type in TILED_ROOMS:
        return "tiles"
    if room_type == "bedroom":
        return "carpet" if rng.random() < BEDROOM_CARPET_RATE else "wood"
    return "tiles" if rng.random() < OTHER_TILE_RATE else "wood"


def _rooms_with_lamps(layout: Layout, rng: np.random.Generator) -> set[int]:
    """Rooms whose lamp is on: each with LAMP_ON_RATE, at most LAMPS_MAX (the largest first)."""
    on = [i for i in range(len(layout.rooms)) if rng.random() < LAMP_ON_RATE]
    on.sort(key=lambda i: -Polygon(layout.rooms[i].polygon).area)
    return set(on[:LAMPS_MAX])
