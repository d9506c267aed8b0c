"""Frontier detection and the three selection rules on a hand-made map."""

from __future__ import annotations

import numpy as np
import pytest

import cv2
from scipy.sparse import coo_matrix

from sgolam_cli.agents.sgolam.frontier import (choose_frontier, entry_frontier_cells, frontier_cells, grid_edges, medoid,
                                               path_distances,
                                               reachable_from)

AGENT = (20, 8)


def house() -> tuple[np.ndarray, np.ndarray]:
    """Returns (free, unknown): a walled room (rows 5-24, cols 5-24) whose wall has four gaps onto
    unknown space, and a second, unconnected room with a wider gap.

    Gaps: east rows 8-20 (frontier A, 15 cells, far), south cols 10-15 (C, 8 cells, mid),
    north cols 6-7 (B, 4 cells, far), west row 20 (D, 3 cells, next to the agent).
    """
    free = np.zeros((40, 40), bool)
    wall = np.zeros((40, 40), bool)
    free[5:25, 5:25] = True
    wall[4, 4:26] = wall[25, 4:26] = True
    wall[4:26, 4] = wall[4:26, 25] = True
    wall[8:21, 25] = False    # A
    wall[25, 10:16] = False   # C
    wall[4, 6:8] = False      # B
    wall[20, 4] = False       # D
    free[30:38, 5:36] = True  # the other room: its 25-cell gap is unreachable from the agent
    wall[29, 4:37] = wall[38, 4:37] = True
    wall[29:39, 4] = wall[29:39, 36] = True
    wall[38, 8:33] = False
    unknown = ~free & ~wall
    return free, unknown


def test_frontier_cells_are_free_cells_beside_unknown():
    free, unknown = house()
    frontier = frontier_cells(free, unknown)
    assert frontier[24, 7:9].tolist() == [False, False]  # beside a wall, not beside unknown
    assert frontier[24, 9:17].all() and not frontier[24, 8] and not frontier[24, 17]  # C: 6-cell gap, 8 cells
    assert not frontier[10:20, 10:20].any()  # the room's inside


def test_largest_rule_takes_the_medoid_of_the_largest_reachable_cluster():
    free, unknown = house()
    choice = choose_frontier(free, unknown, AGENT, "largest")
    assert len(choice.cluster) == 15
    assert set(choice.cluster[:, 1]) == {24}
    assert choice.target == (14, 24)  # the middle of rows 7..21
    assert not choice.frontier[30:, :].any()  # the other room's frontier is not reachable


def test_nearest_rule_takes_the_closest_frontier_cell_by_path():
    free, unknown = house()
    assert choose_frontier(free, unknown, AGENT, "nearest").target == (20, 5)
    # Ignoring clusters under 4 cells, the nearest is C's closest cell.
    choice = choose_frontier(free, unknown, AGENT, "nearest", min_cluster=4)
    assert choice.target == (24, 9)
    assert len(choice.cluster) == 8


def test_utility_rule_trades_size_against_distance():
    free, unknown = house()
    choice = choose_frontier(free, unknown, AGENT, "utility")
    assert len(choice.cluster) == 8  # C: 8 / ~7 beats A: 15 / ~19 and D: 3 / ~4
    assert choice.target[0] == 24 and choice.target[1] in (12, 13)


def test_excluded_cells_are_never_chosen():
    free, unknown = house()
    excluded = np.zeros_like(free)
    excluded[:, 24] = True
    choice = choose_frontier(free, unknown, AGENT, "largest", excluded=excluded)
    assert len(choice.cluster) == 8  # C is now the largest


def test_no_frontier_and_unknown_rule():
    free = np.zeros((10, 10), bool)
    free[2:8, 2:8] = True
    unknown = np.zeros_like(free)  # everything around is wall
    assert choose_frontier(free, unknown, (4, 4), "largest") is None
    free2, unknown2 = house()
    with pytest.raises(ValueError, match="largest, nearest, utility"):
        choose_frontier(free2, unknown2, AGENT, "random")


def test_reachability_is_four_connected():
    free = np.zeros((5, 5), bool)
    free[1, 1] = free[2, 2] = True  # only a diagonal touch: the planner may not cut that corner
    assert reachable_from(free, (1, 1)).sum() == 1
    assert not reachable_from(free, (0, 0)).any()


def test_path_distances_go_around_walls():
    passable = np.ones((5, 5), bool)
    passable[0:4, 2] = False
    distances = path_distances(passable, (0, 0))
    assert distances[0, 1] == 1
    assert np.isinf(distances[2, 2])
    # (0,0) -> (1,1) diagonally, down to (4,1), along row 4 to (4,3): the diagonals past the
    # wall's end would cut its corner. Then up column 3, and a last diagonal to (0,4).
    assert distances[0, 3] == pytest.approx(np.sqrt(2) + 3 + 2 + 4)
    assert distances[0, 4] == pytest.approx(np.sqrt(2) + 3 + 2 + 3 + np.sqrt(2))


def test_medoid_of_a_line_is_its_middle():
    cells = np.array([[3, c] for c in range(10, 21)])
    assert medoid(cells) == (3, 15)


