"""MultiON episode generation with the challenge's rules.

Per episode (its own seed): a start on the largest navigable component, k goal colours drawn
without replacement from the 8, and all 8 cylinders placed at least 1 m apart, clear of walls,
away from doors, never cutting the navigable space in two and never leaving a gap to a wall that
the agent could only just pass. Every leg (start -> g1, g1 -> g2,
...) must measure 2 to 20 m of geodesic distance with the other cylinders as obstacles, the
goal's own cylinder (and the previous goal's, where the leg starts) not counted; otherwise the
episode is drawn again.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import Point

from sgolam_cli.errors import InputError
from sgolam_cli.world.dataset.episodes import CATEGORIES, CYLINDER_RADIUS, Episode, Goal, yaw_rotation
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.nav.navigation import Disc, NavigationMap
from sgolam_cli.world.scene_store import load_layout


@dataclass(frozen=True)
class EpisodeRules:
    """The generation rules; defaults are MultiON's."""

    min_leg: float = 2.0  # [m] geodesic
    max_leg: float = 20.0  # [m] geodesic
    min_cylinder_spacing: float = 1.0  # [m] between cylinder centres
    wall_clearance: float = 0.05  # [m] free floor around a cylinder's footprint
    # A gap between a cylinder and a wall that the agent (0.2 m wide) could only just pass, or
    # only just not, makes the episode's distances hinge on millimetres: no cylinder leaves one.
    pinch_gap: tuple[float, float] = (0.17, 0.30)  # [m]
    door_clearance: float = 0.9  # [m] from a door's centre to a cylinder centre
    max_attempts: int = 400


class SceneSampler:
    """Everything one scene needs to draw episodes: navigation, cylinder placement region."""

    def __init__(self, scene_id: str, layout: Layout, rules: EpisodeRules = EpisodeRules()):
        self.scene_id, self.layout, self.rules = scene_id, layout, rules
        self.nav = NavigationMap(layout.free_floor())
        if self.nav.region.is_empty:
            raise ValueError(f"scene {scene_id}: no navigable floor")
        main, free = self.nav.components[0], layout.free_floor()
        near_wall = free.buffer(-(CYLINDER_RADIUS + rules.wall_clearance)).difference(
            free.buffer(-(CYLINDER_RADIUS + rules.pinch_gap[0])))
        place = main.intersection(near_wall.union(free.buffer(-(CYLINDER_RADIUS + rules.pinch_gap[1]))))
        doors = [Point((np.add(*map(np.asarray, gap)) / 2)) for w in layout.walls for gap in w.door_gaps()]
        if doors:
            place = place.difference(shapely.union_all([d.buffer(rules.door_clearance) for d in doors]))
        self.place_region = place
        self._significant = self._pieces(self.nav.region)

    @staticmethod
    def _pieces(region) -> int:
        return sum(1 for g in getattr(region, "geoms", [region]) if g.area > 0.25)

    def _splits_space(self, discs: tuple[Disc, ...]) -> bool:
        """Would these cylinders cut a navigable piece in two (a blocked door or corridor)?"""
        r = self.nav.agent_radius
        blocked = shapely.union_all([Point(d.x, d.y).buffer(d.radius + r, quad_segs=8) for d in discs])
        return self._pieces(self.nav.region.difference(blocked)) != self._significant

    def draw(self, episode_id: str, num_goals: int, seed: int, distractors: int | None = None) -> Episode:
        """One episode, deterministic in seed, with ``distractors`` cylinders beside the goals (None:
        all the other categories, as our first val placed them; MultiON 2021 placed none).

        Raises:
            RuntimeError: when the rules cannot be met.
        """
        cylinders = len(CATEGORIES) if distractors is None else num_goals + distractors
        rng = np.random.default_rng(seed)
        rules = self.rules
        for _ in range(rules.max_attempts):
            start = self.nav.sample_points(rng, 1)
            spots = self.nav.sample_points(rng, 64, self.place_region)
            if len(start) == 0 or len(spots) < 8:
                continue
            start = np.round(start[0], 4)  # as the file stores it, so recorded legs match the file
            chosen = self._spread(spots, start, cylinders)
            if chosen is None:
                continue
            order = rng.permutation(len(CATEGORIES))
            cyl = [Goal(CATEGORIES[c], (round(float(p[0]), 4), round(float(p[1]), 4), 0.0))
                   for c, p in zip(order, chosen)]
            goals, distractors = cyl[:num_goals], cyl[num_goals:]
            discs = tuple(Disc(g.position[0], g.position[1], g.radius) for g in cyl)
            if not self.nav.is_navigable(start[None], discs)[0] or self._splits_space(discs):
                continue
            legs = self.legs(start, goals, distractors)
            if all(rules.min_leg <= d <= rules.max_leg for d in legs):
                chain = [start] + [np.array(g.position[:2]) for g in goals]
                euclid = sum(math.dist(a, b) for a, b in zip(chain, chain[1:]))
                return Episode(episode_id, self.scene_id, (float(start[0]), float(start[1]), 0.0),
                               yaw_rotation(float(rng.uniform(-math.pi, math.pi))), tuple(goals), tuple(distractors),
                               tuple(round(d, 4) for d in legs), round(euclid, 4), seed)
        raise RuntimeError(f"scene {self.scene_id}: no valid episode in {rules.max_attempts} attempts "
                           f"(legs {rules.min_leg}-{rules.max_leg} m); the house may be too small or cluttered")

    def _spread(self, spots: np.ndarray, start: np.ndarray, count: int) -> list[np.ndarray] | None:
        """Greedily keep count spots at least the spacing apart and away from the start."""
        spacing = self.rules.min_cylinder_spacing
        chosen: list[np.ndarray] = []
        for p in spots:
            if math.dist(p, start) >= spacing and all(math.dist(p, q) >= spacing for q in chosen):
                chosen.append(p)
                if len(chosen) == count:
                    return chosen
        return None

    def legs(self, start, goals, distractors) -> list[float]:
        """Geodesic length of every leg, with the legs' own end cylinders not counted."""
        return [length for length, _ in leg_paths(self.nav, start, goals, distractors)]


