"""Frontier-based exploration targets (Yamauchi, "A Frontier-Based Approach for Autonomous
Exploration", CIRA 1997), as SGoLAM explores while its current goal is not yet localized.

Frontier cells are known-free cells next to unknown ones (8-neighbourhood), restricted to the
free component the agent can reach (4-connected: the planner forbids cutting corners, so a
diagonal step between free cells always has a 4-connected detour). Frontier cells are grouped
into 8-connected clusters, and one cluster is chosen by a rule:
  * "largest": the cluster with most cells, aiming at its medoid (the challenge entry);
  * "nearest": the cluster with the cell closest by path, aiming at that cell (Yamauchi);
  * "utility": the largest size / path distance to the medoid (a common middle ground).
Path distances are 8-connected grid distances over the reachable free cells (scipy's Dijkstra);
for the utility rule the search first stops short of medoids too far away to win.
Optionally reachability runs through unknown cells too (the planner's view, when it treats unknown
as free): inflated obstacles often cut the known free space into pieces that unknown joins.
The challenge entry's explore() defines them on its occupancy map instead: free cells with an
unknown cell and no occupied cell among their 4 neighbours, reachable over 8-connected free cells.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

_MEDOID_CANDIDATES = 400  # exact medoid up to this many cells, an evenly spaced subset above
_EIGHT = np.ones((3, 3), np.uint8)
_CROSS = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))
# The utility rule's first search reaches 1.5 times the octile distance to the most promising
# medoid plus 5 cells: on train, it settles half the cells of a full search, and 4 % of the
# choices need the full one after it.
_UTILITY_REACH_FACTOR, _UTILITY_REACH_SLACK = 1.5, 5.0


@dataclass(frozen=True)
class FrontierChoice:
    """A chosen exploration target.

    Attributes:
        target: the (row, col) to plan to.
        cluster: (n, 2) cells of the chosen cluster.
        frontier: the mask of all reachable frontier cells considered.
    """

    target: tuple[int, int]
    cluster: np.ndarray
    frontier: np.ndarray


def frontier_cells(free: np.ndarray, unknown: np.ndarray) -> np.ndarray:
    """Returns the mask of free cells with an unknown cell among their 8 neighbours."""
    return free & cv2.dilate(unknown.astype(np.uint8), _EIGHT).astype(bool)


def entry_frontier_cells(free: np.ndarray, unknown: np.ndarray, occupied: np.ndarray) -> np.ndarray:
    """Returns the challenge entry's frontier (explore()): free cells with an unknown cell and no
    occupied cell among their 4 neighbours (a disk of radius 1 around them)."""
    return (free & cv2.dilate(unknown.astype(np.uint8), _CROSS).astype(bool)
            & ~cv2.dilate(occupied.astype(np.uint8), _CROSS).astype(bool))


def reachable_from(free: np.ndarray, start: tuple[int, int], connectivity: int = 4) -> np.ndarray:
    """Returns the component of free cells holding start (empty if start is not free)."""
    if not free[start]:
        return np.zeros_like(free)
    _, labels = cv2.connectedComponents(free.astype(np.uint8), connectivity=connectivity)
    return labels == labels[start]


def path_distances(passable: np.ndarray, start: tuple[int, int], limit: float = math.inf) -> np.ndarray:
    """Returns 8-connected path lengths [cells] from start over passable cells (inf elsewhere).

    Diagonal steps cost sqrt 2 and may not cut past an impassable cell, as in the planner. With a
    finite limit, lengths above it are inf, and the search covers only the box such paths stay
    in (every step moves at least a cell); the lengths up to it are those of the full search
    (a length is the least over its neighbours' lengths plus a step, whatever the search order).
    """
    distances = np.full(passable.shape, np.inf)
    if not passable[start]:
        return distances
    if math.isfinite(limit):
        reach = int(math.ceil(limit)) + 1
        r0, c0 = max(start[0] - reach, 0), max(start[1] - reach, 0)
        box = (slice(r0, start[0] + reach + 1), slice(c0, start[1] + reach + 1))
        local = passable[box]
        graph, index = grid_edges(local)
        distances[box][local] = dijkstra(graph, directed=False, indices=int(index[start[0] - r0, start[1] - c0]),
                                         limit=limit)
        distances[distances > limit] = np.inf
        return distances
    graph, index = grid_edges(passable)
    distances[passable] = dijkstra(graph, directed=False, indices=int(index[start]))
    return distances


def grid_edges(passable: np.ndarray) -> tuple[csr_matrix, np.ndarray]:
    """Returns the passable cells' graph (each edge once, from the cell first in row-major order,
    weights 1 and sqrt 2, no corner cutting) as a CSR matrix over the cells numbered in row-major
    order, and the (rows, cols) map of those numbers (-1 elsewhere).

    Built straight in CSR form, a row's edges in the order of their ends' numbers (right,
    down-left, down, down-right): the matrix a COO build would give, without its sort.
    """
    rows, cols = passable.shape
    # Padded by a row below and a column either side, so every neighbour is an array slice.
    open_ = np.zeros((rows + 1, cols + 2), bool)
    open_[:rows, 1:-1] = passable
    index = np.full(open_.shape, -1, np.int64)
    nodes = np.flatnonzero(open_)
    index.flat[nodes] = np.arange(nodes.size)
    here, left, right = open_[:rows, 1:-1], open_[:rows, :-2], open_[:rows, 2:]
    below_left, below, below_right = open_[1:, :-2], open_[1:, 1:-1], open_[1:, 2:]
    ok = np.stack([right, below_left & left & below, below, below_right & right & below], axis=-1)[here]
    ends = np.stack([index[:rows, 2:], index[1:, :-2], index[1:, 1:-1], index[1:, 2:]], axis=-1)[here]
    weights = np.broadcast_to(np.array([1.0, math.sqrt(2), 1.0, math.sqrt(2)]), ok.shape)
    indptr = np.concatenate([[0], np.cumsum(ok.sum(axis=1))])
    graph = csr_matrix((weights[ok], ends[ok], indptr), shape=(nodes.size, nodes.size))
    return graph, index[:rows, 1:-1]


def medoid(cells: np.ndarray) -> tuple[int, int]:
    """Returns the cell minimising the summed Euclidean distance to all cells of a cluster.

    Exact up to _MEDOID_CANDIDATES cells; above, the best of an evenly spaced subset.
    """
    step = max(len(cells) // _MEDOID_CANDIDATES, 1)
    candidates = cells[::step].astype(float)
    sums = np.hypot(candidates[:, None, 0] - cells[None, :, 0], candidates[:, None, 1] - cells[None, :, 1]).sum(axis=1)
    best = candidates[int(np.argmin(sums))]
    return int(best[0]), int(best[1])


def choose_frontier(free: np.ndarray, unknown: np.ndarray, start: tuple[int, int], rule: str,
                    min_cluster: int = 1, excluded: np.ndarray | None = None,
                    through_unknown: bool = False, occupied: np.ndarray | None = None) -> FrontierChoice | None:
    """Returns the exploration target by a rule, or None when no frontier is reachable.

    Args:
        free: mask of known-free cells.
        unknown: mask of unknown cells.
        start: the agent's cell (must be free for anything to be reachable).
        rule: "largest", "nearest" or "utility".
        min_cluster: ignore clusters with fewer cells.
        excluded: mask of cells never to choose (e.g. targets that failed).
        through_unknown: reach (and measure paths) over free and unknown cells, as a planner
            that treats unknown as traversable does, not over known free cells only.
        occupied: the occupied cells, for the entry's rule: given, the frontier is
            entry_frontier_cells and it is reached over 8-connected free cells.
    """
    if occupied is not None:
        reachable = reachable_from(free, start, connectivity=8)
        frontier = entry_frontier_cells(free, unknown, occupied) & reachable
    else:
        reachable = reachable_from(free | unknown if through_unknown else free, start)
        frontier = frontier_cells(free, unknown) & reachable
    if excluded is not None:
        frontier &= ~excluded
    count, labels, stats, _ = cv2.connectedComponentsWithStats(frontier.astype(np.uint8), connectivity=8)
    sizes = stats[1:, cv2.CC_STAT_AREA]
    kept = np.flatnonzero(sizes >= min_cluster) + 1
    if kept.size == 0:
        return None
    if rule == "largest":
        # Ties go to the lowest label: deterministic.
        label = int(kept[np.argmax(sizes[kept - 1])])
        cluster = _cluster_cells(labels, stats, label)
        return FrontierChoice(medoid(cluster), cluster, frontier)
    if rule == "nearest":
        distances = path_distances(reachable, start)
        masked = np.where(np.isin(labels, kept), distances, np.inf)
        nearest = np.unravel_index(int(np.argmin(masked)), masked.shape)
        cluster = _cluster_cells(labels, stats, int(labels[nearest]))
        return FrontierChoice((int(nearest[0]), int(nearest[1])), cluster, frontier)
    if rule == "utility":
        clusters = [_cluster_cells(labels, stats, int(label)) for label in kept]
        centres = [medoid(cluster) for cluster in clusters]
        distances = _medoid_distances(reachable, start, clusters, centres)
        best, best_score = None, -np.inf
        for cluster, centre in zip(clusters, centres):
            score = len(cluster) / (distances[centre] + 1.0)  # +1 cell: no division by zero at the agent
            if score > best_score:
                best, best_score = (centre, cluster), score
        return FrontierChoice(best[0], best[1], frontier)
    raise ValueError(f"unknown frontier rule {rule!r}; use one of: largest, nearest, utility")


def _medoid_distances(reachable: np.ndarray, start: tuple[int, int], clusters: list[np.ndarray],
                      centres: list[tuple[int, int]]) -> np.ndarray:
    """Returns path distances that are exact at every medoid that may win the utility rule.

    A path is never shorter than the octile distance, so size / (octile + 1) bounds a cluster's
    score. The search first reaches only _UTILITY_REACH_FACTOR times the octile distance of the
    cluster with the highest bound, plus _UTILITY_REACH_SLACK cells; a medoid left beyond that
    lies farther than it, which bounds its score lower still. Only when some such bound is not
    below the best score found is the whole region searched."""
    sizes = np.array([len(cluster) for cluster in clusters], float)
    gaps = np.abs(np.array(centres, float) - np.array(start, float))
    octile = np.maximum(gaps[:, 0], gaps[:, 1]) + (math.sqrt(2) - 1) * np.minimum(gaps[:, 0], gaps[:, 1])
    octile *= 1 - 1e-9  # a margin for the rounding of the path sums
    lead = int(np.argmax(sizes / (octile + 1.0)))
    reach = _UTILITY_REACH_FACTOR * float(octile[lead]) + _UTILITY_REACH_SLACK
    distances = path_distances(reachable, start, limit=reach)
    found = np.array([distances[centre] for centre in centres])
    settled = np.isfinite(found)
    if settled.any():
        best = (sizes[settled] / (found[settled] + 1.0)).max()
        if (sizes[~settled] / (np.maximum(octile[~settled], reach) + 1.0) < best).all():
            return distances
    return path_distances(reachable, start)


def _cluster_cells(labels: np.ndarray, stats: np.ndarray, label: int) -> np.ndarray:
    """Returns the (n, 2) cells of one labelled cluster in row-major order, found within its
    bounding box (stats from cv2.connectedComponentsWithStats) rather than the whole grid."""
    col, row, width, height = stats[label, :4]
    return np.argwhere(labels[row:row + height, col:col + width] == label) + (row, col)
