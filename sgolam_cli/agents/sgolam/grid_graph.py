"""The graph every planner searches, and the interface they share (astar, dijkstra, dstar_lite).

The graph: cell (r, c) of a float cost grid; inf means blocked. Each cell links to its 8
neighbours; an edge is blocked when either end is blocked, and a diagonal edge also when either
cell it cuts past is blocked (no corner cutting). An edge costs its length (1 or sqrt 2 cells)
times the mean cost of its two ends, so the graph is undirected. Finite costs must be >= 1: the
octile-distance heuristic is then admissible and consistent.

Goals: a planner takes one goal cell or several; the path then ends at whichever goal is
cheapest to reach. SGoLAM's agent plans to every cell from which it may call FOUND, so the path
stops where the goal is first in reach.

Speed: the grid is stored padded with a blocked border as flat Python lists (no bounds checks,
no numpy scalars in the inner loops), and the same graph is kept as a sparse matrix for the
compiled Dijkstra search (scipy.sparse.csgraph) that settles every vertex at once.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Sequence
from functools import cached_property

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

INF = math.inf
# Exact integer arithmetic: float sums of 1 and sqrt 2 tie-break keys by rounding noise, which
# can end a search early. Cell costs are stored in thousandths, edge lengths in ten-thousandths,
# so an edge costs (c_u + c_v) * length // 2000 ten-thousandths of a cell.
CELL_SCALE = 1000
STRAIGHT, DIAGONAL = 10000, 14142
EXTRA = DIAGONAL - STRAIGHT
UNIT = 10000  # path costs are reported in cells: integer cost / UNIT
Cell = tuple[int, int]


def goal_cells(goal: Cell | Sequence[Cell]) -> list[Cell]:
    """Returns the goal as a non-empty list of cells (one cell or a sequence of cells)."""
    if len(goal) == 2 and all(isinstance(v, (int, np.integer)) for v in goal):
        return [(int(goal[0]), int(goal[1]))]
    cells = [(int(r), int(c)) for r, c in goal]
    if not cells:
        raise ValueError("no goal cell given")
    return cells


class PaddedGrid:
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
        scaled = np.where(np.isfinite(padded), np.rint(padded * CELL_SCALE), 0).astype(np.int64)
        self.scaled, self.blocked = scaled, np.isinf(padded)  # the same grid as arrays
        self._graph: csr_matrix | None = None  # for settled_costs, built on first use
        # After mark(): (vertices, their edge-cost rows before each refresh), oldest first.
        self._journal: list[tuple[np.ndarray, np.ndarray]] | None = None
        self.cost: list[int | float] = scaled.ravel().tolist()
        for index in np.flatnonzero(self.blocked).tolist():
            self.cost[index] = INF
        # (offset, length, corner offsets); corners are 0 for straight edges.
        self.neighbours = (
            (-width, STRAIGHT, 0, 0), (width, STRAIGHT, 0, 0), (-1, STRAIGHT, 0, 0), (1, STRAIGHT, 0, 0),
            (-width - 1, DIAGONAL, -width, -1), (-width + 1, DIAGONAL, -width, 1),
            (width - 1, DIAGONAL, width, -1), (width + 1, DIAGONAL, width, 1),
        )

    @cached_property
    def row_of(self) -> list[int]:
        """Each flat index's padded row (for the heuristics of A* and D* Lite: built on first use)."""
        return np.repeat(np.arange(self.rows + 2), self.width).tolist()

    @cached_property
    def col_of(self) -> list[int]:
        """Each flat index's padded column."""
        return np.tile(np.arange(self.width), self.rows + 2).tolist()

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

    def best_neighbour(self, u: int, value: list[int | float]) -> tuple[int, int | float]:
        """Returns the neighbour v of u with the least edge cost plus value[v], and that sum;
        (-1, inf) when every edge is blocked. The first in the neighbour table wins a tie."""
        best, best_value = -1, INF
        for offset, length, corner_a, corner_b in self.neighbours:
            candidate = self.edge_cost(u, offset, length, corner_a, corner_b) + value[u + offset]
            if candidate < best_value:
                best, best_value = u + offset, candidate
        return best, best_value

    def heuristic(self, a: int, b: int) -> int:
        """The octile distance, in the integer cost unit."""
        dr, dc = abs(self.row_of[a] - self.row_of[b]), abs(self.col_of[a] - self.col_of[b])
        return STRAIGHT * dr + EXTRA * dc if dr > dc else STRAIGHT * dc + EXTRA * dr

    def mark(self, keep: bool = True) -> None:
        """Starts remembering the kept graph's edge costs as they are now, for weights_at_mark
        (keep=False: stops, and forgets). Only the rows that set_costs overwrites are saved."""
        self._journal = [] if keep else None

    def weights_at_mark(self) -> np.ndarray:
        """Returns the kept graph's edge costs as they were at mark(), for settled_costs(weights=...)."""
        weights = self._graph.data.copy()
        rows = weights.reshape(-1, 8)
        for vertices, before in reversed(self._journal):  # the oldest saved row wins
            rows[vertices] = before
        return weights

    def settled_costs(self, goals: frozenset[int], limit: float = INF, weights: np.ndarray | None = None) -> np.ndarray:
        """Returns every vertex's exact path cost to the nearest goal (inf if none), by one
        compiled Dijkstra search over the whole grid (scipy.sparse.csgraph) with this graph's
        integer edge costs: floats holding the integers the Python searches would compute
        (sums below 2**53 are exact in float64).

        The graph is built on the first call and then kept in step by set_costs, so a search
        costs the search alone. With a limit, vertices costlier than it are left at inf (the
        search stops there). With weights (from weights_at_mark), the search runs on the graph
        as it was then."""
        if self._graph is None:
            size = self.scaled.size
            self._heads = np.clip(np.arange(size)[:, None] + np.array([n[0] for n in self.neighbours]), 0, size - 1)
            # Every vertex at once: the inner ones, a contiguous range, are read by slices.
            self._weights = np.full((size, 8), INF)
            inner = slice(self.width + 1, size - self.width - 1)
            self._weights[inner] = self._weights_out(lambda offset: slice(inner.start + offset, inner.stop + offset))
            self._graph = csr_matrix((self._weights.ravel(), self._heads.ravel(), np.arange(0, 8 * size + 1, 8)),
                                     shape=(size, size))
        graph = self._graph
        if weights is not None:
            graph = csr_matrix((weights, graph.indices, graph.indptr), shape=graph.shape)
        return dijkstra(graph, directed=True, indices=sorted(goals), min_only=True,
                        limit=limit if math.isfinite(limit) else np.inf)

    def _edge_weights(self, vertices: np.ndarray) -> np.ndarray:
        """Returns the (k, 8) costs of the edges out of vertices (in self.neighbours' order),
        inf where blocked, as edge_cost computes them."""
        size = self.scaled.size
        weights = np.full((vertices.size, 8), INF)
        inside = (vertices > self.width) & (vertices < size - self.width - 1)  # the border is blocked
        u = vertices[inside]
        weights[inside] = self._weights_out(lambda offset: u + offset)
        return weights

    def _weights_out(self, at: Callable[[int], np.ndarray | slice]) -> np.ndarray:
        """Returns the (k, 8) edge costs out of the k inner vertices that at(0) indexes in the flat
        grid (at(offset): those vertices plus offset, as an index array or a slice)."""
        scaled, blocked = self.scaled.ravel(), self.blocked.ravel()
        here = at(0)
        columns = []
        for offset, length, corner_a, corner_b in self.neighbours:
            ok = ~blocked[here] & ~blocked[at(offset)]
            if corner_a:
                ok &= ~blocked[at(corner_a)] & ~blocked[at(corner_b)]
            columns.append(np.where(ok, (scaled[here] + scaled[at(offset)]) * length // 2000, INF))
        return np.stack(columns, axis=1)

    def _refresh_edges(self, changed: list[int]) -> None:
        """Recomputes the kept graph's edges that touch changed vertices (as ends or corners)."""
        if self._graph is None:
            return
        around = np.array([0] + [n[0] for n in self.neighbours])
        vertices = np.unique((np.array(changed)[:, None] + around).ravel())
        vertices = vertices[(vertices >= 0) & (vertices < self.scaled.size)]
        rows = self._graph.data.reshape(-1, 8)
        if self._journal is not None:
            self._journal.append((vertices, rows[vertices]))
        rows[vertices] = self._edge_weights(vertices)

    def set_costs(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> list[int]:
        """Writes new costs of distinct cells; returns the flat indices whose cost really
        changed, in the order given."""
        rows, cols = np.asarray(rows, np.int64).ravel(), np.asarray(cols, np.int64).ravel()
        costs = np.asarray(costs, dtype=float).ravel()
        bad = ~(costs >= 1.0) | (rows < 0) | (rows >= self.rows) | (cols < 0) | (cols >= self.cols)
        if bad.any():  # the first bad cell names the fault
            k = int(np.argmax(bad))
            if not costs[k] >= 1.0:
                raise ValueError(f"finite costs must be >= 1, got {costs[k]} at {(int(rows[k]), int(cols[k]))}")
            self.index((int(rows[k]), int(cols[k])))  # raises: outside the grid
        flat = (rows + 1) * self.width + cols + 1
        blocked = np.isinf(costs)
        scaled = np.where(blocked, 0, np.rint(np.where(blocked, 0.0, costs) * CELL_SCALE)).astype(np.int64)
        moved = (blocked != self.blocked.ravel()[flat]) | (scaled != self.scaled.ravel()[flat])
        changed = flat[moved].tolist()
        if changed:
            cost = self.cost
            for index, is_blocked, value in zip(changed, blocked[moved].tolist(), scaled[moved].tolist()):
                cost[index] = INF if is_blocked else value
            self.blocked.ravel()[flat[moved]] = blocked[moved]
            self.scaled.ravel()[flat[moved]] = scaled[moved]
            self._refresh_edges(changed)
        return changed


class GridPlanner(ABC):
    """What the navigator asks of a planner: shortest paths on a PaddedGrid from a start that
    moves to fixed goals, kept up to date as cells change cost.

    Args:
        cost: (rows, cols) cell costs, inf = blocked, finite values >= 1.
        start: the robot's (row, col).
        goal: the target (row, col), or a sequence of target cells (the nearest one counts).
    """

    def __init__(self, cost: np.ndarray, start: Cell, goal: Cell | Sequence[Cell]):
        self.grid = PaddedGrid(cost)
        self._start = self.grid.index(start)
        self._goals = frozenset(self.grid.index(cell) for cell in goal_cells(goal))
        self._path: list[int] = []  # the stored path, for planners that keep one
        self.expansions = 0  # vertices expanded over all searches

    @abstractmethod
    def move_start(self, start: Cell) -> None:
        """Moves the robot to any cell; the next compute answers for the new start."""

    @abstractmethod
    def update_cells(self, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray) -> int:
        """Applies new cell costs; returns how many cells really changed."""

    @abstractmethod
    def compute(self) -> bool:
        """Brings the path up to date; returns whether a goal is reachable."""

    @abstractmethod
    def cost_to_goal(self) -> float:
        """Returns the path cost from the start [cells] (after compute), inf if unreachable."""

    def walk(self) -> Iterator[Cell]:
        """Yields the current path's cells, start first, a goal last (after compute)."""
        for u in self._path:
            yield self.grid.cell(u)

    def path(self) -> list[Cell]:
        """Returns the whole current path (after compute); empty if unreachable."""
        return list(self.walk())

    def _trim_path(self, start: int) -> bool:
        """Cuts the stored path to begin at start; returns False (and leaves it) if start is off it."""
        if start not in self._path:
            return False
        self._path = self._path[self._path.index(start):]
        return True
