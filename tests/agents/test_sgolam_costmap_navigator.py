"""The planning grid (inflation, coarsening, changed cells) and the incremental navigator."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from sgolam_cli.agents.base import TaskInfo
from sgolam_cli.agents.sgolam.camera import PinholeCamera
from sgolam_cli.agents.sgolam import config
from sgolam_cli.agents.sgolam.config import MappingConfig, PlannerConfig
from sgolam_cli.agents.sgolam.costmap import CostMap, block_any, _occupied_phases, kernel_shares, sampled_dilate
from sgolam_cli.agents.sgolam.mapping import OccupancyMap
from sgolam_cli.agents.sgolam.navigator import PLANNERS, Navigator

CAMERA = PinholeCamera.from_task(TaskInfo(goals=(0,)))
EVERYTHING = (slice(0, 60), slice(0, 60))


def small_map() -> OccupancyMap:
    """A 6 x 6 m map of 10 cm cells, all observed free."""
    occupancy = OccupancyMap(MappingConfig(map_size=60), CAMERA)
    occupancy.seen[:] = True
    occupancy.bbox = (0, 60, 0, 60)
    return occupancy


def test_a_planning_cell_is_blocked_when_its_centre_is_within_the_inflation_of_an_occupied_cell():
    occupancy = small_map()
    occupancy.evidence[30, 30] = 1.0  # the square x, y in [-0.05, 0.05] m
    costmap = CostMap(PlannerConfig(downsample=2, obstacle_inflation=0.1, unknown_cost=2.0), occupancy.frame)
    rows, cols = costmap.refresh(occupancy, *EVERYTHING)
    # Planning centres sit on map-cell corners: (15, 15) at map (30.5, 30.5) touches the square;
    # (14, 15) and (15, 14) are 0.1 m from it; (14, 14) is 0.14 m away, (16, 15) 0.2 m.
    assert np.argwhere(costmap.blocked).tolist() == [[14, 15], [15, 14], [15, 15]]
    assert (costmap.cost[~costmap.blocked] == 1.0).all()  # known free
    assert len(rows) == 30 * 30  # every cell went from unknown (2.0) to something else
    assert costmap.refresh(occupancy, *EVERYTHING)[0].size == 0  # nothing changed since


def test_at_full_resolution_the_rule_is_the_entrys_one_cell_dilation():
    occupancy = small_map()
    occupancy.evidence[30, 30] = 1.0
    costmap = CostMap(PlannerConfig(downsample=1, obstacle_inflation=0.1), occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    assert np.argwhere(costmap.blocked).tolist() == [[r, c] for r in (29, 30, 31) for c in (29, 30, 31)]


def test_coarsening_keeps_a_door_open():
    occupancy = small_map()
    occupancy.evidence[:, 30] = 1.0  # a wall at x = 0 with a 0.8 m door: rows 26..33 open
    occupancy.evidence[26:34, 30] = 0.0
    costmap = CostMap(PlannerConfig(downsample=2, obstacle_inflation=0.1), occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    assert not costmap.blocked[13:17, 15].all()  # the door's planning cells: some stay open
    assert costmap.blocked[:12, 15].all() and costmap.blocked[18:, 15].all()


def test_soft_inflation_adds_cost_that_falls_to_nothing_at_its_radius():
    occupancy = small_map()
    occupancy.evidence[:, 30] = 1.0  # a wall: its square spans x in [-0.05, 0.05] m
    config = PlannerConfig(downsample=1, obstacle_inflation=0.1, inflation_cost_radius=0.3, inflation_cost=4.0)
    costmap = CostMap(config, occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    row = costmap.cost[30]
    assert np.isinf(row[29:32]).all()  # within 0.1 m of the square: 0.05 m from it
    # Clearance 0.15, 0.25 m: the levels (0.1, 0.2] and (0.2, 0.3] cost 4 and 2 extra; 0.35 m: nothing.
    assert row[32] == row[28] == 5.0 and row[33] == row[27] == 3.0
    assert row[34] == row[26] == 1.0


def test_unknown_cells_cost_unknown_cost_and_changes_are_reported_once():
    occupancy = OccupancyMap(MappingConfig(map_size=60), CAMERA)
    costmap = CostMap(PlannerConfig(unknown_cost=3.0), occupancy.frame)
    assert (costmap.cost == 3.0).all()
    occupancy.mark_occupied(0.0, 0.0)
    rows, cols = costmap.refresh(occupancy, *occupancy.take_dirty())
    # Map cell (30, 30): the planning cells whose centres are within 0.1 m of its square.
    assert set(zip(rows.tolist(), cols.tolist())) == {(14, 15), (15, 14), (15, 15)}
    assert costmap.refresh(occupancy, *occupancy.take_dirty())[0].size == 0


@pytest.mark.parametrize("step", [1, 2, 3])
def test_the_sampled_dilation_is_cv2s_dilation_at_the_sampled_cells(step):
    generator = np.random.default_rng(step)
    for _ in range(40):
        image = (generator.random(generator.integers(1, 40, 2)) < 0.1).astype(np.uint8)
        kernel = (generator.random(generator.integers(1, 12, 2)) < 0.5).astype(np.uint8)
        kernel[tuple(generator.integers(0, kernel.shape))] = 1  # cv2 reads an empty kernel as 3 x 3
        anchor = int(generator.integers(0, min(kernel.shape)))
        start = tuple(int(generator.integers(0, max(side - step + 1, 1))) for side in image.shape)
        shape = tuple(max((side - first) // step, 0) for side, first in zip(image.shape, start))
        full = cv2.dilate(image, kernel, anchor=(anchor, anchor))
        expected = full[start[0]::step, start[1]::step][:shape[0], :shape[1]]
        shares = kernel_shares(kernel, anchor, start, step)
        got = sampled_dilate(_occupied_phases(image, step), shares, np.zeros(shape, np.uint8))
        assert np.array_equal(got, expected)


def test_block_any_is_the_max_over_each_block():
    cells = np.random.default_rng(0).random((12, 18)) < 0.05
    assert np.array_equal(block_any(cells, 3), cells.reshape(4, 3, 6, 3).max(axis=(1, 3)))


def test_nearest_passable_and_map_cells():
    occupancy = small_map()
    occupancy.evidence[20:40, 30] = 1.0
    costmap = CostMap(PlannerConfig(), occupancy.frame)
    costmap.refresh(occupancy, *EVERYTHING)
    assert not costmap.passable(15, 15)
    row, col = costmap.nearest_passable(15.0, 15.2, 3)
    assert costmap.passable(row, col) and (row, col) == (15, 16)  # map columns 29..31 are blocked
    assert costmap.map_cell(15, 15) == (30.5, 30.5)


def test_planning_cells_and_start_frame_points_convert_both_ways():
    costmap = CostMap(PlannerConfig(downsample=2), small_map().frame)  # 20 cm planning cells
    x, y = costmap.to_world(np.array([15, 10]), np.array([15, 20]))
    assert np.allclose(x, [0.05, 1.05]) and np.allclose(y, [-0.05, 0.95])
    assert costmap.to_cell(1.05, 0.95) == pytest.approx((10.0, 20.0))
    assert costmap.planning_box((29, 31, 0, 60), margin=1) == (13, 17, 0, 30)
    assert costmap.disc((2, 2), (5, 5), 0.2).sum() == 5  # the cell and its 4 straight neighbours


def test_every_planner_the_config_names_is_a_class_of_that_name():
    assert tuple(PLANNERS) == config.PLANNERS
    for name, planner in PLANNERS.items():
        assert planner.__module__.rsplit(".", 1)[1] == name  # one name: key, module and class
        assert planner.__name__.lower() == name.replace("_", "")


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


@pytest.mark.parametrize("planner", ["dstar_lite", "astar"])
def test_navigator_with_several_goal_cells_ends_at_the_cheapest_to_reach(planner):
    occupancy, costmap, navigator = plan_through_wall(planner)
    near, far = (26, 10), (3, 25)
    navigator.set_target(far, (far, near))
    assert navigator.plan(25.0, 5.0, (0, 30, 0, 30))
    assert list(navigator.walk())[-1] == near
    assert navigator.goal_cells == (far, near)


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


def test_tight_cells_are_those_within_the_sight_clearance():
    occupancy = small_map()
    occupancy.evidence[:, 30] = 1.0
    for sight in (0.0, 0.2, 0.25):  # none, a level's radius (reused), and one of its own
        config = PlannerConfig(downsample=1, obstacle_inflation=0.1, inflation_cost_radius=0.3,
                               inflation_cost=4.0, sight_clearance=sight)
        costmap = CostMap(config, occupancy.frame)
        costmap.refresh(occupancy, *EVERYTHING)
        expected = {0.0: (29, 32), 0.2: (28, 33), 0.25: (27, 34)}[sight]  # columns, half-open
        assert np.flatnonzero(costmap.tight[30]).tolist() == list(range(*expected))
        assert (costmap.tight >= costmap.blocked).all()
