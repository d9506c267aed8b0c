"""D* Lite, A* and the Dijkstra field planner against an independent shortest path (scipy's
Dijkstra on the same graph, built here cell by cell)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from sgolam_house_grid import far_corners, house_grid

from sgolam_cli.agents.sgolam import dijkstra as dijkstra_module
from sgolam_cli.agents.sgolam.astar import AStar
from sgolam_cli.agents.sgolam.dijkstra import Dijkstra
from sgolam_cli.agents.sgolam.dstar_lite import DStarLite
from sgolam_cli.agents.sgolam.grid_graph import PaddedGrid

SETTLED_DSTAR = functools.partial(DStarLite, settle=True)
EAGER_DIJKSTRA = functools.partial(Dijkstra, refresh_interval=1)  # recomputes after any change
PLANNERS = [DStarLite, AStar, SETTLED_DSTAR, EAGER_DIJKSTRA]
PLANNER_IDS = ["dstar_lite", "astar", "dstar_lite_settled", "dijkstra_eager"]
TOLERANCE = 2e-4  # integer edge costs: sqrt 2 is 1.4142, floored per edge


def reference(cost: np.ndarray, goal: tuple[int, int]) -> np.ndarray:
    """Returns every cell's shortest path cost to goal: 8 neighbours, no corner cutting, an edge
    costing its length times the mean of its ends' costs."""
    rows, cols = cost.shape
    index = np.arange(rows * cols).reshape(rows, cols)
    open_ = np.isfinite(cost)
    sources, targets, weights = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        for r in range(rows - dr):
            for c in range(cols):
                r2, c2 = r + dr, c + dc
                if not (0 <= c2 < cols) or not (open_[r, c] and open_[r2, c2]):
                    continue
                if dr and dc and not (open_[r2, c] and open_[r, c2]):
                    continue
                sources.append(index[r, c])
                targets.append(index[r2, c2])
                weights.append(math.hypot(dr, dc) * (cost[r, c] + cost[r2, c2]) / 2)
    graph = coo_matrix((weights, (sources, targets)), shape=(rows * cols, rows * cols)).tocsr()
    return dijkstra(graph, directed=False, indices=int(index[goal])).reshape(rows, cols)


def random_grid(rng: np.random.Generator) -> np.ndarray:
    rows, cols = rng.integers(4, 20, 2)
    return np.where(rng.random((rows, cols)) < 0.3, np.inf, 1 + rng.integers(0, 3, (rows, cols)) * 0.5)


def random_open_cell(rng: np.random.Generator, cost: np.ndarray) -> tuple[int, int]:
    cells = np.argwhere(np.isfinite(cost))
    row, col = cells[rng.integers(len(cells))]
    return int(row), int(col)


def random_problem(rng: np.random.Generator) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """Returns a random grid, a start and a goal (both open)."""
    cost = random_grid(rng)
    return cost, random_open_cell(rng, cost), random_open_cell(rng, cost)


def assert_valid_path(path: list[tuple[int, int]], cost: np.ndarray, expected: float) -> None:
    total = 0.0
    for (r1, c1), (r2, c2) in zip(path, path[1:]):
        assert max(abs(r1 - r2), abs(c1 - c2)) == 1
        assert np.isfinite(cost[r2, c2])
        if r1 != r2 and c1 != c2:
            assert np.isfinite(cost[r1, c2]) and np.isfinite(cost[r2, c1])  # no corner cutting
        total += math.hypot(r2 - r1, c2 - c1) * (cost[r1, c1] + cost[r2, c2]) / 2
    assert total == pytest.approx(expected, rel=TOLERANCE)


def agrees(value: float, truth: float) -> bool:
    return (math.isinf(value) and math.isinf(truth)) or value == pytest.approx(truth, rel=TOLERANCE)


def assert_first_plan(search, cost: np.ndarray, start: tuple[int, int], goals: list[tuple[int, int]],
                      truth: float) -> None:
    """Checks a new planner's first plan against the reference cost truth."""
    reachable = search.compute()
    assert reachable == math.isfinite(truth)
    assert agrees(search.cost_to_goal(), truth)
    if reachable:
        path = search.path()
        assert path[0] == start and path[-1] in goals
        assert_valid_path(path, cost, truth)
    else:
        assert search.path() == []


@pytest.mark.parametrize("planner", PLANNERS, ids=PLANNER_IDS)
def test_first_plan_matches_dijkstra_on_random_grids(planner):
    rng = np.random.default_rng(7)
    for _ in range(60):
        cost, start, goal = random_problem(rng)
        assert_first_plan(planner(cost, start, goal), cost, start, [goal], reference(cost, goal)[start])


