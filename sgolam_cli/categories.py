"""The 8 goal categories of MultiON: names, ids, exact colours and the cylinders' size, and
MultiON's own numbering of them. Imports nothing of the project, so every layer (world, sim,
agents) can share this one definition."""

from __future__ import annotations

COLOURS = ("red", "green", "blue", "cyan", "magenta", "yellow", "black", "white")  # index = category id
CATEGORIES = tuple(f"cylinder_{c}" for c in COLOURS)
CATEGORY_IDS = {name: i for i, name in enumerate(CATEGORIES)}
CATEGORY_RGB = ((255, 0, 0), (0, 255, 0), (0, 0, 255), (0, 255, 255), (255, 0, 255), (255, 255, 0),
                (0, 0, 0), (255, 255, 255))
CYLINDER_RADIUS = 0.15  # [m] every goal is a cylinder of this radius...
CYLINDER_HEIGHT = 1.0  # [m] ...and height, standing on the floor

# MultiON's names and ids of the same eight: its goal sensor (saimwani/multiON,
# habitat/tasks/nav/multi_nav_task.py, MultiGoalSensor, uuid "multiobjectgoal", GOAL_SPEC
# TASK_CATEGORY_ID) reports the current goal's category_to_task_category_id, the table at the top
# of MultiON's episode files (saimwani/multion-challenge, data/3_ON_minival/val/val.json.gz). The
# order is MultiON's, not ours: ours drives the generators' draws and stays as it is.
MULTION_CATEGORIES = ("cylinder_red", "cylinder_green", "cylinder_blue", "cylinder_yellow", "cylinder_white",
                      "cylinder_pink", "cylinder_black", "cylinder_cyan")  # index = MultiON id
MULTION_CATEGORY_IDS = {name: i for i, name in enumerate(MULTION_CATEGORIES)}
TO_MULTION = {name: name for name in CATEGORIES} | {"cylinder_magenta": "cylinder_pink"}  # our name -> MultiON's
FROM_MULTION = {multion: ours for ours, multion in TO_MULTION.items()}
TO_MULTION_ID = tuple(MULTION_CATEGORY_IDS[TO_MULTION[name]] for name in CATEGORIES)  # index = our id
FROM_MULTION_ID = tuple(CATEGORY_IDS[FROM_MULTION[name]] for name in MULTION_CATEGORIES)  # index = MultiON id


def multion_id(category_id: int) -> int:
    """MultiON's id (``multiobjectgoal``) of our category id."""
    return TO_MULTION_ID[category_id]


def category_id(multion_id: int) -> int:
    """Our category id (the index of COLOURS) of MultiON's id."""
    return FROM_MULTION_ID[multion_id]
