"""Navigable space and exact geodesic distances among polygonal and circular obstacles.

The navigable region is the free floor (floor minus walls and furniture) eroded by the agent
radius. Shortest paths for the agent's centre in such a region are polylines that bend only at
reflex vertices of the region (Lozano-Perez and Wesley 1979, the visibility graph), so the
distance is a Dijkstra search over the graph of mutually visible reflex vertices. Two prunings
keep it fast without losing exactness: an edge can only be on a shortest path if it is tangent to
the boundary at both ends (both neighbours of a vertex on one side of the edge's line), and
visibility is tested with GEOS' prepared ``covers``.

Goal cylinders change per episode, so they are not baked into the region: each one is a disc
(its radius plus the agent radius) that blocks any segment passing closer than that to its
centre, and whose circumscribed 24-gon supplies the vertices a path wraps around it by. The
rounded corners of the eroded region are chords of the true arcs (6 per quarter circle, under
1 mm off), so distances are exact up to well below 0.1 %.

The static graph is the slow part of a scene start (0.1-0.8 s in a realistic house), so it is kept
in the user's cache (``array_cache``), keyed by a hash of everything it follows from: the region's
exact geometry (which the layout's walls and furniture, the agent radius and GEOS make), the
radius, a format version, this module's source and the GEOS and numpy versions that compute it.
A moved piece of furniture changes the region, hence the key; an entry whose nodes are not the
region's is a miss.
"""

from __future__ import annotations

import functools
import math
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
import shapely.ops
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.geometry.polygon import orient

from sgolam_cli.embodiment import AGENT_RADIUS
from sgolam_cli.world.nav.array_cache import ArrayCache, digest

ARC_SEGMENTS = 6  # per quarter circle in the eroded region
DISC_SIDES = 24  # polygon that approximates a cylinder's inflated disc from outside
_EPS = 1e-9
SNAP_DISTANCE = 0.02  # a query point this close outside the region is moved onto it [m]
GRAPH_FORMAT = "static-graph-1"  # of a cache entry: nodes, edge_i, edge_j
CACHE_FOLDER = "navigation"


@dataclass(frozen=True)
class Disc:
    """A cylinder's footprint: centre [m] and radius [m] (the agent radius is added later)."""

    x: float
    y: float
    radius: float


def _rings(region: Polygon | MultiPolygon) -> list[np.ndarray]:
    """Every boundary ring, oriented so that free space lies on its left, without the repeat."""
    rings = []
    for poly in getattr(region, "geoms", [region]):
        poly = orient(poly, 1.0)
        rings.append(np.asarray(poly.exterior.coords)[:-1])
        rings.extend(np.asarray(r.coords)[:-1] for r in poly.interiors)
    return rings


