"""The cached static visibility graph: a hit answers exactly as a fresh build, and a changed
scene, a damaged entry or an entry of another region never gives a stale answer."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest

from sgolam_cli.world.nav.array_cache import ArrayCache
from sgolam_cli.world.nav.navigation import NavigationMap

NO_CACHE = ArrayCache(None)


def _geodesics(nav: NavigationMap, points: np.ndarray) -> list[float]:
    return [nav.geodesic(a, b) for a, b in itertools.combinations(points, 2)]


@pytest.fixture
def builds(monkeypatch) -> list[int]:
    """Counts the static graph builds (the cache's misses)."""
    count = []
    build = NavigationMap._static_edges
    monkeypatch.setattr(NavigationMap, "_static_edges", lambda self: count.append(1) or build(self))
    return count


def _points(nav: NavigationMap, n: int = 6) -> np.ndarray:
    return nav.sample_points(np.random.default_rng(3), n)


def test_hit_gives_the_fresh_build_exactly(house, tmp_path, builds):
    cache = ArrayCache(tmp_path)
    fresh = NavigationMap(house.free_floor(), cache=NO_CACHE)
    points = _points(fresh)
    first = NavigationMap(house.free_floor(), cache=cache)
    assert _geodesics(first, points) == _geodesics(fresh, points)
    assert len(builds) == 2 and len(list(tmp_path.iterdir())) == 1
    again = NavigationMap(house.free_floor(), cache=cache)
    assert _geodesics(again, points) == _geodesics(fresh, points)
    assert len(builds) == 2  # read, not built
    for name in ("edge_i", "edge_j"):
        assert getattr(again, name).dtype == getattr(fresh, name).dtype
        assert np.array_equal(getattr(again, name), getattr(fresh, name))


def test_moved_furniture_misses(house, tmp_path, builds):
    cache = ArrayCache(tmp_path)
    NavigationMap(house.free_floor(), cache=cache).edge_i
    table = house.furniture[0]
    moved_table = dataclasses.replace(table, footprint=tuple((x + 0.4, y + 0.3) for x, y in table.footprint))
    moved = dataclasses.replace(house, furniture=(moved_table, *house.furniture[1:]))
    nav = NavigationMap(moved.free_floor(), cache=cache)
    assert nav.graph_key() != NavigationMap(house.free_floor(), cache=cache).graph_key()
    points = _points(nav)
    assert _geodesics(nav, points) == _geodesics(NavigationMap(moved.free_floor(), cache=NO_CACHE), points)
    assert len(builds) == 3 and len(list(tmp_path.iterdir())) == 2


def test_agent_radius_is_part_of_the_key(house):
    assert (NavigationMap(house.free_floor(), 0.18, NO_CACHE).graph_key()
            != NavigationMap(house.free_floor(), 0.2, NO_CACHE).graph_key())


def test_damaged_entry_is_rebuilt_and_rewritten(house, tmp_path, builds):
    cache = ArrayCache(tmp_path)
    nav = NavigationMap(house.free_floor(), cache=cache)
    nav.edge_i
    path = cache.path(nav.graph_key())
    path.write_bytes(path.read_bytes()[:100])
    points = _points(nav)
    again = NavigationMap(house.free_floor(), cache=cache)
    assert _geodesics(again, points) == _geodesics(NavigationMap(house.free_floor(), cache=NO_CACHE), points)
    assert len(builds) == 3 and cache.get(nav.graph_key()) is not None  # rebuilt and stored whole again


def test_entry_of_other_nodes_or_bad_indices_is_a_miss(house, two_rooms, tmp_path, builds):
    cache = ArrayCache(tmp_path)
    nav = NavigationMap(house.free_floor(), cache=cache)
    other = NavigationMap(two_rooms.free_floor(), cache=NO_CACHE)
    forged = [{"nodes": other.nodes, "edge_i": other.edge_i, "edge_j": other.edge_j},
              {"nodes": nav.nodes, "edge_i": np.array([0]), "edge_j": np.array([len(nav.nodes)])}]
    for entry in forged:
        cache.put(nav.graph_key(), entry)
        builds.clear()
        assert np.array_equal(NavigationMap(house.free_floor(), cache=cache).edge_i,
                              NavigationMap(house.free_floor(), cache=NO_CACHE).edge_i)
        assert len(builds) == 2


def test_an_entry_with_an_edge_through_a_wall_is_a_miss(house, tmp_path, builds):
    """Forged edges would shorten geodesics: every cached edge must be one the build makes."""
    cache = ArrayCache(tmp_path)
    fresh = NavigationMap(house.free_floor(), cache=NO_CACHE)
    made = set(zip(fresh.edge_i.tolist(), fresh.edge_j.tolist()))
    extra = next((i, j) for i in range(len(fresh.nodes)) for j in range(i + 1, len(fresh.nodes)) if (i, j) not in made)
    cache.put(fresh.graph_key(), {"nodes": fresh.nodes, "edge_i": np.append(fresh.edge_i, extra[0]),
                                  "edge_j": np.append(fresh.edge_j, extra[1])})
    builds.clear()
    nav = NavigationMap(house.free_floor(), cache=cache)
    points = _points(nav)
    assert _geodesics(nav, points) == _geodesics(fresh, points)
    assert len(builds) == 1  # the forged entry was not used: the graph was built again


def test_switched_off_writes_nothing(house, tmp_path, monkeypatch):
    monkeypatch.setenv("SGOLAM_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("SGOLAM_NO_CACHE", "1")
    NavigationMap(house.free_floor()).edge_i
    assert not any(tmp_path.iterdir())
    monkeypatch.delenv("SGOLAM_NO_CACHE")
    NavigationMap(house.free_floor()).edge_i
    assert [p.name for p in tmp_path.iterdir()] == ["navigation"]
