"""Dijkstra: a full cost-to-goal field, compiled, recomputed only when the path needs it.

E. W. Dijkstra, "A Note on Two Problems in Connexion with Graphs", Numerische Mathematik 1, 1959.
Searched out from the goals, it settles vertices in order of their cost to the nearest goal, so
it yields every vertex's cost at once: a field that the path from any start walks down, as the
challenge entry's wavefront planner did. Here the search is scipy.sparse.csgraph's compiled one
on grid_graph's graph and integer costs, so its costs are those of D* Lite and A*.

A field outlives small changes: it is recomputed at once when a cell on or beside the current
path becomes blocked (the path is broken) or the walk down it fails; after any other cost change
(the path may only have become a little worse than another) at most every refresh_interval
computes. A search reaches only a few times the straight-line cost to the start when that
suffices, as most targets are near.

Speed: that reach (the field's extent) is settled lazily. The search first stops at a smaller
multiple of the straight-line cost, which most paths stay within; it goes on to the full reach
only when that missed the start, or later when a walk starts from a cell it left at inf (then on
the edge costs as they were at the search: the grid journals the rows it overwrites). A walk only
reads cells cheaper than its start, and settled costs do not depend on where a search stops, so
every path is the one the full field gives. For the same reason the first stop is free to
choose: a search again for the same goals (after cost changes) first reaches a little past the
cost that the old field gave the start, which most new paths stay within.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sgolam_cli.agents.sgolam.grid_graph import EXTRA, INF, STRAIGHT, UNIT, Cell, GridPlanner, goal_cells

# A search first reaches this times the straight-line cost, plus 30 free cells of slack.
_LIMIT_FACTOR, _LIMIT_SLACK = 4.0, 30 * STRAIGHT
# The lazy first stop: 1.5 times the straight-line cost plus 5 free cells, which about 80 % of
# the agent's paths stay within (their median is 1.15 times it, on train); fewer vertices settled
# in all than with 1.25 or 2 times, or with the full slack.
_FIRST_FACTOR = 1.5
_FIRST_SLACK = 5 * STRAIGHT
# A search for the same goals (after cost changes) first reaches at least 1.1 times the old
# field's cost at the start plus 5 cells: paths change little, and a first stop that the start
# just misses costs a second search to the full reach (on train: 17 % fewer vertices settled).
_HINT_FACTOR, _HINT_SLACK = 1.1, 5 * STRAIGHT


class Dijkstra(GridPlanner):
    """Shortest paths read off a cost-to-goal field, the planner interface of grid_graph.

    Args:
        cost: (rows, cols) cell costs, inf = blocked, finite values >= 1.
        start: the robot's (row, col).
        goal: the target (row, col), or a sequence of target cells (the nearest one counts).
        refresh_interval: computes between recomputations for changes that leave the path open.
    """

    def __init__(self, cost: np.ndarray, start: Cell, goal: Cell | Sequence[Cell], refresh_interval: int = 10):
        super().__init__(cost, start, goal)
        self._field: np.ndarray | None = None  # cost to the nearest goal per vertex, inf beyond
        self._near_path = np.zeros(len(self.grid.cost), bool)
        self._broken, self._stale, self._since = True, False, 0
        self._refresh_interval = refresh_interval
        self._settled = self._reach = INF  # the field holds every cost up to _settled, of the _reach due
        self.searches = 0

    def move_start(self, start: Cell) -> None:
        """Moves the robot; the path is trimmed if the robot is on it, else walked anew."""
        index = self.grid.index(start)
        if index == self._start:
            return
        self._start = index
        if not self._trim_path(index):
            self._path = []

    def retarget(self, goal: Cell | Sequence[Cell]) -> None:
        """Aims at new goals on the same grid; the next compute searches again."""
        self._goals = frozenset(self.grid.index(cell) for cell in goal_cells(goal))
        self._broken, self._path = True, []
        self._field = None  # the old goals' costs: no hint for the new search's reach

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
        if self._broken or self._field is None or (self._stale and self._since >= self._refresh_interval):
            self._search()
        if not self._path:
            self._path = self._walk_field()
            if not self._path and self._since > 0:  # the field no longer fits the costs
                self._search()
                self._path = self._walk_field()
            self._mark_path()
        return bool(self._path)

    def cost_to_goal(self) -> float:
        """Returns the field's cost from the start [cells] (after compute), inf if unreachable."""
        return float(self._field[self._start]) / UNIT if self._field is not None else INF

    def _search(self) -> None:
        """Searches out from the goals only as far as a few times the straight-line cost to the
        start, and over the whole grid if that did not reach it; settled lazily (the module's
        note): first only to _FIRST_FACTOR times it, or to _HINT_FACTOR times the cost that the
        field of the same goals gave the start, if more."""
        grid = self.grid
        row, col = divmod(self._start, grid.width)
        rows, cols = np.divmod(np.array(sorted(self._goals)), grid.width)
        dr, dc = np.abs(rows - row), np.abs(cols - col)
        straight = float((STRAIGHT * np.maximum(dr, dc) + EXTRA * np.minimum(dr, dc)).min())
        reach = _LIMIT_FACTOR * straight + _LIMIT_SLACK
        first = _FIRST_FACTOR * straight + _FIRST_SLACK
        if self._field is not None and self._field[self._start] < INF:
            first = max(first, _HINT_FACTOR * float(self._field[self._start]) + _HINT_SLACK)
        for limit in sorted({min(first, reach), reach, INF}):
            field = self._settle(limit)
            if field[self._start] < INF:
                break
        self._settled, self._reach = limit, (reach if limit <= reach else INF)
        self.grid.mark(self._settled < self._reach)  # a later _extend searches on these costs
        self.searches += 1
        self._broken, self._stale, self._since = False, False, 0
        self._path = []

    def _settle(self, limit: float, weights: np.ndarray | None = None) -> np.ndarray:
        field = self.grid.settled_costs(self._goals, limit=limit, weights=weights)
        self.expansions += int(np.count_nonzero(np.isfinite(field)))  # the vertices it settled
        self._field = field  # a walk reads only a path's neighbours: no list conversion
        return field

    def _extend(self) -> None:
        """Settles the field on to its due reach, on the costs of its search."""
        self._settle(self._reach, self.grid.weights_at_mark())
        self._settled = self._reach
        self.grid.mark(False)

    def _mark_path(self) -> None:
        self._near_path[:] = False
        if self._path:
            cells = np.array(self._path)
            for offset in [0] + [neighbour[0] for neighbour in self.grid.neighbours]:
                self._near_path[cells + offset] = True

    def _walk_field(self) -> list[int]:
        grid, field = self.grid, self._field
        u = self._start
        if field[u] == INF and self._settled < self._reach:
            self._extend()  # the start lies beyond what was settled so far
            field = self._field
        if field[u] == INF:
            return []
        path = [u]
        while u not in self._goals:
            best, _ = grid.best_neighbour(u, field)
            if best < 0 or field[best] >= field[u]:
                return []  # blocked since the search, or not downhill: never loop
            u = best
            path.append(u)
        return path
