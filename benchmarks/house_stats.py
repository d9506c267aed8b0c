"""House statistics of a scenes folder beside Matterport3D's published per-floor figures, as a
Markdown table (world/nav/house_stats.py defines each statistic, world/houses/matterport_scale.py the figures).

usage: python benchmarks/house_stats.py [FOLDER=scenes/val]
"""

from __future__ import annotations

import sys
from pathlib import Path

from sgolam_cli.world.nav.house_stats import house_stats, summarize
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.houses.matterport_scale import NAVIGABLE_PER_FLOOR, NAVIGABLE_PER_ROOM, ROOMS_PER_FLOOR

# What each statistic is called in the table, and Matterport3D's figure for one floor.
ROWS = {
    "navigable_area": ("navigable area [m^2]", f"{NAVIGABLE_PER_FLOOR:.0f}"),
    "rooms": ("rooms", f"{ROOMS_PER_FLOOR:.1f}"),
    "navigable_per_room": ("navigable area per room [m^2]", f"{NAVIGABLE_PER_ROOM:.1f}"),
    "clutter": ("scene clutter (HM3D)", "not retrieved"),
    "navigation_complexity": ("navigation complexity (HM3D)", "not retrieved"),
    "mean_geodesic_ratio": ("mean geodesic / Euclidean (pairs >= 1 m)", "-"),
}


def stats_table(folder: Path) -> str:
    """The Markdown table of every scene (a subfolder with a layout.json) of a folder."""
    layouts = sorted(folder.glob("*/layout.json"))
    if not layouts:
        raise SystemExit(f"{folder}: no scene folders with a layout.json")
    summary = summarize([house_stats(Layout.load(path)) for path in layouts])
    lines = [f"{len(layouts)} scenes of {folder}", "",
             "| statistic | mean | median | min | max | Matterport3D, one floor |",
             "| --- | ---: | ---: | ---: | ---: | ---: |"]
    for name, (label, published) in ROWS.items():
        lines.append(f"| {label} | " + " | ".join(f"{v:.2f}" for v in summary[name]) + f" | {published} |")
    return "\n".join(lines)


def main(folder: str = "scenes/val") -> None:
    print(stats_table(Path(folder)))


if __name__ == "__main__":
    main(*sys.argv[1:])
