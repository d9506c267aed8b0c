"""Occupancy mapping from synthetic depth images whose cells can be checked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sgolam_cli.agents.base import TaskInfo
from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import MappingConfig
from sgolam_cli.agents.sgolam.mapping import FREE, OCCUPIED, UNKNOWN, MapFrame, OccupancyMap, _run_starts

CAMERA = PinholeCamera.from_task(TaskInfo(goals=(0,)))  # 256 x 256, 79 deg, 0.88 m, 10 m
O = 550 // 2  # the start cell's row and column


def view(wall: float | None = None, ceiling: float | None = 2.5) -> np.ndarray:
    """Returns the z-depth of a level camera before a wall (a plane at z = wall) over a floor."""
    up = CAMERA.up_per_depth[:, None] * np.ones((1, CAMERA.width))
    with np.errstate(divide="ignore"):
        depth = np.where(up < 0, CAMERA.camera_height / -up, np.inf)
        if ceiling is not None:
            depth = np.minimum(depth, np.where(up > 0, (ceiling - CAMERA.camera_height) / up, np.inf))
    if wall is not None:
        depth = np.minimum(depth, wall)
    return np.minimum(depth, CAMERA.max_depth).astype(np.float32)


def test_intrinsics_follow_the_hfov():
    assert CAMERA.focal == pytest.approx(128 / math.tan(math.radians(39.5)))
    assert CAMERA.focal == pytest.approx(155.3, abs=0.05)


def test_a_wall_3m_ahead_occupies_one_column_of_cells_across_the_view():
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    occupancy.integrate(view(wall=3.0), Pose(0.0, 0.0, 0.0))
    states = occupancy.states()
    occupied = np.argwhere(states == OCCUPIED)
    assert set(occupied[:, 1]) == {O + 30}  # x = 3.0 m at 0.1 m cells
    half_width = 3.0 * math.tan(math.radians(39.5)) / 0.1  # 24.7 cells
    assert occupied[:, 0].min() == O - round(half_width) and occupied[:, 0].max() == O + round(half_width)
    assert (states[O, O:O + 30] == FREE).all()  # the ray to the wall is free
    assert (states[O, O + 31:] == UNKNOWN).all()  # behind the wall: nothing known
    assert (states[:, :O] == UNKNOWN).all()  # behind the camera


def test_floor_only_view_marks_free_space_and_no_obstacle():
    occupancy = OccupancyMap(MappingConfig(max_range=5.0), CAMERA)
    occupancy.integrate(view(ceiling=None), Pose(0.0, 0.0, 0.0))
    states = occupancy.states()
    assert not (states == OCCUPIED).any()
    assert (states[O, O:O + 49] == FREE).all()  # straight ahead up to max_range (5 m)
    assert (states[O, O + 51:] == UNKNOWN).all()
    x, y = MapFrame(0.1, 550).to_world(*np.nonzero(states == FREE))
    assert np.hypot(x, y).max() <= 5.0 + 0.1  # nothing beyond the range
    far = np.hypot(x, y) > 0.5  # rasterising the fan's apex touches cells beside the camera
    assert (np.abs(np.arctan2(y[far], x[far])) <= math.radians(39.5) + 0.05).all()  # inside the view


def test_no_return_rays_carve_only_when_asked():
    nothing = np.full((256, 256), CAMERA.max_depth, np.float32)
    carving = OccupancyMap(MappingConfig(carve_no_return=True), CAMERA)
    carving.integrate(nothing, Pose(0.0, 0.0, 0.0))
    assert (carving.states()[O, O:O + 49] == FREE).all()
    silent = OccupancyMap(MappingConfig(carve_no_return=False), CAMERA)
    silent.integrate(nothing, Pose(0.0, 0.0, 0.0))
    assert not silent.seen.any()


def test_zero_depth_says_nothing():
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    occupancy.integrate(np.zeros((256, 256), np.float32), Pose(0.0, 0.0, 0.0))
    assert not occupancy.seen.any()
    assert occupancy.take_dirty() == (slice(0, 0), slice(0, 0))


def test_registration_uses_gps_and_counter_clockwise_compass():
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    # At x = 1, y = 2 facing +y (left of the start heading): the wall is the line y = 5.
    occupancy.integrate(view(wall=3.0), Pose(1.0, 2.0, math.pi / 2))
    occupied = np.argwhere(occupancy.states() == OCCUPIED)
    assert set(occupied[:, 0]) == {O - 50}  # y = 5 m is 50 rows up
    assert occupied[:, 1].min() == O + 10 - 25 and occupied[:, 1].max() == O + 10 + 25


def test_obstacle_band_ignores_points_above_it():
    # A wall 2 m ahead, seen only above 1 m (something transparent below): out of a 0.28-0.88 band.
    depth = view(wall=2.0)
    height = CAMERA.camera_height + CAMERA.up_per_depth[:, None] * depth
    depth = np.where((height < 1.0) & (depth == 2.0), CAMERA.max_depth, depth).astype(np.float32)
    low_band = OccupancyMap(MappingConfig(), CAMERA)
    low_band.integrate(depth, Pose(0.0, 0.0, 0.0))
    assert not (low_band.states() == OCCUPIED).any()
    high_band = OccupancyMap(MappingConfig(obstacle_min_height=0.28, obstacle_max_height=1.5), CAMERA)
    high_band.integrate(depth, Pose(0.0, 0.0, 0.0))
    assert set(np.argwhere(high_band.states() == OCCUPIED)[:, 1]) == {O + 20}


@pytest.mark.parametrize("update, cleared", [("sticky", False), ("logodds", True)])
def test_a_vanished_obstacle_clears_only_with_logodds(update, cleared):
    occupancy = OccupancyMap(MappingConfig(occupancy_update=update), CAMERA)
    pose = Pose(0.0, 0.0, 0.0)
    occupancy.integrate(view(wall=3.0), pose)
    assert occupancy.states()[O, O + 30] == OCCUPIED
    for _ in range(4):  # the wall is gone: the floor runs on
        occupancy.integrate(view(), pose)
    assert occupancy.states()[O, O + 30] == (FREE if cleared else OCCUPIED)


def test_strides_keep_the_wall_where_it_is():
    occupancy = OccupancyMap(MappingConfig(row_stride=4, column_stride=2), CAMERA)
    occupancy.integrate(view(wall=3.0), Pose(0.0, 0.0, 0.0))
    occupied = np.argwhere(occupancy.states() == OCCUPIED)
    assert set(occupied[:, 1]) == {O + 30}
    assert len(occupied) >= 50  # still every cell across the view (the last column is skipped)


@pytest.mark.parametrize("x", [0.0, -25.0])  # -25 m: the window is clipped at the map's edge
def test_the_first_pixel_of_each_equal_depth_run_gives_every_cell_of_the_run(x):
    generator = np.random.default_rng(7)
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    for _ in range(5):
        # Walls: one depth per column over random row runs, some rounded to share depths.
        depth = np.repeat(generator.uniform(0.3, 6.0, (1, CAMERA.width)), CAMERA.height, axis=0)
        noisy = generator.random(depth.shape) < 0.3
        depth[noisy] = np.round(generator.uniform(0.3, 6.0, noisy.sum()), 1)
        depth = depth.astype(np.float32)
        mask = generator.random(depth.shape) < 0.6
        pose = Pose(x, generator.uniform(-1, 1), generator.uniform(-math.pi, math.pi))
        rows, cols = occupancy.window_around(pose.x, pose.y, occupancy._reach_cells)
        raster = occupancy._map_raster(pose, rows, cols, (rows.stop - rows.start, cols.stop - cols.start))
        _, all_cells = occupancy._window_cells(depth, np.flatnonzero(mask), raster)
        starts = np.flatnonzero(_run_starts(mask, depth))
        assert starts.size < mask.sum()
        _, start_cells = occupancy._window_cells(depth, starts, raster)
        assert np.array_equal(np.unique(start_cells), np.unique(all_cells))


def test_clear_disc_frees_the_agents_cell_and_dirty_window_covers_changes():
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    occupancy.mark_occupied(0.0, 0.0)
    assert occupancy.states()[O, O] == OCCUPIED
    occupancy.take_dirty()
    occupancy.clear_disc(0.0, 0.0, 0.05)
    assert occupancy.states()[O, O] == FREE
    rows, cols = occupancy.take_dirty()
    assert rows.start <= O < rows.stop and cols.start <= O < cols.stop
    assert occupancy.take_dirty() == (slice(0, 0), slice(0, 0))


def test_map_frame_round_trips():
    frame = MapFrame(0.1, 550)
    rows, cols = frame.to_index(np.array([0.0, 1.04, -2.0]), np.array([0.0, 0.5, 1.26]))
    assert rows.tolist() == [O, O - 5, O - 13] and cols.tolist() == [O, O + 10, O - 20]
    x, y = frame.to_world(rows, cols)
    assert x.tolist() == pytest.approx([0.0, 1.0, -2.0]) and y.tolist() == pytest.approx([0.0, 0.5, 1.3])


def test_sight_lines_and_clear_runs_stop_at_occupied_cells():
    occupancy = OccupancyMap(MappingConfig(), CAMERA)
    for y in np.arange(-0.5, 0.51, 0.05):  # a wall across +x at x = 1 m, 1 m wide
        occupancy.mark_occupied(1.0, float(y))
    points = np.array([[0.0, 0.0], [0.0, 2.0], [1.5, 0.0]])
    assert occupancy.in_sight(points, (2.0, 0.0), 0.3).tolist() == [False, True, True]
    assert occupancy.in_sight(points[:1], (1.2, 0.0), 0.3).tolist() == [True]  # the wall is the last 0.3 m
    run = occupancy.clear_run(0.0, 0.0, 0.0, 2.0, 0.18)  # sampled every half cell: the wall's cell is 0.95..1.05 m
    assert 0.95 - 0.18 <= run <= 1.0 - 0.18 + 1e-9
    assert occupancy.clear_run(0.0, 0.0, math.pi / 2, 2.0, 0.18) == 2.0


def _march_reference(depth: np.ndarray, config: MappingConfig) -> set[tuple[int, int]]:
    """The entry's vacant points placed one by one (no binning): every pixel's points at 3 %,
    6 %, ..., 99 % of its depth, kept where their height is within the obstacle band and their
    ground distance within max_range; the agent at the start cell facing +x."""
    z = depth[:, :, None] * (0.03 * np.arange(1, 34))  # (rows, columns, fractions)
    height = CAMERA.camera_height + CAMERA.up_per_depth[:, None, None] * z
    left = -CAMERA.right_per_depth[None, :, None] * z
    keep = ((height >= config.obstacle_min_height) & (height <= config.obstacle_max_height) & (z > 0)
            & (np.hypot(z, left) <= config.max_range))
    rows = O - np.rint(left[keep] / config.cell_size).astype(int)
    cols = O + np.rint(z[keep] / config.cell_size).astype(int)
    return set(zip(rows.tolist(), cols.tolist()))


@pytest.mark.parametrize("band_top", [0.88, 0.6, 1.2])  # at, below and above the camera
def test_band_samples_mark_the_entrys_march_points_only(band_top):
    # A wall 4 m ahead over a floor: the floor rays are free only while they are in the band
    # (to 0.6 / 0.88 of their length at the entry's band), the wall rays all the way; floor
    # points mark nothing.
    config = MappingConfig(free_space="band_samples", obstacle_max_height=band_top)
    depth = view(wall=4.0)
    occupancy = OccupancyMap(config, CAMERA)
    occupancy.integrate(depth, Pose(0.0, 0.0, 0.0))
    states = occupancy.states()
    occupied = {tuple(cell) for cell in np.argwhere(states == OCCUPIED)}
    free = {tuple(cell) for cell in np.argwhere(states == FREE)}
    reference = _march_reference(depth, config) - occupied
    assert len(free ^ reference) <= 0.01 * len(reference)  # binned every 2 mm: a few border cells move
    if band_top == 0.88:
        # Straight on, the wall's rays leave a gap where their points are 12 cm apart: 3.84, 3.96 m.
        assert states[O, O + 38] == FREE and states[O, O + 39] == UNKNOWN and states[O, O + 40] == OCCUPIED


def test_band_samples_carry_free_space_over_low_furniture_where_the_fan_stops():
    # A 0.5 m high box top 1.5 m ahead under the view's lower rows: rays over it (in the band)
    # mark the floor behind it free for the entry; the fan stops at the nearest obstacle point.
    depth = view(wall=4.0)
    up = CAMERA.up_per_depth[:, None] * np.ones((1, CAMERA.width))
    with np.errstate(divide="ignore"):
        to_box_top = np.where(up < 0, (0.5 - CAMERA.camera_height) / up, np.inf)
    box = (to_box_top >= 1.5) & (to_box_top <= 2.0)
    depth = np.where(box, to_box_top, depth).astype(np.float32)
    behind = (O, O + 25)  # 2.5 m ahead, straight on: past the box, before the wall
    fan = OccupancyMap(MappingConfig(floor_max_height=0.0), CAMERA)  # the fan alone, no floor points
    fan.integrate(depth, Pose(0.0, 0.0, 0.0))
    entry = OccupancyMap(MappingConfig(free_space="band_samples"), CAMERA)
    entry.integrate(depth, Pose(0.0, 0.0, 0.0))
    assert fan.states()[behind] == UNKNOWN
    assert entry.states()[behind] == FREE