def coo_grid_edges(passable: np.ndarray) -> coo_matrix:
    """The same graph edge by edge: (r, c) -> the 4 later neighbours, no corner cutting."""
    rows, cols = passable.shape
    number = np.cumsum(passable).reshape(passable.shape) - 1
    edges = []
    for r, c in zip(*np.nonzero(passable)):
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            r2, c2 = r + dr, c + dc
            if 0 <= r2 < rows and 0 <= c2 < cols and passable[r2, c2] and (
                    not (dr and dc) or (passable[r2, c] and passable[r, c2])):
                edges.append((number[r, c], number[r2, c2], np.hypot(dr, dc)))
    heads, tails, weights = zip(*edges)
    return coo_matrix((weights, (heads, tails)), shape=(passable.sum(),) * 2)


@pytest.mark.parametrize("seed", range(3))
def test_grid_edges_are_the_matrix_of_an_edge_by_edge_build(seed):
    # The same CSR arrays, so scipy's search (and its ties) are the same.
    passable = np.random.default_rng(seed).random((23, 31)) < 0.7
    graph, index = grid_edges(passable)
    want = coo_grid_edges(passable).tocsr()
    assert np.array_equal(graph.indptr, want.indptr) and np.array_equal(graph.indices, want.indices)
    assert np.array_equal(graph.data, want.data)
    assert np.array_equal(index[passable], np.arange(passable.sum())) and (index[~passable] == -1).all()


def random_map(seed: int) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """Returns (free, unknown, start): scattered walls, unknown blobs, an open start."""
    rng = np.random.default_rng(seed)
    shape = (int(rng.integers(30, 60)), int(rng.integers(30, 60)))
    wall = rng.random(shape) < 0.15
    unknown = (rng.random(shape) < 0.03) & ~wall
    for _ in range(4):  # grow the unknown seeds into blobs
        unknown |= np.roll(unknown, 1, axis=int(rng.integers(2))) & ~wall
    free = ~wall & ~unknown
    start = tuple(int(v) for v in np.argwhere(free)[rng.integers(int(free.sum()))])
    return free, unknown, start


@pytest.mark.parametrize("seed", range(4))
def test_a_limited_search_gives_the_full_lengths_up_to_its_limit(seed):
    free, unknown, start = random_map(seed)
    passable = reachable_from(free | unknown, start)
    full = path_distances(passable, start)
    for limit in (3.0, 10.5, 25.0):
        limited = path_distances(passable, start, limit=limit)
        within = full <= limit
        assert np.array_equal(limited[within], full[within])  # bit for bit
        assert np.isinf(limited[~within]).all()


def utility_by_full_search(free, unknown, start, min_cluster, excluded):
    """The utility rule as its definition reads: every medoid's length from one full search."""
    reachable = reachable_from(free | unknown, start)
    frontier = frontier_cells(free, unknown) & reachable & ~excluded
    count, labels = cv2.connectedComponents(frontier.astype(np.uint8), connectivity=8)
    distances = path_distances(reachable, start)
    best, best_score = None, -np.inf
    for label in range(1, count):
        cluster = np.argwhere(labels == label)
        if len(cluster) < min_cluster:
            continue
        centre = medoid(cluster)
        score = len(cluster) / (distances[centre] + 1.0)
        if score > best_score:
            best, best_score = centre, score
    return best


@pytest.mark.parametrize("seed", range(12))
def test_the_utility_rule_chooses_as_a_full_search_would(seed):
    # The first search stops short of far medoids; the choice must be the same.
    free, unknown, start = random_map(seed)
    excluded = np.zeros_like(free)
    excluded[:, :seed] = True
    for min_cluster in (1, 3):
        choice = choose_frontier(free, unknown, start, "utility", min_cluster, excluded, through_unknown=True)
        want = utility_by_full_search(free, unknown, start, min_cluster, excluded)
        assert (choice.target if choice else None) == want


def test_the_entrys_frontier_needs_an_unknown_side_neighbour_and_no_occupied_one():
    # A free row between unknown rows, with one wall cell in the lower one.
    free = np.zeros((3, 5), bool)
    free[1] = True
    occupied = np.zeros_like(free)
    occupied[2, 3] = True
    unknown = ~free & ~occupied
    frontier = entry_frontier_cells(free, unknown, occupied)
    assert frontier[1].tolist() == [True, True, True, False, True]  # (1, 3) stands on the wall cell
    assert not frontier[[0, 2]].any()
    # Unknown only diagonally next to a cell does not make it a frontier.
    free = np.ones((3, 3), bool)
    free[1, 1] = False
    corner = np.zeros_like(free)
    corner[1, 1] = True
    assert not entry_frontier_cells(free, corner, np.zeros_like(free))[0, 0]
    assert entry_frontier_cells(free, corner, np.zeros_like(free))[0, 1]


def test_the_entrys_rule_reaches_frontiers_through_diagonal_gaps():
    # Two free rooms joined only at a corner: 8-connected for the entry, apart for 4-connectivity.
    free = np.zeros((12, 12), bool)
    free[1:6, 1:6] = True
    free[6:11, 6:11] = True
    unknown = np.zeros_like(free)
    unknown[6:11, 11] = True  # the only unknown edge: beside the far room
    occupied = ~free & ~unknown
    assert choose_frontier(free, unknown, (2, 2), "largest") is None
    choice = choose_frontier(free, unknown, (2, 2), "largest", occupied=occupied)
    assert choice is not None and choice.target == (8, 10)
