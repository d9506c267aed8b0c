"""The planning grid (inflation, coarsening, changed cells) and the incremental navigator."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sgolam_cli.agents.base import TaskInfo
from sgolam_cli.agents.sgolam.camera import PinholeCamera
from sgolam_cli.agents.sgolam.config import MappingConfig, PlannerConfig
from sgolam_cli.agents.sgolam.costmap import CostMap
from sgolam_cli.agents.sgolam.mapping import OccupancyMap
from sgolam_cli.agents.sgolam.navigator import Navigator

CAMERA = PinholeCamera.from_task(TaskInfo(goals=(0,)))
EVERYTHING = (slice(0, 60), slice(0, 60))


def small_map() -> OccupancyMap:
    """A 6 x 6 m map of 10 cm cells, all observed free."""
    occupancy = OccupancyMap(MappingConfig(map_size=60), CAMERA)
    occupancy.seen[:] = True
    occupancy.bbox = (0, 60, 0, 60)
    return occupancy


def test_one_occupied_cell_blocks_its_inflated_coarse_neighbourhood():
    occupancy = small_map()
    occupancy.evidence[30, 30] = 1.0
    costmap = CostMap(PlannerConfig(downsample=2, obstacle_inflation=0.1, unknown_cost=2.0), occupancy.frame)
    rows, cols = costmap.refresh(occupancy, *EVERYTHING)
    # Inflated: map cells 29..31 in both axes, i.e. planning cells 14..15.
    assert np.argwhere(costmap.blocked).tolist() == [[14, 14], [14, 15], [15, 14], [15, 15]]
    assert np.isinf(costmap.cost[14:16, 14:16]).all()
    assert (costmap.cost[~costmap.blocked] == 1.0).all()  # known free
    assert len(rows) == 30 * 30  # every cell went from unknown (2.0) to something else
    assert costmap.refresh(occupancy, *EVERYTHING)[0].size == 0  # nothing changed since


def test_unknown_cells_cost_unknown_cost_and_changes_are_reported_once():
    occupancy = OccupancyMap(MappingConfig(map_size=60), CAMERA)
    costmap = CostMap(PlannerConfig(unknown_cost=3.0), occupancy.frame)
    assert (costmap.cost == 3.0).all()
    occupancy.mark_occupied(0.0, 0.0)
    rows, cols = costmap.refresh(occupancy, *occupancy.take_dirty())
    # Map cell (30, 30) inflated to 29..31: planning cells 14 and 15 in each axis.
    assert set(zip(rows.tolist(), cols.tolist())) == {(14, 14), (14, 15), (15, 14), (15, 15)}
    assert costmap.refresh(occupancy, *occupancy.take_dirty())[0].size == 0


def test_nearest_passable_and_map_cells():
    occupancy = small_map()
    occupancy.evidence[20:40, 30] = 1.0
    costmap = CostMap(PlannerConfig(), occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    assert not costmap.passable(15, 15)
    row, col = costmap.nearest_passable(15.0, 15.2, 3)
    assert costmap.passable(row, col) and (row, col) == (15, 16)  # map columns 29..31 are blocked
    assert costmap.map_cell(15, 15) == (30.5, 30.5)


def plan_through_wall(planner: str):
    occupancy = small_map()
    occupancy.evidence[10:60, 30] = 1.0  # a wall at x = 0, open for y > 2 m
    costmap = CostMap(PlannerConfig(planner=planner), occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    navigator = Navigator(PlannerConfig(planner=planner), costmap)
    navigator.set_target((25, 25))
    return occupancy, costmap, navigator


@pytest.mark.parametrize("planner", ["dstar_lite", "astar"])
def test_navigator_plans_around_a_wall_and_replans_after_a_change(planner):
    occupancy, costmap, navigator = plan_through_wall(planner)
    assert navigator.plan(25.0, 5.0, (0, 30, 0, 30))
    path = list(navigator.walk())
    assert path[0] == (25, 5) and path[-1] == (25, 25)
    assert min(row for row, _ in path) <= 4  # around the wall's end at row 5 (map row 10)
    assert not any(costmap.blocked[cell] for cell in path)
    occupancy.evidence[0:10, 30] = 1.0  # the gap closes
    navigator.apply_changes(*costmap.refresh(occupancy, *EVERYTHING))
    assert not navigator.plan(25.0, 5.0, (0, 30, 0, 30))


def test_navigator_keeps_its_search_while_the_agent_walks_and_rebuilds_for_a_new_target():
    _, _, navigator = plan_through_wall("dstar_lite")
    navigator.plan(25.0, 5.0, (0, 30, 0, 30))
    path = list(navigator.walk())
    for row, col in path[1:4]:
        assert navigator.plan(float(row), float(col), (0, 30, 0, 30))
    assert navigator.rebuilds == 1
    navigator.set_target((20, 25))
    assert navigator.plan(*map(float, path[3]), (0, 30, 0, 30))
    assert navigator.rebuilds == 2


def test_navigator_starts_from_the_nearest_open_cell_when_the_agent_is_inside_inflation():
    _, costmap, navigator = plan_through_wall("dstar_lite")
    assert not costmap.passable(20, 15)
    assert navigator.plan(20.0, 15.0, (0, 30, 0, 30))
    assert navigator.start in ((20, 14), (20, 16), (19, 14), (21, 14), (19, 16), (21, 16))
    assert next(navigator.walk()) == navigator.start


def test_navigator_window_grows_with_the_known_area():
    occupancy = OccupancyMap(MappingConfig(map_size=200), CAMERA)
    costmap = CostMap(PlannerConfig(window_margin=1.0), occupancy.frame)
    navigator = Navigator(PlannerConfig(window_margin=1.0), costmap)
    navigator.set_target((50, 60))
    assert navigator.plan(50.0, 50.0, (48, 52, 48, 52))
    assert navigator.rebuilds == 1
    assert navigator.plan(50.0, 50.0, (48, 52, 48, 54))  # still inside the margin
    assert navigator.rebuilds == 1
    assert navigator.plan(50.0, 50.0, (48, 52, 48, 80))  # the known area outgrew the window
    assert navigator.rebuilds == 2
    assert math.isfinite(len(list(navigator.walk())))