def _reflex_vertices(region: Polygon | MultiPolygon) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reflex vertices of the region (free-space angle over 180 deg) with their two neighbours."""
    pts, prev, nxt = [], [], []
    for ring in _rings(region):
        p, n = np.roll(ring, 1, axis=0), np.roll(ring, -1, axis=0)
        turn = (ring[:, 0] - p[:, 0]) * (n[:, 1] - ring[:, 1]) - (ring[:, 1] - p[:, 1]) * (n[:, 0] - ring[:, 0])
        keep = turn < -1e-12  # a right turn with free space on the left: the obstacle pokes in
        pts.append(ring[keep]), prev.append(p[keep]), nxt.append(n[keep])
    if not pts:
        return (np.zeros((0, 2)),) * 3
    return np.concatenate(pts), np.concatenate(prev), np.concatenate(nxt)


def _side(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Sign of point p against the line a -> b (positive on the left)."""
    return (b[..., 0] - a[..., 0]) * (p[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (p[..., 0] - a[..., 0])


def _tangent_at(v: np.ndarray, prev: np.ndarray, nxt: np.ndarray, other: np.ndarray) -> np.ndarray:
    """True where the line other -> v leaves both neighbours of v on one side (a tangent)."""
    s1, s2 = _side(other, v, prev), _side(other, v, nxt)
    return s1 * s2 >= -1e-12


def _segment_point_distance(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Distances from points c (..., 2) to segments a -> b (..., 2), broadcast."""
    ab = b - a
    denom = np.maximum((ab * ab).sum(-1), 1e-18)
    t = np.clip(((c - a) * ab).sum(-1) / denom, 0.0, 1.0)
    closest = a + t[..., None] * ab
    return np.hypot(*(c - closest).transpose(-1, *range(c.ndim - 1)))


class _Graph:
    """The visibility graph of one obstacle configuration (static region plus some discs)."""

    def __init__(self, nav: NavigationMap, discs: tuple[Disc, ...]):
        self.nav = nav
        r = nav.agent_radius
        self.centres = np.array([[d.x, d.y] for d in discs]).reshape(-1, 2)
        self.radii = np.array([d.radius + r for d in discs])
        static_ok = self._clear_of_discs(nav.nodes)
        nodes, prev, nxt = [nav.nodes[static_ok]], [nav.node_prev[static_ok]], [nav.node_next[static_ok]]
        # Static edges survive unless a disc blocks them.
        keep = static_ok[nav.edge_i] & static_ok[nav.edge_j]
        ei, ej = nav.edge_i[keep], nav.edge_j[keep]
        keep = self._unblocked(nav.nodes[ei], nav.nodes[ej])
        remap = np.cumsum(static_ok) - 1
        ei, ej = remap[ei[keep]], remap[ej[keep]]
        # Disc vertices: a circumscribed polygon, so paths through them stay outside the disc.
        if len(discs):
            ang = np.arange(DISC_SIDES) * (2 * math.pi / DISC_SIDES)
            unit = np.stack([np.cos(ang), np.sin(ang)], 1)
            ring = self.centres[:, None, :] + (self.radii / math.cos(math.pi / DISC_SIDES))[:, None, None] * unit
            dp, dn = np.roll(ring, 1, axis=1), np.roll(ring, -1, axis=1)
            ring, dp, dn = ring.reshape(-1, 2), dp.reshape(-1, 2), dn.reshape(-1, 2)
            ok = self._clear_of_discs(ring) & nav.covers_points(ring)
            nodes.append(ring[ok]), prev.append(dp[ok]), nxt.append(dn[ok])
        self.nodes = np.concatenate(nodes)
        self.prev, self.next = np.concatenate(prev), np.concatenate(nxt)
        n_static = int(static_ok.sum())
        new = np.arange(n_static, len(self.nodes))
        if len(new):
            ni, nj = np.meshgrid(new, np.arange(len(self.nodes)), indexing="ij")
            ni, nj = ni.ravel(), nj.ravel()
            mask = (nj < n_static) | (nj > ni)  # each new-new pair once
            ni, nj = ni[mask], nj[mask]
            ni, nj = self._visible_pairs(ni, nj)
            ei, ej = np.concatenate([ei, ni]), np.concatenate([ej, nj])
        self.edge_i, self.edge_j = ei, ej
        self.edge_w = np.hypot(*(self.nodes[ei] - self.nodes[ej]).T)

    def _clear_of_discs(self, pts: np.ndarray) -> np.ndarray:
        if not len(self.radii):
            return np.ones(len(pts), bool)
        d = np.hypot(pts[:, None, 0] - self.centres[None, :, 0], pts[:, None, 1] - self.centres[None, :, 1])
        return (d >= self.radii[None, :] - _EPS).all(1)

    def _unblocked(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """True for segments a -> b that no disc blocks (touching is allowed)."""
        ok = np.ones(len(a), bool)
        for c, rad in zip(self.centres, self.radii):
            ok &= _segment_point_distance(a, b, c[None, :]) >= rad - 1e-7
        return ok

    def _visible_pairs(self, i: np.ndarray, j: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = self.nodes
        tangent = (_tangent_at(n[i], self.prev[i], self.next[i], n[j])
                   & _tangent_at(n[j], self.prev[j], self.next[j], n[i]) & (i != j))
        i, j = i[tangent], j[tangent]
        ok = self._unblocked(n[i], n[j])
        i, j = i[ok], j[ok]
        ok = self.nav.covers_segments(n[i], n[j])
        return i[ok], j[ok]

    def visible_from(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Nodes a path from point p can head to first, and their distances from p."""
        n = self.nodes
        idx = np.flatnonzero(_tangent_at(n, self.prev, self.next, p[None, :]))
        src = np.broadcast_to(p, (len(idx), 2))
        ok = self._unblocked(src, n[idx])
        idx = idx[ok]
        ok = self.nav.covers_segments(np.broadcast_to(p, (len(idx), 2)), n[idx])
        idx = idx[ok]
        return idx, np.hypot(*(n[idx] - p).T)

    def sees(self, a: np.ndarray, b: np.ndarray) -> bool:
        return bool(self._unblocked(a[None], b[None])[0] and self.nav.covers_segments(a[None], b[None])[0])

    def from_point(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Geodesic distance from p to every node, and each node's predecessor (-1: p itself)."""
        m = len(self.nodes)
        idx, w = self.visible_from(p)
        rows = np.concatenate([self.edge_i, self.edge_j, np.full(len(idx), m)])
        cols = np.concatenate([self.edge_j, self.edge_i, idx])
        weights = np.concatenate([self.edge_w, self.edge_w, w])
        graph = coo_matrix((np.maximum(weights, 1e-12), (rows, cols)), shape=(m + 1, m + 1)).tocsr()
        dist, pred = dijkstra(graph, directed=True, indices=m, return_predecessors=True)
        return dist[:m], np.where(pred[:m] == m, -1, pred[:m])


def navigable_region(free_floor: Polygon | MultiPolygon, agent_radius: float = AGENT_RADIUS) -> Polygon | MultiPolygon:
    """Where the agent's centre can be: the free floor eroded by the agent radius (valid, prepared)."""
    region = free_floor.buffer(-agent_radius, quad_segs=ARC_SEGMENTS)
    region = shapely.make_valid(region) if not region.is_valid else region
    shapely.prepare(region)
    return region


def without_discs(region: Polygon | MultiPolygon, discs: tuple[Disc, ...],
                  agent_radius: float = AGENT_RADIUS) -> Polygon | MultiPolygon:
    """The region less the cylinders' discs grown by the agent radius, each as the circumscribed
    DISC_SIDES-gon whose vertices the geodesics wrap around: a gap this leaves open, they can use."""
    if not discs:
        return region
    grow = 1.0 / math.cos(math.pi / DISC_SIDES)
    blocked = shapely.union_all([Point(d.x, d.y).buffer((d.radius + agent_radius) * grow, quad_segs=DISC_SIDES // 4)
                                 for d in discs])
    return region.difference(blocked)


class NavigationMap:
    """Navigable space of one layout and geodesic distances in it.

    Args:
        free_floor: the floor minus static obstacles (``Layout.free_floor()``).
        agent_radius: the agent body's radius [m].
        cache: where the static graph is kept between processes (default: the user's cache, as
            the environment says; ``ArrayCache(None)`` for none).
    """

    def __init__(self, free_floor: Polygon | MultiPolygon, agent_radius: float = AGENT_RADIUS,
                 cache: ArrayCache | None = None):
        self.agent_radius = agent_radius
        self._cache = cache if cache is not None else ArrayCache.from_environment(CACHE_FOLDER)
        self.region = navigable_region(free_floor, agent_radius)
        self.components = sorted(getattr(self.region, "geoms", [self.region]), key=lambda g: -g.area)
        self.nodes, self.node_prev, self.node_next = _reflex_vertices(self.region)
        rings = _rings(self.region)
        self._edges = (np.concatenate([np.stack([r, np.roll(r, -1, axis=0)], 1) for r in rings])
                       if rings else np.zeros((0, 2, 2)))
        self._edge_tree = shapely.STRtree(shapely.linestrings(self._edges)) if len(self._edges) else None
        self._graphs: OrderedDict[tuple[Disc, ...], _Graph] = OrderedDict()
        self._static: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def area(self) -> float:
        """Navigable area [m^2]."""
        return float(self.region.area)

    def covers_segments(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Which segments a -> b (N, 2) lie in the region (touching its boundary is allowed).

        A segment is inside when it crosses no boundary edge properly and every piece between
        the boundary vertices it touches has its midpoint inside: this also gets the degenerate
        cases right (a segment entering an obstacle exactly at one corner and leaving at
        another), which axis-aligned houses make common."""
        n = len(a)
        if not n:
            return np.zeros(0, bool)
        si, ei = self._edge_tree.query(shapely.linestrings(np.stack([a, b], 1)))
        p, q = a[si], b[si]
        c, d = self._edges[ei, 0], self._edges[ei, 1]
        length = np.hypot(*(q - p).T)
        tol = 1e-7 * np.maximum(length, 1e-9)  # 0.1 um from the line counts as on it
        o1, o2 = _side(p, q, c), _side(p, q, d)
        o3, o4 = _side(c, d, p), _side(c, d, q)
        crossing = (o1 * o2 < 0) & (np.abs(o1) > tol) & (np.abs(o2) > tol) & (o3 * o4 < 0)
        blocked = np.bincount(si[crossing], minlength=n) > 0
        # Boundary vertices lying on a segment cut it into pieces; test each piece's midpoint.
        events_s, events_t = [np.arange(n), np.arange(n)], [np.zeros(n), np.ones(n)]
        denom = np.maximum(length * length, 1e-18)
        for o, v in ((o1, c), (o2, d)):
            t = ((v - p) * (q - p)).sum(1) / denom
            on = (np.abs(o) <= tol) & (t > 1e-9) & (t < 1 - 1e-9)
            events_s.append(si[on]), events_t.append(t[on])
        es, et = np.concatenate(events_s), np.concatenate(events_t)
        order = np.lexsort((et, es))
        es, et = es[order], et[order]
        same = es[1:] == es[:-1]
        seg, mid_t = es[1:][same], (et[1:][same] + et[:-1][same]) / 2
        mid = a[seg] + mid_t[:, None] * (b[seg] - a[seg])
        outside = ~shapely.dwithin(self.region, shapely.points(mid), 1e-9)
        blocked |= np.bincount(seg[outside], minlength=n) > 0
        return ~blocked

    def covers_points(self, pts: np.ndarray) -> np.ndarray:
        return shapely.covers(self.region, shapely.points(pts))

    @property
    def edge_i(self) -> np.ndarray:
        return self._static_graph()[0]

    @property
    def edge_j(self) -> np.ndarray:
        return self._static_graph()[1]

    def _static_graph(self) -> tuple[np.ndarray, np.ndarray]:
        """The visibility edges among reflex vertices, built on first use (0.2-1 s in a big
        house): checks that only place points (``snap``, ``is_navigable``) never need them."""
        if self._static is None:
            self._static = self._cached_static_edges()
        return self._static

    def graph_key(self) -> str:
        """The cache key of the static graph: a hash of all it is built from."""
        return digest(GRAPH_FORMAT, _code_digest(), shapely.geos_version_string, np.__version__,
                      repr(float(self.agent_radius)), str(ARC_SEGMENTS), shapely.to_wkb(self.region))

    def _cached_static_edges(self) -> tuple[np.ndarray, np.ndarray]:
        key = self.graph_key()
        entry = self._cache.get(key)
        if entry is not None and self._is_graph_of_region(entry):
            return entry["edge_i"], entry["edge_j"]
        edges = self._static_edges()
        self._cache.put(key, {"nodes": self.nodes, "edge_i": edges[0], "edge_j": edges[1]})
        return edges

    def _is_graph_of_region(self, entry: dict[str, np.ndarray]) -> bool:
        """Whether a cache entry is a static graph over exactly this region's reflex vertices."""
        if set(entry) != {"nodes", "edge_i", "edge_j"}:
            return False
        nodes, ei, ej = entry["nodes"], entry["edge_i"], entry["edge_j"]
        if nodes.dtype != self.nodes.dtype or not np.array_equal(nodes, self.nodes):
            return False
        if ei.dtype != np.int64 or ej.dtype != np.int64 or ei.ndim != 1 or ei.shape != ej.shape:
            return False
        if len(ei) and not (ei.min() >= 0 and ej.max() < len(nodes) and (ei < ej).all()):
            return False
        return self._are_visibility_edges(ei, ej)

    def _are_visibility_edges(self, ei: np.ndarray, ej: np.ndarray) -> bool:
        """Whether every edge is one the build would make (each pair once, tangent at both ends,
        inside the region): a forged edge through a wall would shorten geodesics. An entry
        missing edges is not caught here (it lengthens them; the episode checks see that)."""
        if len(np.unique(ei * len(self.nodes) + ej)) != len(ei):
            return False
        n, prev, nxt = self.nodes, self.node_prev, self.node_next
        tangent = _tangent_at(n[ei], prev[ei], nxt[ei], n[ej]) & _tangent_at(n[ej], prev[ej], nxt[ej], n[ei])
        return bool(tangent.all() and self.covers_segments(n[ei], n[ej]).all())

    def _static_edges(self) -> tuple[np.ndarray, np.ndarray]:
        n, prev, nxt = self.nodes, self.node_prev, self.node_next
        ii, jj = [], []
        for start in range(0, len(n), 256):  # blocks keep the pair arrays small
            i = np.arange(start, min(start + 256, len(n)))
            i, j = np.meshgrid(i, np.arange(len(n)), indexing="ij")
            i, j = i.ravel(), j.ravel()
            keep = j > i
            i, j = i[keep], j[keep]
            keep = _tangent_at(n[i], prev[i], nxt[i], n[j]) & _tangent_at(n[j], prev[j], nxt[j], n[i])
            i, j = i[keep], j[keep]
            keep = self.covers_segments(n[i], n[j])
            ii.append(i[keep]), jj.append(j[keep])
        if not ii:
            return np.zeros(0, int), np.zeros(0, int)
        return np.concatenate(ii), np.concatenate(jj)

    def _graph(self, discs: tuple[Disc, ...]) -> _Graph:
        key = tuple(sorted(discs, key=lambda d: (d.x, d.y, d.radius)))
        graph = self._graphs.get(key)
        if graph is None:
            graph = self._graphs[key] = _Graph(self, key)
            if len(self._graphs) > 16:
                self._graphs.popitem(last=False)
        else:
            self._graphs.move_to_end(key)
        return graph

    def snap(self, p, discs: tuple[Disc, ...] = ()) -> np.ndarray | None:
        """The point itself if navigable, else the nearest navigable point within 2 cm, else None."""
        p = np.asarray(p, float)[:2]
        if self.is_navigable(p[None], discs)[0]:
            return p
        if self.region.is_empty:
            return None
        q = np.asarray(shapely.ops.nearest_points(self.region, Point(p))[0].coords[0])
        if math.dist(p, q) > SNAP_DISTANCE:
            return None
        return q if self.is_navigable(q[None], discs)[0] else None

    def is_navigable(self, pts, discs: tuple[Disc, ...] = ()) -> np.ndarray:
        """Which points (N, 2) an agent centre can occupy, with these cylinders present."""
        pts = np.asarray(pts, float).reshape(-1, 2)
        ok = self.covers_points(pts)
        for d in discs:
            ok &= np.hypot(pts[:, 0] - d.x, pts[:, 1] - d.y) >= d.radius + self.agent_radius - _EPS
        return ok

    def geodesic(self, a, b, discs: tuple[Disc, ...] = ()) -> float:
        """Length of the shortest path for the agent's centre from a to b [m]; inf if none."""
        return self.shortest_path(a, b, discs)[0]

    def shortest_path(self, a, b, discs: tuple[Disc, ...] = ()) -> tuple[float, np.ndarray]:
        """Length [m] and waypoints (K, 2) of the shortest path from a to b; (inf, empty) if none."""
        a, b = self.snap(a, discs), self.snap(b, discs)
        if a is None or b is None:
            return math.inf, np.zeros((0, 2))
        graph = self._graph(discs)
        if graph.sees(a, b):
            return float(math.dist(a, b)), np.stack([a, b])
        dist, pred = graph.from_point(a)
        idx, w = graph.visible_from(b)
        if not len(idx):
            return math.inf, np.zeros((0, 2))
        total = dist[idx] + w
        best = int(np.argmin(total))
        if not np.isfinite(total[best]):
            return math.inf, np.zeros((0, 2))
        chain, node = [], int(idx[best])
        while node >= 0:
            chain.append(graph.nodes[node])
            node = int(pred[node])
        return float(total[best]), np.stack([a, *chain[::-1], b])

    def distance_field(self, target, discs: tuple[Disc, ...] = ()) -> GoalDistance:
        """A fast distance-to-target function for many query points (a goal during an episode)."""
        return GoalDistance(self, target, discs)

    def component_index(self, p) -> int:
        """Index of the connected component holding point p (0 is the largest); -1 if none."""
        pt = Point(p[0], p[1])
        for i, comp in enumerate(self.components):
            if comp.covers(pt):
                return i
        return -1

    def sample_points(self, rng: np.random.Generator, n: int, region: Polygon | MultiPolygon | None = None,
                      max_batches: int = 200) -> np.ndarray:
        """n points uniform over a region (default: the largest navigable component) by rejection."""
        region = self.components[0] if region is None else region
        if region.is_empty:
            return np.zeros((0, 2))
        x0, y0, x1, y1 = region.bounds
        out, need = [], n
        for _ in range(max_batches):
            cand = rng.uniform((x0, y0), (x1, y1), size=(max(4 * need, 64), 2))
            cand = cand[shapely.contains_xy(region, cand[:, 0], cand[:, 1])]
            out.append(cand[:need])
            need -= len(out[-1])
            if need <= 0:
                break
        return np.concatenate(out) if out else np.zeros((0, 2))


@functools.cache
def _code_digest() -> str:
    """This module's source: a change to how the graph is built makes every cached graph a miss."""
    return digest(Path(__file__).read_bytes())


class GoalDistance:
    """Geodesic distance to one fixed target from any point, with one search done up front."""

    def __init__(self, nav: NavigationMap, target, discs: tuple[Disc, ...]):
        self.nav, self.discs = nav, discs
        self.target = nav.snap(target, discs)
        self.graph = nav._graph(discs)
        if self.target is None:
            self.node_dist = np.full(len(self.graph.nodes), np.inf)
        else:
            self.node_dist, _ = self.graph.from_point(self.target)

    def __call__(self, p) -> float:
        if self.target is None:
            return math.inf
        p = self.nav.snap(p, self.discs)
        if p is None:
            return math.inf
        if self.graph.sees(p, self.target):
            return float(math.dist(p, self.target))
        idx, w = self.graph.visible_from(p)
        return float(np.min(self.node_dist[idx] + w)) if len(idx) else math.inf