@pytest.mark.parametrize("planner", PLANNERS, ids=PLANNER_IDS)
def test_replans_match_dijkstra_after_cells_change_and_the_start_moves(planner):
    rng = np.random.default_rng(11)
    for _ in range(40):
        cost, start, goal = random_problem(rng)
        search = planner(cost, start, goal)
        search.compute()
        for _ in range(5):
            count = int(rng.integers(1, 6))
            rows, cols = rng.integers(0, cost.shape[0], count), rng.integers(0, cost.shape[1], count)
            cost[rows, cols] = np.where(rng.random(count) < 0.5, np.inf, 1 + rng.integers(0, 3, count) * 0.5)
            if not np.isfinite(cost).any():
                break
            start = random_open_cell(rng, cost)
            search.move_start(start)
            search.update_cells(rows, cols, cost[rows, cols])
            search.compute()
            truth = reference(cost, goal)[start]
            assert agrees(search.cost_to_goal(), truth)
            if math.isfinite(truth):
                assert_valid_path(search.path(), cost, truth)


@pytest.mark.parametrize("planner", PLANNERS, ids=PLANNER_IDS)
def test_several_goals_end_at_the_cheapest(planner):
    rng = np.random.default_rng(5)
    for _ in range(40):
        cost = random_grid(rng)
        start = random_open_cell(rng, cost)
        goals = list({random_open_cell(rng, cost) for _ in range(3)})
        truth = min(reference(cost, goal)[start] for goal in goals)
        assert_first_plan(planner(cost, start, goals), cost, start, goals, truth)


def test_the_dijkstra_field_is_searched_again_only_when_its_path_is_blocked():
    cost = house_grid(60, seed=3)
    start, goal = far_corners(cost)
    search = Dijkstra(cost, start, goal, refresh_interval=100)
    search.compute()
    path = search.path()
    far = next((int(r), int(c)) for r, c in np.argwhere(np.isfinite(cost))
               if min(abs(int(r) - pr) + abs(int(c) - pc) for pr, pc in path) > 3)
    search.update_cells(np.array([far[0]]), np.array([far[1]]), np.array([np.inf]))  # off the path
    for cell in path[1:4]:
        search.move_start(cell)
        assert search.compute() and search.path()[0] == cell
    assert search.searches == 1
    row, col = path[10]
    cost[row, col] = np.inf  # on the path: search again at once
    search.update_cells(np.array([row]), np.array([col]), np.array([np.inf]))
    assert search.compute() and search.searches == 2
    assert agrees(search.cost_to_goal(), reference(cost, goal)[path[3]])
    assert (row, col) not in search.path()


def _off_path_walk_after_a_stale_change() -> tuple[list, int]:
    """A field searched to a near goal, a cheap corridor opened beside the path (the field is
    stale, not broken), then a walk from a start beyond the lazy first stop: returns its path
    and the vertices settled by the first search."""
    search = Dijkstra(np.full((30, 60), 2.0), (15, 12), (15, 10))
    assert search.compute()
    first = search.expansions
    search.update_cells(np.full(45, 13), np.arange(15, 60), np.ones(45))
    search.move_start((15, 28))
    assert search.compute() and search.searches == 1
    return search.path(), first


def test_the_lazy_field_walks_as_the_field_settled_in_full_at_its_search(monkeypatch):
    lazy_path, lazy_first = _off_path_walk_after_a_stale_change()
    monkeypatch.setattr(dijkstra_module, "_FIRST_FACTOR", dijkstra_module._LIMIT_FACTOR)
    monkeypatch.setattr(dijkstra_module, "_FIRST_SLACK", dijkstra_module._LIMIT_SLACK)
    full_path, full_first = _off_path_walk_after_a_stale_change()
    assert lazy_first < full_first / 4  # the first search stopped early...
    assert lazy_path == full_path  # ...and the later walk read the field of the old costs
    assert lazy_path == [(15, col) for col in range(28, 9, -1)]  # straight: the corridor is not in it


def test_walking_the_path_needs_no_new_expansions():
    cost = house_grid(60, seed=3)
    start, goal = far_corners(cost)
    search = DStarLite(cost, start, goal)
    search.compute()
    path = search.path()
    expansions = search.expansions
    for cell in path[1:6]:
        search.move_start(cell)
        search.compute()
        assert search.path()[0] == cell
    assert search.expansions - expansions <= 5  # moving along the optimal path is (nearly) free


