"""D* Lite and A* on an 8-connected cost grid, with the same edge costs.

D* Lite: S. Koenig and M. Likhachev, "D* Lite", AAAI 2002 (the optimized version, Figure 4;
and "Fast Replanning for Navigation in Unknown Terrain", IEEE T-RO 2005). It searches from the
goal towards the robot, keeps g and rhs values, and after cost changes repairs only the locally
inconsistent vertices; the key modifier km lets the start move without reordering the queue.
SGoLAM (Kim et al. 2021) plans with D* (Stentz 1994), which D* Lite supersedes. A* (Hart, Nilsson
and Raphael 1968) is here for the ablation: it replans from scratch.

The graph: cell (r, c) of a float cost grid; inf means blocked. Each cell links to its 8
neighbours; an edge is blocked when either end is blocked, and a diagonal edge also when either
cell it cuts past is blocked (no corner cutting). An edge costs its length (1 or sqrt 2 cells)
times the mean cost of its two ends, so the graph is undirected. Finite costs must be >= 1: the
octile-distance heuristic is then admissible and consistent.

Goals: either planner takes one goal cell or several; the path then ends at whichever goal is
cheapest to reach (D* Lite seeds every goal with rhs = 0, which is the textbook multi-goal form;
A* uses the distance to the goals' enclosing circle as its heuristic). SGoLAM's agent plans to
every cell from which it may call FOUND, so the path stops where the goal is first in reach.

Speed: the grid is stored padded with a blocked border as flat Python lists (no bounds checks,
no numpy scalars in the inner loop), and the priority queue is a heapq with lazy deletion: an
entry is live only while it is the one recorded for its vertex.
"""

from __future__ import annotations

import heapq
import math
import time
from collections.abc import Iterator, Sequence

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

INF = math.inf
# Exact integer arithmetic: float sums of 1 and sqrt 2 tie-break keys by rounding noise, which
# can end ComputeShortestPath early. Cell costs are stored in thousandths, edge lengths in
# ten-thousandths, so an edge costs (c_u + c_v) * length // 2000 ten-thousandths of a cell.
_CELL_SCALE = 1000
_STRAIGHT, _DIAGONAL = 10000, 14142
_EXTRA = _DIAGONAL - _STRAIGHT
_UNIT = 10000  # path costs are reported in cells: integer cost / _UNIT
# FieldPlanner's first try searches up to this times the straight-line cost, plus this slack.
_LIMIT_FACTOR, _LIMIT_SLACK = 4.0, 30 * _STRAIGHT * _CELL_SCALE // 1000
Cell = tuple[int, int]


def _goal_cells(goal: Cell | Sequence[Cell]) -> list[Cell]:
    """Returns the goal as a non-empty list of cells (one cell or a sequence of cells)."""
    if len(goal) == 2 and all(isinstance(v, (int, np.integer)) for v in goal):
        return [(int(goal[0]), int(goal[1]))]
    cells = [(int(r), int(c)) for r, c in goal]
    if not cells:
        raise ValueError("no goal cell given")
    return cells


