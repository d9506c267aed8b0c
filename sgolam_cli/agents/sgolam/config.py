"""SGoLAM's thresholds, as one frozen configuration loaded from TOML.

The values of every field default to the paper-faithful setting (Kim et al., "SGoLAM:
Simultaneous Goal Localization and Mapping for Multi-Object Goal Navigation", 2021, and the
authors' CVPR 2021 challenge entry as described in spec/sgolam.md). A TOML file has one table per
section ([mapping], [goals], [planner], [policy]); a key left out keeps its default. Validation
happens once, here, and names the bad key and the allowed ones.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sgolam_cli.categories import COLOURS
from sgolam_cli.errors import InputError
from sgolam_cli.field_reader import is_integer, is_number
from sgolam_cli.user_files import MAX_CONFIG_BYTES, read_text_capped

CONFIG_DIR = Path(__file__).parent / "configs"
NAMED_CONFIGS = ("paper", "default")
OCCUPANCY_UPDATES = ("sticky", "logodds")
FREE_SPACE_RULES = ("fan", "band_samples")
REGISTRATIONS = ("exact", "entry_warp")
PLANNERS = ("dstar_lite", "astar", "dijkstra")
FRONTIER_RULES = ("largest", "nearest", "utility")
FRONTIER_GRIDS = ("planning", "map")
GOAL_ESTIMATES = ("mean", "cluster")
TURN_SIDES = ("left", "right")
RECOVERY_SIDES = ("episode", "streak")


@dataclass(frozen=True)
class MappingConfig:
    """Occupancy mapping from depth (paper, Mapping).

    Args:
        cell_size: side of a map cell [m].
        map_size: cells per side of the square allocentric map (the agent starts at its centre).
        obstacle_min_height: lowest point height that counts as an obstacle [m above floor].
        obstacle_max_height: highest point height that counts as an obstacle [m above floor].
        floor_max_height: points below this are floor and mark their cell free [m].
        max_range: points and free rays farther than this ground distance are ignored [m].
        carve_no_return: rays with no return (depth at max_depth) still carve free space up to
            max_range, stopped by the nearest obstacle in their image column.
        row_stride: use every n-th depth row (1 = all). A vertical surface has one depth along
            an image column, so skipping rows loses little.
        column_stride: use every n-th depth column (1 = all).
        occupancy_update: "sticky" (the entry: an occupied cell stays occupied) or "logodds"
            (hits add logodds_hit, free rays subtract logodds_miss, so ghosts can clear).
        logodds_hit: log-odds added to a cell with an obstacle point.
        logodds_miss: log-odds subtracted from a cell a ray passed through.
        logodds_limit: log-odds are clipped to [-limit, +limit].
        free_space: how a frame marks free cells. "fan": each image column's range from the
            camera to its farthest return, stopped at its nearest obstacle point, and floor
            points beyond it. "band_samples" (the entry's vacant map): the points at 3 %, 6 %,
            ..., 99 % of each pixel's depth that lie within the obstacle height band, so free
            space runs on over low furniture and the floor far below a ray is not marked;
            floor points mark nothing. Rays with no return march too, as in the entry, and
            max_range bounds the points by ground distance (the entry's window: a square of
            4.95 m either way).
        registration: how a frame's cells join the global map. "exact": every point is placed
            at its own start-frame cell (no resampling). "entry_warp" (the challenge entry's
            Registration in utils/geometry.py, called twice by update_map() in
            agents/dstar_sgolam_walker.py, after ComputeSpatialLocs and ProjectToGroundPlane):
            the frame's obstacle and band-sample cells are first rasterised in a
            heading-aligned egocentric square of 2 * max_range on a side (the entry's 100
            cells of 10 cm; so max_range bounds the points forward and sideways, not by ground
            distance), the camera at the corner between its four centre cells; the two rasters
            (1 occupied, 0.5 vacant, and 0.5 at the raster's last cell, where the entry's
            slice for its centre cells lands) are rotated by the compass with bilinear
            interpolation and zero padding (get_grid() and F.grid_sample), the camera placed at
            the forward-left corner of the agent's cell (to_grid's floor: the sub-cell position
            is dropped); each cell then takes max(map, vacant, occupied) over unknown 0, free
            0.5 and occupied 1, quantised: below 0.3 unknown, up to 0.6 free, above occupied.
            So a blurred wall cell can come out free or unknown, and thin free strips fade.
            Needs free_space "band_samples" and occupancy_update "sticky".
    """

    cell_size: float = 0.1
    map_size: int = 550
    obstacle_min_height: float = 0.28
    obstacle_max_height: float = 0.88
    floor_max_height: float = 0.1
    max_range: float = 5.0
    carve_no_return: bool = True
    row_stride: int = 1
    column_stride: int = 1
    occupancy_update: str = "sticky"
    logodds_hit: float = 0.85
    logodds_miss: float = 0.4
    logodds_limit: float = 4.0
    free_space: str = "fan"
    registration: str = "exact"


@dataclass(frozen=True)
class GoalConfig:
    """Goal localization from colour (paper, Goal Localization).

    Args:
        epsilon: a pixel matches colour c when ||I - c|| < epsilon, both on [0, 1] RGB.
        min_component: delta, the smallest 8-connected matching region kept [px].
        cache_all_colours: map every colour seen (the paper); False maps only the current goal.
        colour_epsilon: one epsilon per colour in category order (red, green, blue, cyan,
            magenta, yellow, black, white), as the entry thresholded Habitat's shaded goals;
            empty: epsilon for all.
        colour_min_component: one delta per colour in that order; empty: min_component for all.
        min_height, max_height: only goal pixels whose points lie between these heights count
            [m above the floor] (the entry: 0.8 m below the 0.88 m camera up to it).
        shape_check: a colour region counts only if it looks like a goal cylinder as a whole:
            all of it within the height band and no wider than max_width; the cells of a region
            that fails are vetoed for that colour (not in the entry).
        max_width: the largest horizontal extent of a goal region [m] (a cylinder: 0.3 across,
            0.15 deep).
        min_width: with shape_check, narrower regions are left out, not vetoed [m].
        min_top_height: with shape_check, a region whose top is in the image (below its first
            row) must reach this high, or it is left out [m] (a goal's top is at 1 m).
        estimate: "mean" of a colour's cells (the paper) or of its largest "cluster" of cells.
        max_range: goal points farther than this ahead or to either side are not mapped [m]
            (0: no limit; the entry mapped through a 10 m square window round the agent).
        colour_prototypes: per colour, the RGB on [0, 1] that its pixels are matched against
            (to 8 bits), in the order of COLOURS; empty: the category colours themselves. The
            entry matched Habitat's typical goal pixels (fill_features), not the primaries.
        match_category_colours: with colour_prototypes, match the category colours as well
            (two worlds: exact primaries in the clean style, Habitat's pixels in the realistic).
        rgb_denoise_kernel: on a track with RGB noise (TaskInfo.rgb_noise_intensity > 0), the
            image is median filtered over this many pixels square before matching [px, odd];
            without RGB noise the image is matched as it is (not in the entry).
        rgb_noise_sigmas: on a track with RGB noise, a filtered pixel matches within this many
            standard deviations of the filtered noise (the median's per-channel sigma: 1.2533 x
            intensity / rgb_denoise_kernel) of a colour, where that is wider than epsilon; and a
            region so found counts only if its raw pixels' mean lies within this many standard
            errors of the colour's mean under the noise.
        depth_outlier_margin: on a track with depth noise (TaskInfo.depth_noise_multiplier > 0),
            a colour region's points farther than this from its median depth are dropped before
            the height band and shape check [m] (the noise's pixel jitter and 2:1 down-sampling
            give a region's edge pixels the depth of the surface behind).
        depth_noise_quantile: on a track with depth noise, the shape check judges the height
            band's floor on the q quantile of a region's heights and its extent on the q and
            1 - q quantiles, not on its extreme points (the band's top stays the highest point).
    """

    epsilon: float = 0.001
    min_component: int = 50
    cache_all_colours: bool = True
    colour_epsilon: tuple[float, ...] = ()
    colour_min_component: tuple[int, ...] = ()
    min_height: float = 0.08
    max_height: float = 0.88
    shape_check: bool = False
    max_width: float = 0.45
    min_width: float = 0.0
    min_top_height: float = 0.0
    estimate: str = "mean"
    max_range: float = 0.0
    colour_prototypes: tuple[tuple[float, float, float], ...] = ()
    match_category_colours: bool = False
    rgb_denoise_kernel: int = 5
    rgb_noise_sigmas: float = 4.0
    depth_outlier_margin: float = 0.5
    depth_noise_quantile: float = 0.02


@dataclass(frozen=True)
class PlannerConfig:
    """Path planning on a coarsened, inflated copy of the occupancy map.

    Args:
        planner: the module and class that plan: "dstar_lite" (DStarLite, incremental, Koenig
            and Likhachev 2002), "astar" (AStar, from scratch, in Python) or "dijkstra"
            (Dijkstra, a compiled full cost-to-goal field, recomputed only when a change touches
            the path).
        downsample: planning cells are downsample x downsample map cells; a planning cell is
            blocked when any of its map cells is (conservative).
        obstacle_inflation: occupied map cells are dilated by this radius before coarsening [m].
        unknown_cost: cost factor of an unknown cell relative to a free one (>= 1).
        inflation_cost_radius: cells with less clearance than this cost extra [m] (soft
            inflation, not in the entry; no effect unless above obstacle_inflation).
        inflation_cost: the extra cost just outside obstacle_inflation, falling linearly to 0
            at inflation_cost_radius (0 = no soft inflation).
        sight_clearance: line-of-sight shortcuts (policy.line_of_sight_waypoint) may not pass
            cells with less clearance than this [m]; at or below obstacle_inflation, only
            blocked cells stop them.
        window_margin: the planner searches the known area's bounding box plus this margin [m].
    """

    planner: str = "dstar_lite"
    downsample: int = 2
    obstacle_inflation: float = 0.1
    unknown_cost: float = 1.0
    inflation_cost_radius: float = 0.0
    inflation_cost: float = 0.0
    sight_clearance: float = 0.0
    window_margin: float = 3.0


@dataclass(frozen=True)
class PolicyConfig:
    """Decisions: start-up sweep, exploration, waypoint following, FOUND, collisions.

    Args:
        found_distance: call FOUND when the goal estimate is this close to the agent [m], or
            found_margin inside the track's success distance (TaskInfo) where that is nearer.
        found_margin: how far inside the track's success distance the FOUND distance stays [m]
            (with success_to = "view_points", the success distance is a goal radius plus the
            agent's radius farther from the goal's centre).
        found_requires_line_of_sight: and only if no occupied cell lies between them (not in
            the entry; a goal just behind a wall is near but far by path).
        waypoint_lookahead: steer to the first path point at least this far away [m].
        line_of_sight_waypoint: steer instead to the farthest path point in straight-line sight
            (not in the entry; smooths the grid path's zig-zags).
        line_of_sight_horizon: path points farther than this are not considered [m].
        heading_tolerance_deg: move forward when the heading error is within this [deg].
        startup_turns: turns before anything else (12 x 30 deg = a full turn).
        startup_side: "left" or "right", the side of those turns (the entry turned right).
        startup_halt: a TURN_LEFT and a TURN_RIGHT before the sweep, as the entry did against
            a bad first observation in MultiON.
        turn_after_found: one TURN_LEFT on the step after every FOUND (the entry did, before
            anything else).
        hover_steps: call FOUND on every step after this many steps (0 = never; the entry's
            hover_steps 1000, a gamble once the search has gone on too long).
        sweep_interval: while the current goal is not localized, turn a full circle in place
            after every this many metres travelled (0 = never; not in the entry).
        collision_distance: a MOVE_FORWARD that moved less than this is a collision [m].
        recovery_turns: turns (to a random side, see recovery_side) after a collision.
        recovery_side: "episode" (a side drawn once per episode) or "streak" (drawn again at the
            first collision of every run of collisions, as the entry's collision_turn was).
        recovery_forwards: MOVE_FORWARD actions after those turns.
        collision_marks_obstacle: mark the map cell just ahead as occupied after a collision
            within 0.3 m of an earlier one (catches obstacles outside the height band; a single
            graze of a mapped door jamb marks nothing, though repeated ones still can).
        collision_memory: remember the headings that were blocked where the agent stands and
            steer along the nearest other one (not in the entry; as the oracle baseline does).
        frontier_rule: "largest" (medoid of the largest cluster, the entry), "nearest" (closest
            cluster by path, Yamauchi 1997) or "utility" (cluster size / path distance).
        frontier_min_cluster: frontier clusters smaller than this are ignored [cells of the
            frontier grid].
        frontier_grid: "planning" (frontiers on the planning cells: open cells with an unknown
            cell among their 8 neighbours, reachable over 4-connected open cells) or "map" (the
            entry's explore(): on the occupancy map's own cells, free cells with an unknown and
            no occupied cell among their 4 neighbours, reachable over 8-connected free cells).
        frontier_every_step: choose the frontier target again at every step (the entry), not
            only once the last one was reached or stopped being a frontier.
        frontier_through_unknown: a frontier is reachable over free and unknown cells (the
            planner's view), not over known free cells only (the entry's reachable component).
        frontier_reached_distance: a frontier target this close to the agent is done [m].
        wander_min_distance: with no frontier left, wander to a free cell at least this far [m].
    """

    found_distance: float = 0.7
    found_margin: float = 0.2
    found_requires_line_of_sight: bool = False
    waypoint_lookahead: float = 0.3
    line_of_sight_waypoint: bool = False
    line_of_sight_horizon: float = 3.0
    heading_tolerance_deg: float = 20.0
    startup_turns: int = 12
    startup_side: str = "left"
    startup_halt: bool = False
    turn_after_found: bool = False
    hover_steps: int = 0
    sweep_interval: float = 0.0
    collision_distance: float = 0.03
    recovery_turns: int = 1
    recovery_side: str = "episode"
    recovery_forwards: int = 1
    collision_marks_obstacle: bool = False
    collision_memory: bool = False
    frontier_rule: str = "largest"
    frontier_min_cluster: int = 2
    frontier_through_unknown: bool = False
    frontier_grid: str = "planning"
    frontier_every_step: bool = False
    frontier_reached_distance: float = 0.5
    wander_min_distance: float = 2.0


@dataclass(frozen=True)
class SGoLAMConfig:
    """Every threshold of the SGoLAM agent, one section per module."""

    mapping: MappingConfig = field(default_factory=MappingConfig)
    goals: GoalConfig = field(default_factory=GoalConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    policy: PolicyConfig = field(default_factory=PolicyConfig)

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """Returns the configuration as nested plain values (for run records and hashes)."""
        return dataclasses.asdict(self)


# Ranges checked after types: (lower, upper, lower_inclusive); None means unbounded.
_RANGES: dict[str, tuple[float | None, float | None, bool]] = {
    "mapping.cell_size": (0.0, None, False),
    "mapping.map_size": (16, None, True),
    "mapping.obstacle_min_height": (0.0, None, True),
    "mapping.obstacle_max_height": (0.0, None, False),
    "mapping.floor_max_height": (0.0, None, True),
    "mapping.max_range": (0.0, None, False),
    "mapping.row_stride": (1, None, True),
    "mapping.column_stride": (1, None, True),
    "mapping.logodds_hit": (0.0, None, False),
    "mapping.logodds_miss": (0.0, None, False),
    "mapping.logodds_limit": (0.0, None, False),
    "goals.epsilon": (0.0, 0.5, False),
    "goals.min_component": (1, None, True),
    "goals.min_height": (-1.0, None, True),  # below 0: a margin for noisy depth at the floor
    "goals.max_height": (0.0, None, False),
    "goals.max_width": (0.0, None, False),
    "goals.max_range": (0.0, None, True),
    "goals.min_width": (0.0, None, True),
    "goals.min_top_height": (0.0, None, True),
    "goals.rgb_denoise_kernel": (1, 99, True),
    "goals.rgb_noise_sigmas": (0.0, None, True),
    "goals.depth_outlier_margin": (0.0, None, False),
    "goals.depth_noise_quantile": (0.0, 0.25, True),
    "planner.downsample": (1, 8, True),
    "planner.obstacle_inflation": (0.0, None, True),
    "planner.unknown_cost": (1.0, None, True),
    "planner.inflation_cost_radius": (0.0, None, True),
    "planner.inflation_cost": (0.0, None, True),
    "planner.sight_clearance": (0.0, None, True),
    "planner.window_margin": (0.0, None, True),
    "policy.found_distance": (0.0, None, False),
    "policy.found_margin": (0.0, None, True),
    "policy.waypoint_lookahead": (0.0, None, False),
    "policy.line_of_sight_horizon": (0.0, None, False),
    "policy.heading_tolerance_deg": (0.0, 180.0, False),
    "policy.startup_turns": (0, None, True),
    "policy.hover_steps": (0, None, True),
    "policy.sweep_interval": (0.0, None, True),
    "policy.collision_distance": (0.0, None, True),
    "policy.recovery_turns": (0, None, True),
    "policy.recovery_forwards": (0, None, True),
    "policy.frontier_min_cluster": (1, None, True),
    "policy.frontier_reached_distance": (0.0, None, True),
    "policy.wander_min_distance": (0.0, None, True),
}
_CHOICES: dict[str, tuple[str, ...]] = {
    "mapping.occupancy_update": OCCUPANCY_UPDATES,
    "mapping.free_space": FREE_SPACE_RULES,
    "mapping.registration": REGISTRATIONS,
    "planner.planner": PLANNERS,
    "policy.frontier_rule": FRONTIER_RULES,
    "policy.frontier_grid": FRONTIER_GRIDS,
    "goals.estimate": GOAL_ESTIMATES,
    "policy.startup_side": TURN_SIDES,
    "policy.recovery_side": RECOVERY_SIDES,
}


def config_from_dict(data: dict[str, Any], source: str = "<config>") -> SGoLAMConfig:
    """Returns a validated configuration from nested tables; missing keys keep their defaults.

    Raises:
        InputError: an unknown section or key, a value of the wrong type, out of range or not
            among the allowed choices; the message names the key and what is allowed.
    """
    defaults = SGoLAMConfig()
    section_classes = {f.name: type(getattr(defaults, f.name)) for f in dataclasses.fields(SGoLAMConfig)}
    for name in data:
        if name not in section_classes:
            raise InputError(source, f"unknown section '{name}'", field=name,
                             fix=f"use one of: {', '.join(section_classes)}")
    built = {}
    for name, cls in section_classes.items():
        table = data.get(name, {})
        if not isinstance(table, dict):
            raise InputError(source, f"'{name}' must be a table, got {type(table).__name__}",
                             field=name, fix=f"write it as [{name}]")
        built[name] = _section_from_table(cls, name, table, source)
    config = SGoLAMConfig(**built)
    _check_consistency(config, source)
    return config


def _section_from_table(cls: type, section: str, table: dict[str, Any], source: str) -> Any:
    fields = {f.name: f for f in dataclasses.fields(cls)}
    defaults = cls()
    values = {}
    for key, value in table.items():
        dotted = f"{section}.{key}"
        if key not in fields:
            raise InputError(source, f"unknown key '{key}'", field=dotted,
                             fix=f"use one of: {', '.join(fields)}")
        default = getattr(defaults, key)
        if key == "colour_prototypes":
            values[key] = _checked_prototypes(dotted, value, source)
        elif isinstance(default, tuple):
            # A per-colour list refines its scalar key (colour_epsilon: epsilon): its type and range.
            scalar = key.removeprefix("colour_")
            values[key] = _checked_per_colour(dotted, value, type(getattr(defaults, scalar)), f"{section}.{scalar}",
                                              source)
        else:
            values[key] = _checked_value(dotted, value, type(default), source)
    return cls(**values)


def _checked_per_colour(dotted: str, value: Any, kind: type, rule: str, source: str) -> tuple:
    """A list of one value per colour (or empty), each checked as a `kind` in the range of `rule`."""
    fix = f"give {len(COLOURS)} values in the order {', '.join(COLOURS)}, or []"
    if not isinstance(value, (list, tuple)) or len(value) not in (0, len(COLOURS)):
        raise InputError(source, f"expected a list of {len(COLOURS)} values, got {value!r}", field=dotted, fix=fix)
    return tuple(_checked_value(f"{dotted}[{i}]", item, kind, source, rule=rule) for i, item in enumerate(value))


def _checked_prototypes(dotted: str, value: Any, source: str) -> tuple:
    """A list of one RGB triple on [0, 1] per colour (or empty)."""
    fix = f"give {len(COLOURS)} [r, g, b] lists on [0, 1] in the order {', '.join(COLOURS)}, or []"
    if not isinstance(value, (list, tuple)) or len(value) not in (0, len(COLOURS)):
        raise InputError(source, f"expected a list of {len(COLOURS)} RGB triples, got {value!r}", field=dotted, fix=fix)
    triples = []
    for i, rgb in enumerate(value):
        ok = (isinstance(rgb, (list, tuple)) and len(rgb) == 3
              and all(is_number(c, 0, 1) for c in rgb))
        if not ok:
            raise InputError(source, f"{COLOURS[i]}: expected [r, g, b] on [0, 1], got {rgb!r}", field=f"{dotted}[{i}]",
                             fix=fix)
        triples.append(tuple(float(c) for c in rgb))
    return tuple(triples)


def _checked_value(dotted: str, value: Any, kind: type, source: str, rule: str | None = None) -> Any:
    """Checks a value's type, and its choices and range: those of the key `rule` (default: dotted)."""
    rule = rule or dotted
    # bool is a subclass of int in Python, so test it first and strictly.
    if kind is bool:
        ok = isinstance(value, bool)
    elif kind is int:
        ok = is_integer(value)
    elif kind is float:
        ok = is_number(value, -math.inf, math.inf)  # no NaN: it would pass every range below
        value = float(value) if ok else value
    else:
        ok = isinstance(value, kind)
    if not ok:
        raise InputError(source, f"expected {kind.__name__}, got {value!r}", field=dotted,
                         fix=f"give a {kind.__name__} value")
    if rule in _CHOICES and value not in _CHOICES[rule]:
        raise InputError(source, f"unknown value {value!r}", field=dotted,
                         fix=f"use one of: {', '.join(_CHOICES[rule])}")
    if rule in _RANGES:
        low, high, low_inclusive = _RANGES[rule]
        too_low = low is not None and (value < low if low_inclusive else value <= low)
        too_high = high is not None and value > high
        if too_low or too_high:
            bound = f"{'>=' if low_inclusive else '>'} {low}" if low is not None else ""
            bound += (" and " if bound and high is not None else "") + (f"<= {high}" if high is not None else "")
            raise InputError(source, f"value {value!r} out of range", field=dotted, fix=f"use a value {bound}")
    return value


def _check_consistency(config: SGoLAMConfig, source: str) -> None:
    mapping = config.mapping
    if mapping.obstacle_min_height >= mapping.obstacle_max_height:
        raise InputError(source, f"obstacle_min_height {mapping.obstacle_min_height} is not below "
                         f"obstacle_max_height {mapping.obstacle_max_height}",
                         field="mapping.obstacle_min_height", fix="make the height band non-empty")
    if mapping.floor_max_height > mapping.obstacle_min_height:
        raise InputError(source, f"floor_max_height {mapping.floor_max_height} is above "
                         f"obstacle_min_height {mapping.obstacle_min_height}",
                         field="mapping.floor_max_height", fix="keep the floor below the obstacle band")
    needs = {"free_space": "band_samples", "occupancy_update": "sticky"}
    got = {key: getattr(mapping, key) for key in needs}
    if mapping.registration == "entry_warp" and got != needs:
        wanted = " and ".join(f"{key} '{value}'" for key, value in needs.items())
        raise InputError(source, f"registration 'entry_warp' needs {wanted}, got "
                         + " and ".join(f"{key} '{value}'" for key, value in got.items()),
                         field="mapping.registration", fix=f"use {wanted}, or registration 'exact'")
    if mapping.registration == "entry_warp" and round(mapping.max_range / mapping.cell_size) < 1:
        raise InputError(source, f"max_range {mapping.max_range} is under half a cell: registration 'entry_warp' "
                         "would have no egocentric grid", field="mapping.max_range",
                         fix="make max_range at least one cell_size")
    if config.goals.min_height >= config.goals.max_height:
        raise InputError(source, f"min_height {config.goals.min_height} is not below max_height "
                         f"{config.goals.max_height}", field="goals.min_height", fix="make the goal height band non-empty")
    if config.goals.min_top_height > config.goals.max_height:
        raise InputError(source, f"min_top_height {config.goals.min_top_height} is above max_height "
                         f"{config.goals.max_height}", field="goals.min_top_height",
                         fix="keep the least top of a goal region inside the goal height band")
    if config.goals.min_width >= config.goals.max_width:
        raise InputError(source, f"min_width {config.goals.min_width} is not below max_width {config.goals.max_width}",
                         field="goals.min_width", fix="make the goal width range non-empty")
    if config.goals.rgb_denoise_kernel % 2 == 0:
        raise InputError(source, f"rgb_denoise_kernel {config.goals.rgb_denoise_kernel} is even",
                         field="goals.rgb_denoise_kernel", fix="give an odd size (a median filter has a centre pixel)")
    if mapping.map_size % config.planner.downsample:
        raise InputError(source, f"map_size {mapping.map_size} is not a multiple of "
                         f"downsample {config.planner.downsample}", field="mapping.map_size",
                         fix="pick a map_size divisible by planner.downsample")


def load_config(name_or_path: str | Path) -> SGoLAMConfig:
    """Returns the configuration named 'paper' or 'default', or read from a TOML file.

    A file may name a configuration to start from with a top-level `base = "default"` (a named
    configuration, or a TOML path relative to the file); its tables then change only the keys
    they list, which is how an ablation states its one difference.

    Raises:
        InputError: the file is missing, is not TOML, or holds a bad section, key or value.
    """
    path, data = _read_tables(name_or_path, seen=())
    return config_from_dict(data, source=str(path))


def _read_tables(name_or_path: str | Path, seen: tuple[Path, ...]) -> tuple[Path, dict[str, Any]]:
    """Returns the file and its tables, merged over those of its base (if any)."""
    if str(name_or_path) in NAMED_CONFIGS:
        path = CONFIG_DIR / f"{name_or_path}.toml"
    else:
        path = Path(name_or_path)
    if not path.exists():
        raise InputError(str(path), "no such configuration file",
                         fix=f"give a TOML file or one of: {', '.join(NAMED_CONFIGS)}")
    try:
        data = tomllib.loads(read_text_capped(path, fix="save it as UTF-8 TOML", limit=MAX_CONFIG_BYTES))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(str(path), f"not valid TOML: {exc}", fix="check the file's syntax") from exc
    if "base" not in data:
        return path, data
    base = data.pop("base")
    if not isinstance(base, str):
        raise InputError(str(path), f"base must be a string, got {base!r}", field="base",
                         fix=f"name one of {', '.join(NAMED_CONFIGS)} or a TOML file")
    if path.resolve() in seen:
        raise InputError(str(path), "the bases form a cycle", field="base", fix="remove the loop of base keys")
    base_ref = base if base in NAMED_CONFIGS else path.parent / base
    _, merged = _read_tables(base_ref, seen + (path.resolve(),))
    for name, table in data.items():
        if isinstance(table, dict) and isinstance(merged.get(name), dict):
            merged[name] = {**merged[name], **table}
        else:
            merged[name] = table
    return path, merged