def test_a_blocked_doorway_is_repaired_incrementally():
    cost = house_grid(80, seed=1)
    start, goal = far_corners(cost)
    search = DStarLite(cost, start, goal)
    search.compute()
    first = search.expansions
    row, col = search.path()[3]
    cost[row, col] = np.inf  # an obstacle appears just ahead of the robot
    search.update_cells(np.array([row]), np.array([col]), np.array([np.inf]))
    search.compute()
    assert search.expansions - first < first / 4
    assert agrees(search.cost_to_goal(), reference(cost, goal)[start])


def test_unchanged_costs_do_nothing_and_bad_costs_are_refused():
    cost = np.ones((5, 5))
    search = DStarLite(cost, (0, 0), (4, 4))
    search.compute()
    assert search.update_cells(np.array([2]), np.array([2]), np.array([1.0])) == 0
    with pytest.raises(ValueError, match=">= 1"):
        DStarLite(np.full((3, 3), 0.5), (0, 0), (2, 2))
    with pytest.raises(ValueError, match="outside"):
        DStarLite(cost, (0, 0), (5, 5))


def test_a_blocked_goal_is_unreachable():
    cost = np.ones((6, 6))
    cost[5, 5] = np.inf
    for planner in PLANNERS + [Dijkstra]:
        search = planner(cost, (0, 0), (5, 5))
        assert not search.compute()
        assert search.path() == [] and math.isinf(search.cost_to_goal())



@pytest.mark.parametrize("seed", range(3))
def test_the_kept_graph_holds_edge_cost_for_every_edge_before_and_after_changes(seed):
    # The compiled search's graph is built by slices and refreshed by index: both must give
    # the Python searches' edge costs, and the flat cost list their cells.
    rng = np.random.default_rng(seed)
    cost = random_grid(rng)
    grid = PaddedGrid(cost)

    def assert_graph_is_edge_cost():
        padded = np.pad(cost, 1, constant_values=np.inf).ravel()
        want_cells = [math.inf if math.isinf(v) else int(round(v * 1000)) for v in padded.tolist()]
        assert grid.cost == want_cells and all(type(a) is type(b) for a, b in zip(grid.cost, want_cells))
        weights = grid._graph.data.reshape(-1, 8)
        for u in range(grid.width + 1, len(grid.cost) - grid.width - 1):
            want = [grid.edge_cost(u, *neighbour) for neighbour in grid.neighbours]
            assert weights[u].tolist() == want
        assert np.isinf(weights[:grid.width + 1]).all() and np.isinf(weights[-grid.width - 1:]).all()

    grid.settled_costs(frozenset([grid.index(random_open_cell(rng, cost))]))
    assert_graph_is_edge_cost()
    rows, cols = rng.integers(0, cost.shape[0], 6), rng.integers(0, cost.shape[1], 6)
    cells = sorted(set(zip(rows.tolist(), cols.tolist())))
    rows, cols = np.array(cells).T
    new = np.where(rng.random(len(cells)) < 0.5, np.inf, 2.0)
    cost[rows, cols] = new
    grid.set_costs(rows, cols, new)
    assert_graph_is_edge_cost()
    assert grid.row_of[grid.index((2, 3))] == 3 and grid.col_of[grid.index((2, 3))] == 4


def _paths_while_the_path_is_blocked_again_and_again() -> tuple[list, int]:
    """A wall between start and goal, open only at its top end, so that the path is far longer
    than the straight line; a field searched again each time a cell of its path ahead gets
    blocked. Returns the paths and the vertices settled in all."""
    cost = np.ones((40, 40))
    cost[3:, 20] = np.inf
    search = Dijkstra(cost, (30, 12), (30, 28))
    paths = []
    for _ in range(5):
        assert search.compute()
        paths.append(search.path())
        row, col = paths[-1][6]
        cost[row, col] = np.inf
        search.update_cells(np.array([row]), np.array([col]), np.array([np.inf]))
        search.move_start(paths[-1][2])
    return paths, search.expansions


def test_the_old_fields_cost_as_a_first_reach_changes_no_path(monkeypatch):
    hinted, hinted_settled = _paths_while_the_path_is_blocked_again_and_again()
    monkeypatch.setattr(dijkstra_module, "_HINT_FACTOR", 0.0)  # the first reach from the straight line alone
    monkeypatch.setattr(dijkstra_module, "_HINT_SLACK", 0)
    plain, plain_settled = _paths_while_the_path_is_blocked_again_and_again()
    assert hinted == plain
    assert hinted_settled < plain_settled  # the searches again stopped where the start was
