"""Small hand-made layouts whose geometry can be checked on paper (importable by any test)."""

from __future__ import annotations

from sgolam_cli.world.layout import Door, Furniture, Layout, Room, Wall, rectangle


def wide_two_rooms() -> Layout:
    """Two 5 x 4 m rooms side by side, a wall at x = 5 with a 1 m door centred at y = 2, a table."""
    return Layout(
        id="two_rooms",
        boundary=rectangle(0, 0, 10, 4),
        rooms=(Room("bedroom", rectangle(0, 0, 5, 4)), Room("kitchen", rectangle(5, 0, 10, 4))),
        walls=(Wall((5, 0), (5, 4), 0.1, (Door(2.0, 1.0),)),),
        furniture=(Furniture("table", rectangle(7, 1, 8, 3), 0.75, (0.55, 0.4, 0.3)),),
    )