class _PaddedGrid:
    """The cost grid as a flat list with a blocked one-cell border, and its neighbour table."""

    def __init__(self, cost: np.ndarray):
        cost = np.asarray(cost, dtype=float)
        if cost.ndim != 2:
            raise ValueError(f"cost grid must be 2-D, got shape {cost.shape}")
        finite = cost[np.isfinite(cost)]
        if finite.size and finite.min() < 1.0:
            raise ValueError(f"finite costs must be >= 1 (the heuristic assumes it), got {finite.min()}")
        self.rows, self.cols = cost.shape
        self.width = width = self.cols + 2
        padded = np.full((self.rows + 2, width), INF)
        padded[1:-1, 1:-1] = cost
        scaled = np.where(np.isfinite(padded), np.rint(padded * _CELL_SCALE), 0).astype(np.int64)
        self.scaled, self.blocked = scaled, np.isinf(padded)  # the same grid as arrays
        self._graph: csr_matrix | None = None  # for settled_costs, built on first use
        self.cost: list[int | float] = [INF if blocked else value for blocked, value in
                                  zip(np.isinf(padded).ravel().tolist(), scaled.ravel().tolist())]
        self.row_of = np.repeat(np.arange(self.rows + 2), width).tolist()
        self.col_of = np.tile(np.arange(width), self.rows + 2).tolist()
        # (offset, length, corner offsets); corners are 0 for straight edges.
        self.neighbours = (
            (-width, _STRAIGHT, 0, 0), (width, _STRAIGHT, 0, 0), (-1, _STRAIGHT, 0, 0), (1, _STRAIGHT, 0, 0),
            (-width - 1, _DIAGONAL, -width, -1), (-width + 1, _DIAGONAL, -width, 1),
            (width - 1, _DIAGONAL, width, -1), (width + 1, _DIAGONAL, width, 1),
        )

    def index(self, cell: Cell) -> int:
        row, col = cell
        if not (0 <= row < self.rows and 0 <= col < self.cols):
            raise ValueError(f"cell {cell} is outside the {self.rows} x {self.cols} grid")
        return (row + 1) * self.width + col + 1

    def interior(self, index: int) -> bool:
        row, col = divmod(index, self.width)
        return 1 <= row <= self.rows and 1 <= col <= self.cols

    def cell(self, index: int) -> Cell:
        row, col = divmod(index, self.width)
        return row - 1, col - 1

    def edge_cost(self, u: int, offset: int, length: int, corner_a: int, corner_b: int) -> int | float:
        cost = self.cost
        cu, cv = cost[u], cost[u + offset]
        if cu == INF or cv == INF or (corner_a and (cost[u + corner_a] == INF or cost[u + corner_b] == INF)):
            return INF
        return (cu + cv) * length // 2000

    def settled_costs(self, goals: frozenset[int], as_floats: bool = False, limit: float = INF) -> list[int | float]:
        """Returns every vertex's exact path cost to the nearest goal (inf if none), by one
        compiled Dijkstra search over the whole grid (scipy.sparse.csgraph) with this graph's
        integer edge costs, so the values equal what the Python searches would compute (as
        ints, or as floats holding the same integers, which is quicker).

        The graph is built on the first call and then kept in step by set_costs, so a search
        costs the search alone. With a limit, vertices costlier than it are left at inf (the
        search stops there)."""
        if self._graph is None:
            size = self.scaled.size
            self._heads = np.clip(np.arange(size)[:, None] + np.array([n[0] for n in self.neighbours]), 0, size - 1)
            self._weights = self._edge_weights(np.arange(size))
            self._graph = csr_matrix((self._weights.ravel(), self._heads.ravel(), np.arange(0, 8 * size + 1, 8)),
                                     shape=(size, size))
        distances = dijkstra(self._graph, directed=True, indices=sorted(goals), min_only=True,
                             limit=limit if math.isfinite(limit) else np.inf)
        if as_floats:  # sums of integers below 2**53: exact in float64
            return distances.tolist()
        reached = np.isfinite(distances)
        values: list[int | float] = [INF] * distances.size
        for index, value in zip(np.flatnonzero(reached).tolist(), np.rint(distances[reached]).astype(np.int64).tolist()):
            values[index] = value
        return values

    def _edge_weights(self, vertices: np.ndarray) -> np.ndarray:
        """Returns the (k, 8) costs of the edges out of vertices (in self.neighbours' order),
        inf where blocked, as edge_cost computes them."""
        size = self.scaled.size
        scaled, blocked = self.scaled.ravel(), self.blocked.ravel()
        weights = np.full((vertices.size, 8), INF)
        inside = (vertices > self.width) & (vertices < size - self.width - 1)  # the border is blocked
        u = vertices[inside]
        columns = []
        for offset, length, corner_a, corner_b in self.neighbours:
            ok = ~blocked[u] & ~blocked[u + offset]
            if corner_a:
                ok &= ~blocked[u + corner_a] & ~blocked[u + corner_b]
            columns.append(np.where(ok, (scaled[u] + scaled[u + offset]) * length // 2000, INF))
        weights[inside] = np.stack(columns, axis=1)
        return weights

    def _refresh_edges(self, changed: list[int]) -> None:
        """Recomputes the kept graph's edges that touch changed vertices (as ends or corners)."""
        if self._graph is None:
            return
        around = np.array([0] + [n[0] for n in self.neighbours])
        vertices = np.unique((np.array(changed)[:, None] + around).ravel())
        vertices = vertices[(vertices >= 0) & (vertices < self.scaled.size)]
        self._graph.data.reshape(-1, 8)[vertices] = self._edge_weights(vertices)

    def heuristic(self, a: int, b: int) -> int:
        """The octile distance, in the integer cost unit."""
        dr, dc = abs(self.row_of[a] - self.row_of[b]), abs(self.col_of[a] - self.col_of[b])
        return _STRAIGHT * dr + _EXTRA * dc if dr > dc else _STRAIGHT * dc + _EXTRA * dr

    def set_costs(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> list[int]:
        """Writes new costs; returns the flat indices whose cost really changed."""
        changed = []
        cost = self.cost
        for row, col, value in zip(np.asarray(rows).tolist(), np.asarray(cols).tolist(),
                                   np.asarray(costs, dtype=float).tolist()):
            if value < 1.0:
                raise ValueError(f"finite costs must be >= 1, got {value} at {(row, col)}")
            index = self.index((row, col))
            value = INF if value == INF else int(round(value * _CELL_SCALE))
            if cost[index] != value:
                cost[index] = value
                changed.append(index)
        if changed:  # keep the array copy in step, for settled_costs
            flat = np.array(changed)
            values = np.array([cost[i] for i in changed], dtype=float)
            self.blocked.ravel()[flat] = np.isinf(values)
            self.scaled.ravel()[flat] = np.where(np.isinf(values), 0, values).astype(np.int64)
            self._refresh_edges(changed)
        return changed


class DStarLite:
    """Incremental shortest paths from a moving start to fixed goals (Koenig and Likhachev 2002).

    Args:
        cost: (rows, cols) cell costs, inf = blocked, finite values >= 1.
        start: the robot's (row, col).
        goal: the target (row, col), or a sequence of target cells (the nearest one counts).
        settle: start from every vertex's exact cost, found by one compiled Dijkstra search
            (g = rhs everywhere, an empty queue: a consistent state, so D* Lite's invariants
            hold and later changes are repaired incrementally as usual), instead of the first
            ComputeShortestPath in Python; the same path costs, a fraction of the time.
    """

    def __init__(self, cost: np.ndarray, start: Cell, goal: Cell | Sequence[Cell], settle: bool = False):
        self.grid = grid = _PaddedGrid(cost)
        size = len(grid.cost)
        self._queued: dict[int, list] = {}  # vertex -> its live heap entry [k1, k2, vertex]
        self._heap: list[list] = []
        self._km = 0
        self._start = grid.index(start)
        self._goals = frozenset(grid.index(cell) for cell in _goal_cells(goal))
        self.expansions = 0
        if settle:
            self._g = grid.settled_costs(self._goals)
            self._rhs = list(self._g)
            return
        self._g = [INF] * size
        self._rhs = [INF] * size
        for index in self._goals:
            self._rhs[index] = 0
            self._push(index, grid.heuristic(self._start, index), 0)

    def _push(self, vertex: int, k1: float, k2: float) -> None:
        entry = [k1, k2, vertex]
        self._queued[vertex] = entry
        heapq.heappush(self._heap, entry)

    def _update_vertex(self, u: int) -> None:
        g, rhs = self._g[u], self._rhs[u]
        if g != rhs:
            low = g if g < rhs else rhs
            k1 = low + self.grid.heuristic(self._start, u) + self._km
            entry = self._queued.get(u)
            if entry is None or entry[0] != k1 or entry[1] != low:
                self._push(u, k1, low)
        else:
            self._queued.pop(u, None)

    def _best_successor_value(self, u: int) -> float:
        grid, g = self.grid, self._g
        best = INF
        for offset, length, corner_a, corner_b in grid.neighbours:
            value = grid.edge_cost(u, offset, length, corner_a, corner_b) + g[u + offset]
            if value < best:
                best = value
        return best

    def move_start(self, start: Cell) -> None:
        """Moves the robot to any cell; the next compute answers for the new start.

        km grows by h(old start, new start) at once (the paper defers it to the next cost
        change; adding it now keeps every queued key a lower bound, also for a start that jumps).
        """
        index = self.grid.index(start)
        self._km += self.grid.heuristic(self._start, index)
        self._start = index

    def update_cells(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> int:
        """Applies new cell costs; returns how many cells really changed.

        A changed cell alters the edges of itself and its 8 neighbours (diagonals cutting past it
        included), so those vertices' rhs values are recomputed.
        """
        changed = self.grid.set_costs(rows, cols, costs)
        affected = set(changed)
        for x in changed:
            for offset, _, _, _ in self.grid.neighbours:
                affected.add(x + offset)
        rhs, goals, interior = self._rhs, self._goals, self.grid.interior
        for u in affected:
            if not interior(u):
                continue  # the padding stays blocked
            if u not in goals:
                rhs[u] = self._best_successor_value(u)
            self._update_vertex(u)
        return len(changed)

    def compute(self) -> bool:
        """Repairs the shortest paths (ComputeShortestPath); returns whether the goal is reachable."""
        if len(self._heap) > 4 * len(self._queued) + 1024:
            # Mostly stale entries after many updates: keep only the live ones.
            self._heap = list(self._queued.values())
            heapq.heapify(self._heap)
        grid, g, rhs, heap, queued = self.grid, self._g, self._rhs, self._heap, self._queued
        cost, neighbours, heuristic = grid.cost, grid.neighbours, grid.heuristic
        start, goals, km = self._start, self._goals, self._km
        row_of, col_of = grid.row_of, grid.col_of
        start_row, start_col = row_of[start], col_of[start]
        while True:
            while heap and queued.get(heap[0][2]) is not heap[0]:
                heapq.heappop(heap)  # a stale entry: lazy deletion
            g_start, rhs_start = g[start], rhs[start]
            low_start = g_start if g_start < rhs_start else rhs_start
            if not heap:
                break
            top = heap[0]
            k1, k2, u = top
            if not ((k1, k2) < (low_start + km, low_start) or rhs_start > g_start):
                break
            self.expansions += 1
            g_u, rhs_u = g[u], rhs[u]
            low = g_u if g_u < rhs_u else rhs_u
            new_k1 = low + heuristic(start, u) + km
            if (k1, k2) < (new_k1, low):
                heapq.heapreplace(heap, entry := [new_k1, low, u])
                queued[u] = entry
            elif g_u > rhs_u:
                g[u] = rhs_u
                heapq.heappop(heap)
                del queued[u]
                cu = cost[u]
                if cu == INF:
                    continue  # only a blocked goal: it has no edges
                for offset, length, corner_a, corner_b in neighbours:
                    s = u + offset
                    cs = cost[s]
                    if cs == INF or s in goals:
                        continue
                    if corner_a and (cost[u + corner_a] == INF or cost[u + corner_b] == INF):
                        continue
                    value = (cu + cs) * length // 2000 + rhs_u
                    if value < rhs[s]:
                        rhs[s] = value
                        # UpdateVertex(s), inlined: this loop is most of the work.
                        g_s = g[s]
                        if g_s != value:
                            low = value if value < g_s else g_s
                            dr, dc = abs(row_of[s] - start_row), abs(col_of[s] - start_col)
                            h = _STRAIGHT * dr + _EXTRA * dc if dr > dc else _STRAIGHT * dc + _EXTRA * dr
                            entry = [low + h + km, low, s]
                            queued[s] = entry
                            heapq.heappush(heap, entry)
                        else:
                            queued.pop(s, None)
            else:
                g_old = g_u
                g[u] = INF
                for offset, length, corner_a, corner_b in neighbours:
                    s = u + offset
                    if cost[s] == INF or s in goals:
                        continue  # a blocked vertex's rhs is inf whatever g(u) is
                    if rhs[s] == grid.edge_cost(u, offset, length, corner_a, corner_b) + g_old:
                        rhs[s] = self._best_successor_value(s)
                    self._update_vertex(s)
                self._update_vertex(u)
        return rhs[start] < INF

    def cost_to_goal(self) -> float:
        """Returns the path cost from the start [cells] (after compute), inf if unreachable."""
        return self._rhs[self._start] / _UNIT

    def walk(self) -> Iterator[Cell]:
        """Yields the cells of the current shortest path, start first, a goal last (after compute).

        Each step goes to the neighbour minimising edge cost plus g, as D* Lite moves the robot.
        """
        grid, g = self.grid, self._g
        u = self._start
        if self._rhs[u] == INF:
            return
        yield grid.cell(u)
        for _ in range(len(g)):
            if u in self._goals:
                return
            best, best_value = -1, INF
            for offset, length, corner_a, corner_b in grid.neighbours:
                value = grid.edge_cost(u, offset, length, corner_a, corner_b) + g[u + offset]
                if value < best_value:
                    best, best_value = u + offset, value
            if best < 0:
                return
            u = best
            yield grid.cell(u)

    def path(self) -> list[Cell]:
        """Returns the whole current path (after compute); empty if unreachable."""
        return list(self.walk())


class AStar:
    """A* with the same graph and interface as DStarLite; replans from scratch when needed.

    It searches again when any cell changed cost or the start left the stored path, as the
    challenge entry replanned every step; so its paths are always optimal, at full cost.

    Args:
        cost: (rows, cols) cell costs, inf = blocked, finite values >= 1.
        start: the robot's (row, col).
        goal: the target (row, col), or a sequence of target cells (the nearest one counts).
    """

    def __init__(self, cost: np.ndarray, start: Cell, goal: Cell | Sequence[Cell]):
        self.grid = grid = _PaddedGrid(cost)
        self._start = grid.index(start)
        cells = _goal_cells(goal)
        self._goals = frozenset(grid.index(cell) for cell in cells)
        self._single_goal = next(iter(self._goals)) if len(self._goals) == 1 else None
        # The goals' enclosing circle (centroid, farthest goal) for the multi-goal heuristic.
        rows, cols = np.array(cells, float).T + 1.0
        self._centre = (float(rows.mean()), float(cols.mean()))
        self._radius = float(np.hypot(rows - self._centre[0], cols - self._centre[1]).max())
        self._path: list[int] = []
        self._cost = INF
        self._dirty = True
        self.expansions = 0

    def move_start(self, start: Cell) -> None:
        """Moves the robot; the stored path is trimmed if the robot is on it."""
        index = self.grid.index(start)
        if index == self._start:
            return
        self._start = index
        if index in self._path:
            self._path = self._path[self._path.index(index):]
            self._cost = self._path_cost(self._path)
        else:
            self._dirty = True

    def update_cells(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> int:
        """Applies new cell costs; returns how many cells really changed."""
        changed = self.grid.set_costs(rows, cols, costs)
        if changed:
            self._dirty = True
        return len(changed)

    def compute(self) -> bool:
        """Searches if needed; returns whether the goal is reachable."""
        if self._dirty:
            self._path, self._cost = self._search()
            self._dirty = False
        return self._cost < INF

    def _path_cost(self, path: list[int]) -> float:
        total = 0
        grid = self.grid
        for u, v in zip(path, path[1:]):
            for offset, length, corner_a, corner_b in grid.neighbours:
                if u + offset == v:
                    total += grid.edge_cost(u, offset, length, corner_a, corner_b)
        return total

    def _heuristic(self, u: int) -> int:
        """A lower bound on the cost from u to the nearest goal, in the integer cost unit."""
        if self._single_goal is not None:
            return self.grid.heuristic(u, self._single_goal)
        grid = self.grid
        gap = math.hypot(grid.row_of[u] - self._centre[0], grid.col_of[u] - self._centre[1]) - self._radius
        # Straight steps cost _STRAIGHT per cell and diagonals just under sqrt 2 of it: scale down.
        return int(gap * _STRAIGHT * 0.9999) if gap > 0 else 0

    def _search(self) -> tuple[list[int], float]:
        grid = self.grid
        cost, neighbours, heuristic = grid.cost, grid.neighbours, self._heuristic
        start, goals = self._start, self._goals
        if cost[start] == INF or all(cost[goal] == INF for goal in goals):
            return [], INF
        g = {start: 0}
        parent = {start: start}
        heap = [(heuristic(start), 0, start)]
        closed = set()
        while heap:
            _, g_u, u = heapq.heappop(heap)
            if u in closed:
                continue
            closed.add(u)
            self.expansions += 1
            if u in goals:
                path = [u]
                while u != start:
                    u = parent[u]
                    path.append(u)
                return path[::-1], g_u
            cu = cost[u]
            for offset, length, corner_a, corner_b in neighbours:
                v = u + offset
                cv = cost[v]
                if cv == INF or v in closed:
                    continue
                if corner_a and (cost[u + corner_a] == INF or cost[u + corner_b] == INF):
                    continue
                g_v = g_u + (cu + cv) * length // 2000
                if g_v < g.get(v, INF):
                    g[v] = g_v
                    parent[v] = u
                    heapq.heappush(heap, (g_v + heuristic(v), g_v, v))
        return [], INF

    def cost_to_goal(self) -> float:
        """Returns the path cost from the start [cells] (after compute), inf if unreachable."""
        return self._cost / _UNIT

    def walk(self) -> Iterator[Cell]:
        """Yields the stored path's cells, start first."""
        for u in self._path:
            yield self.grid.cell(u)

    def path(self) -> list[Cell]:
        """Returns the whole stored path; empty if unreachable."""
        return list(self.walk())


class FieldPlanner:
    """Shortest paths read off a full cost-to-goal field that is recomputed only when needed.

    The field is one compiled Dijkstra search from the goals (scipy.sparse.csgraph, the graph and
    integer costs of the other planners), so the path from any start is a walk down it. It is
    recomputed at once when a cell on or beside the current path becomes blocked (the path is
    broken) or the walk down it fails; after any other cost change (the path may only have
    become a little worse than another) at most every refresh_interval computes. The same
    interface as DStarLite and AStar.

    Args:
        cost: (rows, cols) cell costs, inf = blocked, finite values >= 1.
        start: the robot's (row, col).
        goal: the target (row, col), or a sequence of target cells (the nearest one counts).
        refresh_interval: computes between recomputations for changes that leave the path open.
    """

    def __init__(self, cost: np.ndarray, start: Cell, goal: Cell | Sequence[Cell], refresh_interval: int = 10):
        self.grid = grid = _PaddedGrid(cost)
        self._start = grid.index(start)
        self._goals = frozenset(grid.index(cell) for cell in _goal_cells(goal))
        self._field: list[float] = []
        self._path: list[int] = []
        self._near_path = np.zeros(len(grid.cost), bool)
        self._broken, self._stale, self._since = True, False, 0
        self._refresh_interval = refresh_interval
        self.expansions = 0  # vertices reached over all searches
        self.searches = 0

    def move_start(self, start: Cell) -> None:
        """Moves the robot; the path is trimmed if the robot is on it, else walked anew."""
        index = self.grid.index(start)
        if index == self._start:
            return
        self._start = index
        if index in self._path:
            self._path = self._path[self._path.index(index):]
        else:
            self._path = []

    def retarget(self, goal: Cell | Sequence[Cell]) -> None:
        """Aims at new goals on the same grid; the next compute searches again."""
        self._goals = frozenset(self.grid.index(cell) for cell in _goal_cells(goal))
        self._broken, self._path = True, []

    def update_cells(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> int:
        """Applies new cell costs; returns how many cells really changed."""
        changed = self.grid.set_costs(rows, cols, costs)
        if changed:
            cost = self.grid.cost
            if any(cost[index] == INF for index in np.array(changed)[self._near_path[np.array(changed)]].tolist()):
                self._broken = True
            else:
                self._stale = True
        return len(changed)

    def compute(self) -> bool:
        """Recomputes the field if needed and walks the path; returns whether a goal is reachable."""
        self._since += 1
        if self._broken or not self._field or (self._stale and self._since >= self._refresh_interval):
            self._search()
        if not self._path:
            self._path = self._walk_field()
            if not self._path and self._since > 0:  # the field no longer fits the costs
                self._search()
                self._path = self._walk_field()
            self._mark_path()
        return bool(self._path)

    def _search(self) -> None:
        """Searches out from the goals only as far as a few times the straight-line cost to the
        start (most targets are near), and over the whole grid if that did not reach it."""
        grid = self.grid
        row, col = divmod(self._start, grid.width)
        rows, cols = np.divmod(np.array(sorted(self._goals)), grid.width)
        dr, dc = np.abs(rows - row), np.abs(cols - col)
        straight = float((_STRAIGHT * np.maximum(dr, dc) + _EXTRA * np.minimum(dr, dc)).min())
        limit = _LIMIT_FACTOR * straight + _LIMIT_SLACK
        self._field = grid.settled_costs(self._goals, as_floats=True, limit=limit)
        if self._field[self._start] == INF:
            self._field = grid.settled_costs(self._goals, as_floats=True)
        self.searches += 1
        self._broken, self._stale, self._since = False, False, 0
        self._path = []

    def _mark_path(self) -> None:
        self._near_path[:] = False
        if self._path:
            width = self.grid.width
            cells = np.array(self._path)
            for offset in (0, -1, 1, -width, width, -width - 1, -width + 1, width - 1, width + 1):
                self._near_path[cells + offset] = True

    def _walk_field(self) -> list[int]:
        grid, field = self.grid, self._field
        u = self._start
        if field[u] == INF:
            return []
        path = [u]
        while u not in self._goals:
            best, best_value = -1, INF
            for offset, length, corner_a, corner_b in grid.neighbours:
                value = grid.edge_cost(u, offset, length, corner_a, corner_b) + field[u + offset]
                if value < best_value:
                    best, best_value = u + offset, value
            if best < 0 or field[best] >= field[u]:
                return []  # blocked since the search, or not downhill: never loop
            u = best
            path.append(u)
        return path

    def cost_to_goal(self) -> float:
        """Returns the field's cost from the start [cells] (after compute), inf if unreachable."""
        return self._field[self._start] / _UNIT if self._field else INF

    def walk(self) -> Iterator[Cell]:
        """Yields the current path's cells, start first (after compute)."""
        for u in self._path:
            yield self.grid.cell(u)

    def path(self) -> list[Cell]:
        """Returns the whole current path; empty if unreachable."""
        return list(self.walk())


PLANNERS = {"dstar_lite": DStarLite, "astar": AStar, "dijkstra": FieldPlanner}


def house_grid(size: int, seed: int = 0) -> np.ndarray:
    """Returns a (size, size) cost grid like a house: rooms of 20 to 40 cells with 4-cell doors.

    For benchmarks and tests; free cells cost 1, walls inf.
    """
    rng = np.random.default_rng(seed)
    grid = np.ones((size, size))
    grid[[0, -1], :] = INF
    grid[:, [0, -1]] = INF
    for axis in (0, 1):
        position = int(rng.integers(20, 40))
        while position < size - 10:
            line = np.full(size, INF)
            for door in range(int(rng.integers(10, 30)), size - 5, int(rng.integers(25, 45))):
                line[door:door + 4] = 1.0
            if axis == 0:
                grid[position, :] = np.where(np.isinf(line), INF, grid[position, :])
            else:
                grid[:, position] = np.where(np.isinf(line), INF, grid[:, position])
            position += int(rng.integers(20, 40))
    return grid


def benchmark(size: int = 275, seed: int = 0, repeats: int = 3) -> dict[str, float]:
    """Times D* Lite on a house-like grid, corner to corner, against planning from scratch.

    Two changes are repaired: an obstacle across the path 5 cells ahead of the robot (what a
    robot's sensor usually reveals) and a doorway on the path closed (the expensive case: every
    vertex that routed through it must be raised). Each is compared with a new D* Lite and
    with A* on the changed grid.

    Returns:
        wall times, best of repeats [s]: first_plan_s, near_replan_s, door_replan_s,
        scratch_dstar_s, scratch_astar_s (both after the door change); expansions:
        first_expansions, near_replan_expansions, door_replan_expansions,
        scratch_astar_expansions; path costs [cells]: path_cost, door_cost.
    """
    grid = house_grid(size, seed)
    free = np.argwhere(np.isfinite(grid))
    start, goal = tuple(int(v) for v in free[0]), tuple(int(v) for v in free[-1])
    timings = dict.fromkeys(("first_plan_s", "near_replan_s", "door_replan_s", "scratch_dstar_s",
                             "scratch_astar_s"), INF)
    counts: dict[str, float] = {}

    def timed(name: str, action) -> None:
        tic = time.perf_counter()
        action()
        timings[name] = min(timings[name], time.perf_counter() - tic)

    for _ in range(repeats):
        planner = DStarLite(grid, start, goal)
        timed("first_plan_s", planner.compute)
        counts["first_expansions"] = planner.expansions
        counts["path_cost"] = planner.cost_to_goal()
        path = planner.path()
        near = _across_path(grid, path, 5)
        before = planner.expansions
        planner.update_cells(*np.array(near).T, np.full(len(near), INF))
        timed("near_replan_s", planner.compute)
        counts["near_replan_expansions"] = planner.expansions - before
        planner.update_cells(*np.array(near).T, np.ones(len(near)))  # open it again
        planner.compute()
        door = _doorway_on_path(grid, path)
        changed = grid.copy()
        changed[tuple(np.array(door).T)] = INF
        before = planner.expansions
        planner.update_cells(*np.array(door).T, np.full(len(door), INF))
        timed("door_replan_s", planner.compute)
        counts["door_replan_expansions"] = planner.expansions - before
        counts["door_cost"] = planner.cost_to_goal()
        timed("scratch_dstar_s", DStarLite(changed, start, goal).compute)
        astar = AStar(changed, start, goal)
        timed("scratch_astar_s", astar.compute)
        counts["scratch_astar_expansions"] = astar.expansions
    return timings | counts


def _across_path(grid: np.ndarray, path: list[Cell], ahead: int) -> list[Cell]:
    """Returns free cells of a 3-cell wall across the path, ahead cells from its start."""
    (r0, c0), (r1, c1) = path[ahead - 1], path[ahead]
    dr, dc = r1 - r0, c1 - c0
    across = [(r1 + k * dc, c1 - k * dr) for k in (-1, 0, 1)]  # perpendicular to the step
    return [(r, c) for r, c in across if 0 <= r < grid.shape[0] and 0 <= c < grid.shape[1]
            and np.isfinite(grid[r, c])]


def _doorway_on_path(grid: np.ndarray, path: list[Cell]) -> list[Cell]:
    """Returns the cells of a doorway that the path crosses (path cells beside two wall cells)."""
    walls = np.isinf(grid)
    for row, col in path[len(path) // 3:]:
        if walls[row - 1, col] and walls[row + 1, col]:
            return [(row, c) for c in range(col - 4, col + 5) if not walls[row, c]]
        if walls[row, col - 1] and walls[row, col + 1]:
            return [(r, col) for r in range(row - 4, row + 5) if not walls[r, col]]
    return [path[len(path) // 2]]
