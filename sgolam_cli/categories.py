"""The 8 goal categories of MultiON: names, ids, exact colours and the cylinders' size. Imports
nothing of the project, so every layer (world, sim, agents) can share this one definition."""

from __future__ import annotations

COLOURS = ("red", "green", "blue", "cyan", "magenta", "yellow", "black", "white")  # index = category id
CATEGORIES = tuple(f"cylinder_{c}" for c in COLOURS)
CATEGORY_IDS = {name: i for i, name in enumerate(CATEGORIES)}
CATEGORY_RGB = ((255, 0, 0), (0, 255, 0), (0, 0, 255), (0, 255, 255), (255, 0, 255), (255, 255, 0),
                (0, 0, 0), (255, 255, 255))
CYLINDER_RADIUS = 0.15  # [m] every goal is a cylinder of this radius...
CYLINDER_HEIGHT = 1.0  # [m] ...and height, standing on the floor
