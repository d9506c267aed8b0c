"""Procedural multi-room houses at Matterport3D scale, by constrained growth on a grid.

Method: R. Lopes, T. Tutenel, R. M. Smelik, K. J. de Kraker, R. Bidarra, "A Constrained Growth
Method for Procedural Floor Plan Generation", GAME-ON 2010; the variant ProcTHOR (M. Deitke et
al., "ProcTHOR: Large-Scale Embodied AI Using Procedural Generation", NeurIPS 2022) uses:

1. an outer footprint on a grid of 0.5 m cells: a rectangle, or an L, T or U made of rectangles;
2. a room program: 4..12 rooms with a type and a target area;
3. one seed cell per room, then rectangular growth, then L-shaped growth, then the leftover
   cells go to a neighbouring room;
4. interior walls on the cell borders between rooms, and doors on a spanning tree of the room
   adjacency graph plus a few extra, so every room is reachable.

With the style switch ``matterport_scale`` (world/style.py) a house is one Matterport3D floor: its
navigable area and room count are drawn from Matterport3D's figures (world/houses/matterport_scale.py),
doors are 0.6 to 0.9 m as in real homes, corridors may be 1 m wide, and some outer corners are cut
off by walls at an angle. Without it (the clean style) not one random draw changes, so a seed gives
the house it always gave.

Everything is drawn from one ``numpy.random.Generator`` seeded once, so a seed fixes the house.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, replace

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.polygon import orient

from sgolam_cli.world.houses.furnish import furnish
from sgolam_cli.world.layout import Door, Layout, Room, Wall
from sgolam_cli.world.houses.matterport_scale import NAVIGABLE_RANGE, draw_floor
from sgolam_cli.world.nav.navigation import navigable_region
from sgolam_cli.world.style import CLEAN, SceneStyle

CELL = 0.5  # grid cell [m]
WALL_THICKNESS = 0.1  # interior walls [m]
DOOR_WIDTH = (0.8, 1.2)  # [m]
DOOR_MARGIN = 0.2  # door edge to the end of the shared wall [m], keeps doors off wall junctions
FLOOR_AREA = (50.0, 300.0)  # free floor of a finished house [m^2]
FOOTPRINT_AREA = (60.0, 320.0)  # drawn before walls and furniture take their share [m^2]
MIN_ROOM_CELLS = 12  # 3 m^2
MAX_ATTEMPTS = 60
# matterport_scale: interior doors are usually 0.7-0.9 m, closets down to 0.6 m (our estimate).
REAL_DOOR_WIDTH = (0.6, 0.9)  # [m]
NAVIGABLE_SHARE = 0.71  # navigable area / footprint of a furnished house (0.71 +- 0.03, 100 seeds)
CHAMFER_LEG = (0.8, 2.0)  # legs of a corner cut off by an angled outer wall [m]
CHAMFER_CLEARANCE = 0.3  # from a cut to the nearest interior wall [m]

FREE, OUTSIDE = -1, -2
_STEPS = ((0, 1), (0, -1), (1, 0), (-1, 0))  # (dy, dx) on the grid owner[y, x]

# Relative target areas (a living room is about four bathrooms).
_AREA_WEIGHT = {
    "living_room": 2.4, "kitchen": 1.2, "dining_room": 1.2, "bedroom": 1.4, "bathroom": 0.55,
    "office": 0.9, "hallway": 0.9, "storage": 0.35, "laundry": 0.45, "garage": 1.8,
    "balcony": 0.6, "other": 0.7,
}
# Rooms beyond the core four, and how often each is drawn.
_EXTRA_ROOMS = {
    "bedroom": 0.32, "bathroom": 0.16, "dining_room": 0.12, "office": 0.1, "storage": 0.08,
    "laundry": 0.07, "other": 0.06, "garage": 0.045, "balcony": 0.045,
}
_SINGLE = ("dining_room", "office", "laundry", "garage", "balcony")  # at most one per house
_ON_FACADE = ("garage", "balcony")  # seeded near the outer wall
# Spanning-tree cost per room type: doors prefer public rooms, so private ones end up leaves.
_DOOR_COST = {"living_room": 0.0, "hallway": 0.0, "kitchen": 0.3, "dining_room": 0.3}
_PUBLIC = ("living_room", "hallway", "kitchen", "dining_room", "office")


@dataclass
class _Plan:
    """One room of the program: its type, target area [cells], corridor width cap [cells]."""

    type: str
    target: int
    max_width: int | None = None


@dataclass(frozen=True)
class _Options:
    """What differs between the clean and the Matterport3D-scale house; defaults are clean."""

    footprint_area: tuple[float, float] = FOOTPRINT_AREA  # drawn uniformly [m^2]
    rooms: int | None = None  # None: drawn from the footprint area
    door_width: tuple[float, float] = DOOR_WIDTH  # [m]
    corridor_cells: tuple[int, int] = (3, 4)  # a corridor's width cap is drawn from these [cells]
    chamfers: bool = False  # cut some outer corners off with angled walls
    navigable_range: tuple[float, float] | None = None  # accept by navigable, not free, area


def generate_house(seed: int, house_id: str, *, style: SceneStyle = CLEAN, furnished: bool = True,
                   max_footprint: float = FOOTPRINT_AREA[1]) -> Layout:
    """Returns a random house; the same seed gives the same layout, byte for byte.

    Args:
        seed: a non-negative integer; every random draw comes from it.
        house_id: the layout's id (it does not change the house).
        style: the scene style the layout carries; its ``matterport_scale`` switch is read here,
            the others by the furnisher and the MJCF writer.
        furnished: add furniture clutter (``furnish.furnish``).
        max_footprint: upper bound of the footprint [m^2], for small houses (CI sets).

    Raises:
        RuntimeError: no valid house within MAX_ATTEMPTS tries (a bug, never seen in practice).
    """
    rng = np.random.default_rng(seed)
    options = None
    for _ in range(MAX_ATTEMPTS):
        # Unusable rooms keep the drawn size (why: redrawing would favour the sizes that fail
        # least); a finished house of the wrong size draws anew.
        options = options or _options(rng, style, max_footprint)
        layout = _attempt(rng, house_id, f"generated: constrained growth, seed {seed}", options)
        if layout is None:
            continue
        layout = replace(layout, style=style)
        if furnished:
            layout = replace(layout, furniture=tuple(furnish(layout, rng)))
        if _accepted(layout, options):
            return layout
        options = None
    raise RuntimeError(f"no valid house for seed {seed} in {MAX_ATTEMPTS} attempts")


def _options(rng: np.random.Generator, style: SceneStyle, max_footprint: float) -> _Options:
    """The clean house (no draws), or a Matterport3D floor's size and room count with real homes'
    doors, corridors and corners."""
    if not style.on("matterport_scale"):
        return _Options((FOOTPRINT_AREA[0], max(FOOTPRINT_AREA[0], min(max_footprint, FOOTPRINT_AREA[1]))))
    target = draw_floor(rng, max_navigable=max_footprint * NAVIGABLE_SHARE)
    footprint = target.navigable_area / NAVIGABLE_SHARE
    return _Options((footprint, footprint), target.rooms, REAL_DOOR_WIDTH, (2, 4), chamfers=True,
                    navigable_range=NAVIGABLE_RANGE)


def _accepted(layout: Layout, options: _Options) -> bool:
    """Whether a finished house has the size its style asks for."""
    if options.navigable_range is None:
        return FLOOR_AREA[0] <= layout.free_floor().area <= FLOOR_AREA[1]
    lo, hi = options.navigable_range
    return lo <= navigable_region(layout.free_floor()).area <= hi


def _attempt(rng: np.random.Generator, house_id: str, source: str, options: _Options) -> Layout | None:
    """One try at a house; None if the rooms came out unusable (too thin, holed, unreachable)."""
    mask = _footprint(rng, rng.uniform(*options.footprint_area))
    plans = _program(rng, int(mask.sum()), options)
    owner = np.where(mask, FREE, OUTSIDE)
    rects = _place_seeds(rng, owner, plans)
    _grow_rectangles(rng, owner, rects, plans)
    _grow_l_shapes(rng, owner, plans)
    _fill_leftovers(owner, plans)
    _absorb_thin_cells(owner)
    if (owner == FREE).any():
        return None
    polygons = [_cells_polygon(owner == i) for i in range(len(plans))]
    if any(p is None or p.area < MIN_ROOM_CELLS * CELL**2 for p in polygons):
        return None
    door_runs = _door_runs(owner, options.door_width)
    pairs = _door_pairs(rng, door_runs, plans)
    if pairs is None:
        return None
    floor = orient(_cells_polygon(mask), 1.0)
    walls = _walls(rng, owner, door_runs, pairs, floor, options.door_width)
    polygons = [orient(poly, 1.0) for poly in polygons]
    if options.chamfers:
        floor, polygons = _chamfer_corners(rng, floor, polygons, walls)
    return Layout(
        id=house_id,
        boundary=tuple(floor.exterior.coords[:-1]),
        rooms=tuple(Room(p.type, tuple(poly.exterior.coords[:-1])) for p, poly in zip(plans, polygons)),
        walls=walls,
        source=source,
    )


# --- 1. footprint and program ---

def _footprint(rng: np.random.Generator, area: float) -> np.ndarray:
    """A boolean cell mask: a rectangle, or an L, T or U; every arm at least 4 cells (2 m) wide."""
    shape = rng.choice(["rect", "L", "T", "U"], p=[0.3, 0.3, 0.2, 0.2])
    cut = 0.0 if shape == "rect" else rng.uniform(0.15, 0.3)  # share of the bounding box removed
    cells = area / CELL**2 / (1.0 - cut)
    w = max(10, round(math.sqrt(cells * rng.uniform(1.0, 1.7))))
    h = max(10, round(cells / w))
    mask = np.ones((h, w), bool)
    if shape == "L":
        cw = round(w * rng.uniform(0.35, 0.6))
        ch = int(np.clip(round(cut * w * h / cw), 4, h - 4))
        mask[h - ch:, w - cw:] = False
    elif shape == "U":
        nw = int(np.clip(round(w * rng.uniform(0.3, 0.45)), 2, w - 8))
        x0 = int(rng.integers(4, w - nw - 4 + 1))
        mask[h - int(np.clip(round(cut * w * h / nw), 3, h - 4)):, x0:x0 + nw] = False
    elif shape == "T":
        sw = int(np.clip(round(w * rng.uniform(0.4, 0.6)), 4, w - 4))
        x0 = int(rng.integers(2, w - sw - 2 + 1))
        depth = int(np.clip(round(cut * w * h / (w - sw)), 3, h - 4))
        mask[:depth, :x0] = False
        mask[:depth, x0 + sw:] = False
    mask = np.rot90(mask, int(rng.integers(4)))
    return np.ascontiguousarray(mask[:, ::-1] if rng.random() < 0.5 else mask)


def _program(rng: np.random.Generator, cells: int, options: _Options) -> list[_Plan]:
    """Room types and target areas; more rooms in bigger houses, as in real ones."""
    area = cells * CELL**2
    fewest = max(4, math.ceil(area / 35))
    n = options.rooms or int(rng.integers(fewest, max(fewest, min(12, int(area // 14))) + 1))
    types = ["living_room", "kitchen", "bedroom", "bathroom"]
    if n >= 6 and rng.random() < 0.5:
        types.append("hallway")
    names, weights = list(_EXTRA_ROOMS), np.array(list(_EXTRA_ROOMS.values()))
    while len(types) < n:
        t = str(rng.choice(names, p=weights / weights.sum()))
        types.append("bedroom" if t in _SINGLE and t in types else t)
    raw = np.array([_AREA_WEIGHT[t] * rng.uniform(0.8, 1.25) for t in types])
    targets = np.maximum(MIN_ROOM_CELLS + 4, np.round(raw / raw.sum() * cells)).astype(int)
    narrowest, widest = options.corridor_cells
    return [_Plan(t, int(a), int(rng.integers(narrowest, widest + 1)) if t == "hallway" else None)
            for t, a in zip(types, targets)]


# --- 2. seeds and growth (Lopes et al. 2010, sections 3.2-3.4) ---

def _place_seeds(rng: np.random.Generator, owner: np.ndarray,
                 plans: list[_Plan]) -> list[list[int]]:
    """One seed cell per room, spread out; corridors central, garages and balconies on the facade.

    Returns each room's rectangle [x0, y0, x1, y1) in cells.
    """
    depth = ndimage.distance_transform_cdt(owner != OUTSIDE, metric="chessboard")
    order = sorted(range(len(plans)), key=lambda i: (plans[i].max_width is None, -plans[i].target))
    seeds: dict[int, tuple[int, int]] = {}
    for i in order:
        free = np.argwhere(owner == FREE)
        candidates = free[rng.choice(len(free), size=min(24, len(free)), replace=False)]
        spread = np.array([min((max(abs(y - sy), abs(x - sx)) for sy, sx in seeds.values()),
                               default=0) for y, x in candidates], float)
        score = spread / math.sqrt(plans[i].target)
        if plans[i].max_width is not None:
            score += depth[candidates[:, 0], candidates[:, 1]] / 4
        elif plans[i].type in _ON_FACADE:
            score -= depth[candidates[:, 0], candidates[:, 1]]
        y, x = candidates[int(np.argmax(score))]
        seeds[i] = (int(y), int(x))
        owner[y, x] = i
    return [[seeds[i][1], seeds[i][0], seeds[i][1] + 1, seeds[i][0] + 1] for i in range(len(plans))]


def _pick_room(rng: np.random.Generator, active: list[int], plans: list[_Plan]) -> int:
    """Bigger rooms grow more often (Lopes et al.: selection proportional to the target size)."""
    weights = np.array([plans[i].target for i in active], float)
    return active[int(rng.choice(len(active), p=weights / weights.sum()))]


def _grow_rectangles(rng: np.random.Generator, owner: np.ndarray, rects: list[list[int]],
                     plans: list[_Plan]) -> None:
    """Grows each room as a rectangle, one full free row or column at a time."""
    h, w = owner.shape
    active = list(range(len(plans)))
    while active:
        i = _pick_room(rng, active, plans)
        x0, y0, x1, y1 = rects[i]
        options = []  # (new area, new rectangle): the largest growth wins
        for new in ([x0, y0, x1 + 1, y1], [x0 - 1, y0, x1, y1], [x0, y0, x1, y1 + 1],
                    [x0, y0 - 1, x1, y1]):
            nx0, ny0, nx1, ny1 = new
            if nx0 < 0 or ny0 < 0 or nx1 > w or ny1 > h:
                continue
            short, long_ = sorted((nx1 - nx0, ny1 - ny0))
            cap = plans[i].max_width
            if (short > cap) if cap is not None else (long_ > 2 * short):
                continue
            strip = owner[ny0:ny1, nx0:nx1] == FREE
            strip[y0 - ny0:y1 - ny0, x0 - nx0:x1 - nx0] = True  # the room's own cells
            if strip.all():
                options.append(((nx1 - nx0) * (ny1 - ny0), new))
        if not options:
            active.remove(i)
            continue
        best = max(gain for gain, _ in options)
        new = [rect for gain, rect in options if gain == best]
        rects[i] = new[int(rng.integers(len(new)))]
        owner[rects[i][1]:rects[i][3], rects[i][0]:rects[i][2]] = i
        if (rects[i][2] - rects[i][0]) * (rects[i][3] - rects[i][1]) >= plans[i].target:
            active.remove(i)


def _grow_l_shapes(rng: np.random.Generator, owner: np.ndarray, plans: list[_Plan]) -> None:
    """Lets rooms still short of their target grow by partial lines, which makes L shapes."""
    active = [i for i, p in enumerate(plans)
              if p.max_width is None and (owner == i).sum() < p.target]
    while active:
        i = _pick_room(rng, active, plans)
        run = _longest_free_run(owner, i)
        if run is None:
            active.remove(i)
            continue
        owner[run] = i
        if (owner == i).sum() >= plans[i].target:
            active.remove(i)


def _longest_free_run(owner: np.ndarray, room: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The longest straight run of free cells along one side of the room, as index arrays."""
    mine = owner == room
    best: tuple[np.ndarray, np.ndarray] | None = None
    for dy, dx in _STEPS:
        ahead = np.zeros_like(mine)  # free cells one step from the room in direction (dy, dx)
        src = mine[max(0, -dy):mine.shape[0] - max(0, dy), max(0, -dx):mine.shape[1] - max(0, dx)]
        ahead[max(0, dy):mine.shape[0] - max(0, -dy), max(0, dx):mine.shape[1] - max(0, -dx)] = src
        ahead &= owner == FREE
        scan = ahead.T if dy == 0 else ahead  # each row of `scan` is one line along that side
        for k in np.flatnonzero(scan.any(axis=1)):
            for start, stop in _runs(scan[k]):
                if best is None or stop - start > len(best[0]):
                    cells, fixed = np.arange(start, stop), np.full(stop - start, k)
                    best = (cells, fixed) if dy == 0 else (fixed, cells)
    return best


