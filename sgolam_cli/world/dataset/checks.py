"""Checks that an episode obeys the benchmark's rules in its scene, with our own geometry."""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

from shapely.geometry import Point

from sgolam_cli.world.dataset.generator import EpisodeRules, SceneSampler, leg_paths, scene_samplers
from sgolam_cli.world.dataset.episodes import Episode, load_episodes
from sgolam_cli.world.nav.navigation import SNAP_DISTANCE, Disc, NavigationMap, without_discs
from sgolam_cli.world.scene_store import load_layout

# How far [relative] a recorded leg may lie from ours: files store legs rounded to 4 decimals,
# and a check run on another machine may differ in the last bits of the geometry.
LEG_TOLERANCE = 0.005


@dataclass(frozen=True)
class FileCheck:
    """The verdict on an episode file: how many episodes over how many scenes, and the problems
    of each episode that has some (by episode id, in the file's order)."""

    episodes: int
    scenes: int
    problems: dict[str, list[str]]

    @property
    def valid(self) -> int:
        return self.episodes - len(self.problems)


def check_episode_file(path: str | Path, scenes_root: str | Path) -> FileCheck:
    """:func:`episode_problems` of every episode of a file, each scene loaded once."""
    episodes = load_episodes(path, scenes_root).episodes
    sampler = scene_samplers(scenes_root)
    found = {ep.episode_id: episode_problems(ep, sampler(ep.scene_id)) for ep in episodes}
    return FileCheck(len(episodes), len({ep.scene_id for ep in episodes}),
                     {episode_id: problems for episode_id, problems in found.items() if problems})


def leg_differs(ours: float, recorded: float, tolerance: float = LEG_TOLERANCE) -> bool:
    """Whether a recorded leg [m] is not our geodesic of it (an unreachable leg never matches)."""
    return not math.isfinite(ours) or abs(ours - recorded) > tolerance * ours


def episode_problems(episode: Episode, sampler: SceneSampler, rules: EpisodeRules = EpisodeRules(),
                     tolerance: float = LEG_TOLERANCE) -> list[str]:
    """Everything wrong with an episode: points off the floor, short or long legs, wrong distances."""
    problems = []
    nav = sampler.nav
    discs = tuple(Disc(c.position[0], c.position[1], c.radius) for c in episode.cylinders)
    if not nav.is_navigable([episode.start_position[:2]], discs)[0]:
        problems.append("start is not navigable")
    for g in episode.cylinders:
        others = tuple(d for d in discs if (d.x, d.y) != g.position[:2])
        if not nav.is_navigable([g.position[:2]], others)[0]:
            problems.append(f"{g.category} is not on the navigable floor")
    for a, b in combinations(episode.cylinders, 2):
        if math.dist(a.position[:2], b.position[:2]) < rules.min_cylinder_spacing - 1e-6:
            problems.append(f"{a.category} and {b.category} are closer than {rules.min_cylinder_spacing} m")
    legs = sampler.legs(episode.start_position[:2], episode.goals, episode.distractors)
    for i, (ours, recorded) in enumerate(zip(legs, episode.geodesic_distances)):
        if not math.isfinite(ours):
            problems.append(f"leg {i + 1} is unreachable")
            continue
        if not rules.min_leg <= ours <= rules.max_leg:
            problems.append(f"leg {i + 1} is {ours:.2f} m, outside {rules.min_leg}-{rules.max_leg} m")
        if leg_differs(ours, recorded, tolerance):
            problems.append(f"leg {i + 1}: recorded {recorded:.3f} m, recomputed {ours:.3f} m")
    return problems


def placement_problems(episode: Episode, nav: NavigationMap) -> list[tuple[str, str]]:
    """(field, problem) for a start the agent cannot stand at and for goals it cannot stand beside
    or reach, without any geodesic search, so that ``sgolam eval`` can check every episode before
    work starts. A point is on the floor as the navigator has it (``NavigationMap.snap``: within
    2 cm of the region, then clear of the cylinders); a goal is reachable when its centre lies
    in the start's part of the region, its own cylinder taken away and the others in place."""
    discs = tuple(Disc(c.position[0], c.position[1], c.radius) for c in episode.cylinders)
    start = nav.snap(episode.start_position[:2], discs)
    if start is None:
        return [("start_position", "is not on the navigable floor (in a wall, furniture or a cylinder, "
                                   "or outside the house)")]
    problems = []
    for i, goal in enumerate(episode.goals):
        others = tuple(d for d in discs if (d.x, d.y) != goal.position[:2])
        centre = nav.snap(goal.position[:2], others)
        if centre is None:
            problems.append((f"goals[{i}].position", f"the {goal.category} goal is not on the navigable floor"))
            continue
        space = without_discs(nav.region, others, nav.agent_radius)
        parts = [part for part in getattr(space, "geoms", [space]) if not part.is_empty]
        own = min(parts, key=lambda part: part.distance(Point(start)), default=None)
        if own is None or not own.distance(Point(centre)) <= SNAP_DISTANCE:
            problems.append((f"goals[{i}].position", f"the {goal.category} goal cannot be reached from the start"))
    return problems


def scene_problems(scenes_root: str | Path, scene_id: str,
                   episodes: list[tuple[int, Episode]]) -> list[tuple[int, str, str]]:
    """(index, field, problem) of the first problem of each of one scene's episodes that has one:
    a start or goal that :func:`placement_problems` refuses, else a recorded leg that is not our
    geodesic (which SPL and PPL are divided by), so that ``sgolam eval`` refuses them before work.
    The scene is loaded once, and its navigation map made once; a module-level function, so
    that a process pool can run it."""
    nav = NavigationMap(load_layout(scenes_root, scene_id).free_floor())
    found = []
    for i, ep in episodes:
        placed = placement_problems(ep, nav)
        if placed:
            found.append((i, *placed[0]))
            continue
        legs = [length for length, _ in leg_paths(nav, ep.start_position, ep.goals, ep.distractors)]
        wrong = [j for j, (ours, recorded) in enumerate(zip(legs, ep.geodesic_distances)) if leg_differs(ours, recorded)]
        if wrong:
            j = wrong[0]
            found.append((i, f"info.geodesic_distances[{j}]", f"recorded {ep.geodesic_distances[j]:.4f} m, ours "
                          f"{legs[j]:.4f} m: not this scene's geodesic, so SPL and PPL would be wrong"))
    return found
