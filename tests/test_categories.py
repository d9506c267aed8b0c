"""MultiON's ids of the goal colours (its ``multiobjectgoal``): red 0, green 1, blue 2, yellow 3,
white 4, pink 5 (our magenta), black 6, cyan 7, and back to ours exactly."""

from __future__ import annotations

import pytest

from sgolam_cli.categories import COLOURS, CATEGORY_RGB, MULTION_CATEGORIES, category_id, multion_id

MULTION_NUMBERS = {"red": 0, "green": 1, "blue": 2, "yellow": 3, "white": 4, "magenta": 5, "black": 6, "cyan": 7}


@pytest.mark.parametrize("colour", COLOURS)
def test_each_colour_has_multions_id_and_comes_back(colour):
    ours = COLOURS.index(colour)
    assert multion_id(ours) == MULTION_NUMBERS[colour]
    assert category_id(MULTION_NUMBERS[colour]) == ours
    assert MULTION_CATEGORIES[multion_id(ours)] == ("cylinder_pink" if colour == "magenta" else f"cylinder_{colour}")


def test_our_order_is_unchanged():
    """Our ids drive the generators' draws: the table must not reorder them."""
    assert COLOURS == ("red", "green", "blue", "cyan", "magenta", "yellow", "black", "white")
    assert CATEGORY_RGB[COLOURS.index("cyan")] == (0, 255, 255)
