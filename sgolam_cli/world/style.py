"""Scene styles: ``clean`` (the first benchmark: exact emissive goals, clamped grey surfaces,
solid box furniture) and ``realistic`` (what makes Matterport3D hard), each realism factor a
named switch so that the benchmark's own ablation can turn it off alone.

A style is part of a layout (``layout.json``'s ``style``: its name and its switches), so a scene
folder says how it was made, and every stage (generator, furnisher, MJCF writer, renderer) reads
the switches it owns from there. Switches, and the Matterport3D / Habitat fact each stands for
(docs/benchmark.md, "The realistic style"):

- ``lit_goals``: goals shaded by the scene's lights, as habitat-sim lit inserted objects.
- ``photo_surfaces``: surfaces with baked-in light as in Matterport3D's photographs: brightness
  per room and per surface, white fixtures and windows, dark shadowed areas; exact white only on
  light sources (ordinary surfaces' highlights roll off under full scale).
- ``confounders``: ordinary surfaces in colours near the goal hues (white walls, black
  appliances, coloured upholstery) at the rates of real homes.
- ``furniture_parts``: furniture made of parts (legs, overhanging tops, wall cabinets, low
  objects) instead of solid boxes.
- ``matterport_scale``: floors whose navigable area and room count follow Matterport3D's.
- ``depth_holes``: surfaces that return no depth (0), as Matterport3D's mesh holes do in Habitat.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from sgolam_cli.errors import InputError

SWITCHES = ("lit_goals", "photo_surfaces", "confounders", "furniture_parts", "matterport_scale", "depth_holes")


@dataclass(frozen=True)
class SceneStyle:
    """A named set of realism switches; ``on(name)`` tells whether one is on."""

    name: str
    switches: frozenset[str] = field(default_factory=frozenset)

    def on(self, switch: str) -> bool:
        if switch not in SWITCHES:
            raise KeyError(f"unknown style switch {switch!r}; known: {', '.join(SWITCHES)}")
        return switch in self.switches

    def without(self, switch: str) -> SceneStyle:
        """The same style with one switch off (named ``<name>-no-<switch>``), for ablations."""
        self.on(switch)
        return replace(self, name=f"{self.name}-no-{switch}", switches=self.switches - {switch})

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "switches": {s: s in self.switches for s in SWITCHES}}


CLEAN = SceneStyle("clean")
REALISTIC = SceneStyle("realistic", frozenset(SWITCHES))
STYLES = {s.name: s for s in (CLEAN, REALISTIC)}


def style_named(name: str, source: str = "--style") -> SceneStyle:
    """A shipped style by name, or ``realistic-no-<switch>`` (one switch off, for the ablation)."""
    if name in STYLES:
        return STYLES[name]
    base, _, switch = name.partition("-no-")
    if base in STYLES and switch in SWITCHES and STYLES[base].on(switch):
        return STYLES[base].without(switch)
    raise InputError(source, f"unknown style {name!r}",
                     fix="use clean, realistic, or realistic-no-<switch> with a switch of " + ", ".join(SWITCHES))


def style_from_dict(data: Any, source: str, fld: str = "style") -> SceneStyle:
    """The style of a layout document; every switch must be named and boolean."""
    if not isinstance(data, dict) or not isinstance(data.get("name"), str) or not isinstance(data.get("switches"), dict):
        raise InputError(source, f"expected {{'name': str, 'switches': {{switch: bool}}}}, got {data!r:.60}", field=fld)
    switches = data["switches"]
    unknown = sorted(set(switches) - set(SWITCHES))
    if unknown:
        raise InputError(source, f"unknown switches {unknown}", field=f"{fld}.switches",
                         fix="use only " + ", ".join(SWITCHES))
    wrong = [k for k, v in switches.items() if not isinstance(v, bool)]
    if wrong:
        raise InputError(source, f"switch {wrong[0]!r} is {switches[wrong[0]]!r}, not true or false",
                         field=f"{fld}.switches.{wrong[0]}")
    return SceneStyle(data["name"], frozenset(k for k, v in switches.items() if v))