def _runs(line: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True in a 1D boolean array, as [start, stop)."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], line.astype(np.int8), [0]))))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist()))


def _fill_leftovers(owner: np.ndarray, plans: list[_Plan]) -> None:
    """Gives every free cell to the neighbouring room it shares most sides with.

    Corridors take leftovers only when no other room borders them, so they stay corridors.
    """
    corridor = {i for i, p in enumerate(plans) if p.max_width is not None}
    progress = True
    while progress:  # each sweep reaches one cell further from the rooms
        progress = False
        for y, x in np.argwhere(owner == FREE):
            room = _best_neighbour(owner, y, x, exclude=FREE, avoid=corridor)
            if room is not None:
                owner[y, x] = room
                progress = True


def _best_neighbour(owner: np.ndarray, y: int, x: int, exclude: int,
                    avoid: set[int] = frozenset()) -> int | None:
    """The room sharing most sides with cell (y, x), other than `exclude`; ties: lowest index."""
    counts: dict[int, int] = defaultdict(int)
    for dy, dx in _STEPS:
        ny, nx = y + dy, x + dx
        if 0 <= ny < owner.shape[0] and 0 <= nx < owner.shape[1] and owner[ny, nx] >= 0:
            counts[int(owner[ny, nx])] += 1
    counts.pop(exclude, None)
    if not counts:
        return None
    return min(counts, key=lambda r: (r in avoid, -counts[r], r))


def _absorb_thin_cells(owner: np.ndarray, rounds: int = 6) -> None:
    """Hands cells in one-cell-wide parts of a room to a neighbour (why: 0.5 m minus walls is too
    narrow to walk or furnish). A cell is thin if no 2x2 block of its room covers it."""
    for _ in range(rounds):
        changed = False
        for room in range(int(owner.max()) + 1):
            mine = owner == room
            block = mine[:-1, :-1] & mine[1:, :-1] & mine[:-1, 1:] & mine[1:, 1:]
            covered = np.zeros_like(mine)
            for dy in (0, 1):
                for dx in (0, 1):
                    covered[dy:dy + block.shape[0], dx:dx + block.shape[1]] |= block
            for y, x in np.argwhere(mine & ~covered):
                other = _best_neighbour(owner, y, x, exclude=room)
                if other is not None:
                    owner[y, x] = other
                    changed = True
        if not changed:
            return


def _cells_polygon(mask: np.ndarray) -> Polygon | None:
    """The union of the mask's cells as one polygon without holes, or None if it is not one."""
    strips = [shapely.box(start * CELL, y * CELL, stop * CELL, (y + 1) * CELL)
              for y in np.flatnonzero(mask.any(axis=1)) for start, stop in _runs(mask[y])]
    if not strips:
        return None
    union = shapely.union_all(strips)  # row strips, not cells: far fewer pieces to merge
    if not isinstance(union, Polygon) or union.interiors:
        return None
    return shapely.simplify(union, 0.0)  # drops the collinear cell corners


# --- 3. walls and doors ---

Run = tuple[str, int, int, int]  # (axis "h" or "v", grid line, first cell, end cell) of a border


def _border_edges(owner: np.ndarray) -> dict[tuple[int, int], list[tuple[str, int, int]]]:
    """Unit cell borders between two different rooms, per room pair: (axis, grid line, cell)."""
    edges: dict[tuple[int, int], list[tuple[str, int, int]]] = defaultdict(list)
    for axis, a, b in (("h", owner[:-1, :], owner[1:, :]), ("v", owner[:, :-1].T, owner[:, 1:].T)):
        lines, cells = np.nonzero((a >= 0) & (b >= 0) & (a != b))
        for line, cell in zip(lines.tolist(), cells.tolist()):
            ra, rb = int(a[line, cell]), int(b[line, cell])
            edges[(min(ra, rb), max(ra, rb))].append((axis, line + 1, cell))
    return edges


def _merge_runs(edges: list[tuple[str, int, int]]) -> list[Run]:
    """Joins unit borders that continue each other into straight runs."""
    by_line: dict[tuple[str, int], list[int]] = defaultdict(list)
    for axis, line, cell in edges:
        by_line[(axis, line)].append(cell)
    runs = []
    for (axis, line), cells in sorted(by_line.items()):
        line_mask = np.zeros(max(cells) + 1, bool)
        line_mask[cells] = True
        runs += [(axis, line, start, stop) for start, stop in _runs(line_mask)]
    return runs


def _door_runs(owner: np.ndarray, door_width: tuple[float, float]) -> dict[tuple[int, int], list[Run]]:
    """The straight shared borders of each adjacent room pair that are long enough for a door."""
    shortest = door_width[0] + 2 * DOOR_MARGIN
    runs = {}
    for pair, edges in sorted(_border_edges(owner).items()):
        fit = [r for r in _merge_runs(edges) if (r[3] - r[2]) * CELL >= shortest]
        if fit:
            runs[pair] = fit
    return runs


def _door_pairs(rng: np.random.Generator, door_runs: dict[tuple[int, int], list[Run]],
                plans: list[_Plan]) -> list[tuple[int, int]] | None:
    """Room pairs that get a door: a cheapest random spanning tree (Kruskal) plus 1 or 2 extra
    doors between public rooms. None if some room cannot be reached at all."""
    def cost(pair: tuple[int, int]) -> float:
        return sum(_DOOR_COST.get(plans[r].type, 1.0) for r in pair) + rng.random()

    parent = list(range(len(plans)))

    def root(r: int) -> int:
        while parent[r] != r:
            parent[r] = parent[parent[r]]
            r = parent[r]
        return r

    tree, spare = [], []
    for pair in sorted(door_runs, key=lambda p: (cost(p), p)):
        ra, rb = root(pair[0]), root(pair[1])
        if ra != rb:
            parent[ra] = rb
            tree.append(pair)
        elif all(plans[r].type in _PUBLIC for r in pair):
            spare.append(pair)
    if len(tree) != len(plans) - 1:
        return None
    return tree + spare[:int(rng.integers(1, 3))]


def _walls(rng: np.random.Generator, owner: np.ndarray,
           door_runs: dict[tuple[int, int], list[Run]], pairs: list[tuple[int, int]],
           floor: Polygon, door_width: tuple[float, float]) -> tuple[Wall, ...]:
    """Interior walls: every room border merged into straight walls, with the chosen doors."""
    all_edges = [e for edges in _border_edges(owner).values() for e in edges]
    door_spans = []  # (axis, grid line, centre [m], width [m])
    for pair in pairs:
        axis, line, start, stop = max(door_runs[pair], key=lambda r: (r[3] - r[2], r))
        length = (stop - start) * CELL
        widest = min(door_width[1], length - 2 * DOOR_MARGIN)
        width = round(float(rng.uniform(door_width[0], widest)), 2)
        lo = start * CELL + DOOR_MARGIN + width / 2
        slack = max(0.0, length - 2 * DOOR_MARGIN - width)  # rounding may take the width a hair past
        center = round(float(rng.uniform(lo, lo + slack)), 2)
        door_spans.append((axis, line, center, width))
    walls = []
    for axis, line, start, stop in _merge_runs(all_edges):
        a, b = np.array([start * CELL, line * CELL]), np.array([stop * CELL, line * CELL])
        if axis == "v":
            a, b = a[::-1], b[::-1]
        # Extend ends that meet other walls by half a thickness, so L corners close; ends on
        # the outer wall stay put.
        ext_a = 0.0 if floor.exterior.distance(Point(a)) < 1e-9 else WALL_THICKNESS / 2
        ext_b = 0.0 if floor.exterior.distance(Point(b)) < 1e-9 else WALL_THICKNESS / 2
        u = (b - a) / np.linalg.norm(b - a)
        a, b = a - u * ext_a, b + u * ext_b
        wall_doors = tuple(Door(round(center - start * CELL + ext_a, 4), width)
                           for d_axis, d_line, center, width in door_spans
                           if (d_axis, d_line) == (axis, line)
                           and start * CELL < center < stop * CELL)
        walls.append(Wall(tuple(a.round(4).tolist()), tuple(b.round(4).tolist()),
                          WALL_THICKNESS, tuple(sorted(wall_doors, key=lambda d: d.center))))
    return tuple(walls)


# --- 4. angled walls (matterport_scale) ---

def _chamfer_corners(rng: np.random.Generator, floor: Polygon, rooms: list[Polygon],
                     walls: tuple[Wall, ...]) -> tuple[Polygon, list[Polygon]]:
    """Cuts 1 to 3 convex right-angled outer corners off with a straight wall at an angle (real
    homes have bay windows and angled entries; grid houses have none). A cut stays inside one room
    and CHAMFER_CLEARANCE away from every interior wall, so walls and doors stay as they are."""
    wall_lines = shapely.union_all([LineString([w.start, w.end]) for w in walls]) if walls else None
    for _ in range(int(rng.integers(1, 4))):
        ring = np.asarray(floor.exterior.coords)[:-1]
        k = int(rng.integers(len(ring)))
        corner, before, after = ring[k], ring[k - 1], ring[(k + 1) % len(ring)]
        legs = rng.uniform(*CHAMFER_LEG, size=2).round(2)
        cut = _corner_triangle(corner, before, after, legs)
        if cut is None or (wall_lines is not None and cut.distance(wall_lines) < CHAMFER_CLEARANCE):
            continue
        owner = [i for i, room in enumerate(rooms) if room.buffer(1e-9).contains(cut)]
        if len(owner) != 1 or rooms[owner[0]].area - cut.area < MIN_ROOM_CELLS * CELL**2:
            continue
        floor = _without(floor, cut)
        rooms[owner[0]] = _without(rooms[owner[0]], cut)
    return floor, rooms


def _corner_triangle(corner: np.ndarray, before: np.ndarray, after: np.ndarray,
                     legs: np.ndarray) -> Polygon | None:
    """The triangle with legs along both edges of a convex right-angled corner (a counter-clockwise
    ring turns left there); None if the corner is another kind or an edge is too short for it."""
    u, v = before - corner, after - corner
    lengths = np.hypot(*u), np.hypot(*v)
    right_angle = abs(float(np.dot(u, v))) < 1e-9 and (u[0] == 0 or u[1] == 0)
    (ax, ay), (bx, by) = corner - before, after - corner
    convex = ax * by - ay * bx > 0
    if not (right_angle and convex) or min(lengths[0] - legs[0], lengths[1] - legs[1]) < CELL:
        return None
    return Polygon([corner, corner + u / lengths[0] * legs[0], corner + v / lengths[1] * legs[1]])


def _without(poly: Polygon, cut: Polygon) -> Polygon:
    """The polygon less a corner triangle, counter-clockwise and without collinear vertices."""
    return orient(shapely.simplify(poly.difference(cut), 0.0), 1.0)