def leg_paths(nav: NavigationMap, start, goals, distractors) -> list[tuple[float, np.ndarray]]:
    """Length [m] and waypoints (K, 2) of the shortest path of every leg (start -> g1, g1 -> g2,
    ...), the other cylinders as obstacles and the leg's own end cylinders not counted: the legs
    an episode file records."""
    paths, here, prev = [], np.asarray(start[:2], float), None
    for g in goals:
        others = tuple(Disc(c.position[0], c.position[1], c.radius) for c in (*goals, *distractors)
                       if c is not g and c is not prev)
        paths.append(nav.shortest_path(here, g.position[:2], others))
        here, prev = np.asarray(g.position[:2], float), g
    return paths


def episode_leg_paths(nav: NavigationMap, episode: Episode) -> list[np.ndarray]:
    """The waypoints of each leg's shortest path of an episode (empty where a leg has none)."""
    return [path for _, path in leg_paths(nav, episode.start_position, episode.goals, episode.distractors)]


def scene_samplers(scenes_root: str | Path) -> Callable[[str], SceneSampler]:
    """scene id -> its SceneSampler, each scene of scenes_root loaded once, when first asked for
    (``cache_info().currsize`` says how many were)."""
    return functools.cache(lambda scene_id: SceneSampler(scene_id, load_layout(scenes_root, scene_id)))


def scene_style(layouts: Iterable[Layout], source: str | Path) -> str:
    """The one style of the scenes of an episode set (a set mixing worlds is refused)."""
    styles = sorted({layout.style.name for layout in layouts})
    if len(styles) != 1:
        raise InputError(source, f"holds scenes of several styles ({', '.join(styles)})",
                         fix="keep each style's scenes under their own --root")
    return styles[0]


def episode_seed(base_seed: int, index: int) -> int:
    """A per-episode seed from the set's seed and the episode's index (stable across versions)."""
    return int(np.random.SeedSequence([base_seed, index]).generate_state(1)[0])


def generate_episodes(samplers: list[SceneSampler], num_goals: int, count: int, seed: int,
                      prefix: str, distractors: int | None = None) -> list[Episode]:
    """count episodes spread round-robin over the scenes, ids ``<prefix>-0000``...; distractors
    as in :meth:`SceneSampler.draw`."""
    if not 1 <= num_goals <= len(CATEGORIES):
        raise ValueError(f"num_goals must be 1..{len(CATEGORIES)}, got {num_goals}")
    if distractors is not None and not 0 <= distractors <= len(CATEGORIES) - num_goals:
        raise ValueError(f"distractors must be 0..{len(CATEGORIES) - num_goals} beside {num_goals} goals, "
                         f"got {distractors}")
    return [samplers[i % len(samplers)].draw(f"{prefix}-{i:04d}", num_goals, episode_seed(seed, i), distractors)
            for i in range(count)]
