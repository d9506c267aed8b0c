"""Occupancy mapping from synthetic depth images whose cells can be checked by hand."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from sgolam_cli.agents.base import TaskInfo
from sgolam_cli.agents.sgolam.camera import PinholeCamera, Pose
from sgolam_cli.agents.sgolam.config import MappingConfig, load_config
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


# Registration "entry_warp": the entry's egocentric grids (100 x 100 cells of 10 cm, rows backward
# and columns to the right of the camera, which sits at the corner between the centre cells),
# turned by the heading with bilinear interpolation and quantised into the map.
WARP = MappingConfig(free_space="band_samples", registration="entry_warp")


# (agent, camera [m], camera [cells]): at (0.123, -0.234) the agent is in cell (277, 276), and
# entry_warp puts the camera at that cell's forward-left corner; at (0.25, 0.25) the agent is on
# a corner already, where the camera stays (the entry's floor of a whole number of cells).
CORNERS = [((0.123, -0.234), (0.15, -0.15), (276.5, 276.5)), ((0.25, 0.25), (0.25, 0.25), (272.5, 277.5))]


@pytest.mark.parametrize("agent, camera, corner", CORNERS)
@pytest.mark.parametrize("yaw, stray", [(0.0, (49.5, -49.5)), (math.pi / 2, (49.5, 49.5)), (math.pi, (-49.5, 49.5)),
                                        (-math.pi / 2, (-49.5, -49.5))])
def test_entry_warp_at_right_angles_is_the_exact_map_seen_from_the_cells_corner(agent, camera, corner, yaw, stray):
    # A turn by a right angle keeps every egocentric cell on a map cell: the map is the exact
    # one, taken from the camera's corner.
    depth = view(wall=3.03)  # all within 5 m of ground distance: the disc and the square agree
    warped = OccupancyMap(WARP, CAMERA)
    warped.integrate(depth, Pose(*agent, yaw))
    exact = OccupancyMap(MappingConfig(free_space="band_samples"), CAMERA)
    exact.integrate(depth, Pose(*camera, yaw))
    want = exact.states()
    assert (want == OCCUPIED).sum() > 40 and (want == FREE).sum() > 500
    # And the entry's stray vacant cell, the grid's last: 4.95 m behind and to the right.
    cell = (int(corner[0] + stray[0]), int(corner[1] + stray[1]))
    assert want[cell] == UNKNOWN
    want[cell] = FREE
    assert np.array_equal(warped.states(), want)


def test_entry_warp_samples_as_torchs_grid_sample_at_30_degrees():
    # One occupied egocentric cell, (40, 55): 9.5 cells ahead of the camera and 5.5 to its right.
    # The agent at the start, turned 30 degrees left: the camera at the corner (274.5, 275.5).
    # Want: F.grid_sample's values (bilinear, zeros padding, align_corners False) through the
    # entry's Registration.forward (gps (0, 0), compass pi / 6), run once with torch 2.x on a CPU;
    # by hand for (275, 286), 0.5 cells right of the camera and 10.5 ahead: grid row 49.5 + 0.5 *
    # 0.5 - cos 30 * 10.5 = 40.6567, column 49.5 + cos 30 * 0.5 + 0.5 * 10.5 = 55.1830, so the
    # weight of (40, 55) is (1 - 0.6567) * (1 - 0.1830) = 0.2804.
    occupancy = OccupancyMap(WARP, CAMERA)
    occupied = np.zeros(occupancy._ego.shape, bool)
    occupied[40, 55] = True
    rows, cols, vacant, values = occupancy._warped(np.zeros_like(occupied), occupied, Pose(0.0, 0.0, math.pi / 6))
    assert not vacant.any()
    got = {(int(r) + rows.start, int(c) + cols.start): float(values[r, c]) for r, c in np.argwhere(values > 1e-3)}
    want = {(274, 287): 0.2375, (275, 287): 0.2506, (274, 286): 0.2673, (275, 286): 0.2804}
    assert got.keys() == want.keys()
    assert [got[cell] for cell in want] == pytest.approx(list(want.values()), abs=2e-4)


def _wall_at_30_degrees(occupancy: OccupancyMap, vacant: np.ndarray | None = None) -> None:
    """Registers a one-cell wall across the egocentric grid (row 19, 3.05 m ahead; columns 20
    to 79), with the agent at the start turned 30 degrees left."""
    wall = np.zeros(occupancy._ego.shape, bool)
    wall[19, 20:80] = True
    occupancy._register_warped(np.zeros_like(wall) if vacant is None else vacant, wall, Pose(0.0, 0.0, math.pi / 6))


def test_entry_warp_breaks_a_one_cell_wall_at_30_degrees_where_the_quantisation_says():
    occupancy = OccupancyMap(WARP, CAMERA)
    _wall_at_30_degrees(occupancy)
    states = occupancy.states()
    # The map cell (row, col) is read at grid row 49.5 + right / 2 - cos 30 * ahead and column
    # 49.5 + cos 30 * right + ahead / 2, where right = row - 274.5 and ahead = col - 275.5 cells;
    # along the wall a full grid row gives the tent 1 - |grid row - 19|: above 0.6 occupied,
    # from 0.3 free, below unknown.
    rows, cols = np.mgrid[0:550, 0:550]
    right, ahead = rows - 274.5, cols - 275.5
    grid_row = 49.5 + right / 2 - math.cos(math.pi / 6) * ahead
    grid_col = 49.5 + math.cos(math.pi / 6) * right + ahead / 2
    tent = np.maximum(1 - np.abs(grid_row - 19), 0)
    along = (grid_col >= 20) & (grid_col <= 79)
    want = np.where(tent > 0.6, OCCUPIED, np.where(tent >= 0.3, FREE, UNKNOWN))
    assert np.array_equal(states[along], want[along])
    assert not states[(grid_col < 19) | (grid_col > 80)].any()
    # By hand: at row 236 the wall passes between two cells, each at 0.58 and 0.56 of it (grid
    # rows 19.4247 and 18.5587): a hole, free; at row 238 a cell at 0.69 holds it, its neighbour
    # at 0.44 is free beside it; at row 237 a cell at 0.94 holds it, the cells either side (0.08,
    # 0.19) stay unknown.
    assert states[236, 287:291].tolist() == [UNKNOWN, FREE, FREE, UNKNOWN]
    assert states[238, 288:292].tolist() == [UNKNOWN, FREE, OCCUPIED, UNKNOWN]
    assert states[237, 287:291].tolist() == [UNKNOWN, UNKNOWN, OCCUPIED, UNKNOWN]
    # So the wall's occupied cells fall apart into pieces, bridged by free cells: holes that the
    # exact map of a straight wall never has.
    occupied = (states == OCCUPIED).astype(np.uint8)
    assert cv2.connectedComponents(occupied, connectivity=8)[0] - 1 == 5
    assert cv2.connectedComponents((states != UNKNOWN).astype(np.uint8), connectivity=8)[0] - 1 == 1
    exact = OccupancyMap(MappingConfig(free_space="band_samples"), CAMERA)
    exact.integrate(view(wall=3.03), Pose(0.0, 0.0, math.pi / 6))
    assert cv2.connectedComponents((exact.states() == OCCUPIED).astype(np.uint8), connectivity=8)[0] - 1 == 1


def test_entry_warp_takes_the_largest_of_map_vacant_and_occupied_then_quantises_at_0_3_and_0_6():
    occupancy = OccupancyMap(WARP, CAMERA)
    occupancy.mark_occupied(1.3, 3.9)  # (236, 288): this frame gives it 0.58 of the wall
    occupancy.clear_disc(1.4, 3.8, 0.0)  # (237, 289): free; this frame's wall is 0.94 there
    occupancy.clear_disc(-1.5, 3.5, 0.0)  # (240, 260): free; this frame gives it nothing
    vacant = np.zeros(occupancy._ego.shape, bool)
    vacant[20:50, 20:80] = True  # the floor between the camera and the wall
    _wall_at_30_degrees(occupancy, vacant)
    states = occupancy.states()
    # (cell): state, (vacant, occupied) values, worked out as in the test above.
    want = {
        (240, 290): FREE,  # (0.346, 0.307): the larger, free; their sum (0.65) would be occupied
        (239, 291): FREE,  # (0, 0.327): a blurred wall cell; swapped thresholds would occupy it
        (251, 298): UNKNOWN,  # (0, 0.264)
        (250, 297): OCCUPIED,  # (0, 0.631)
        (260, 280): FREE,  # (0.5, 0): open floor; swapped thresholds would leave it unknown
        (242, 272): FREE,  # (0.302, 0): the floor's edge
        (246, 265): UNKNOWN,  # (0.284, 0): the floor's edge erodes
        (236, 288): OCCUPIED,  # kept: the map's 1 is the largest
        (237, 289): OCCUPIED,  # free before, the wall now
        (240, 260): FREE,  # kept
    }
    assert {cell: int(states[cell]) for cell in want} == want


def test_entry_warp_bounds_the_points_by_its_square_not_by_ground_distance():
    # No return anywhere: the band's rays march to the edge of the view. The exact map stops at
    # 5 m of ground distance, the entry's grid at 5 m ahead, out to 6.4 m at the view's edges.
    nothing = np.full((256, 256), CAMERA.max_depth, np.float32)
    distances = {}
    for config in (MappingConfig(free_space="band_samples"), WARP):
        occupancy = OccupancyMap(config, CAMERA)
        occupancy.integrate(nothing, Pose(0.0, 0.0, 0.0))
        rows, cols = np.nonzero(occupancy.states() == FREE)
        x, y = MapFrame(0.1, 550).to_world(rows, cols)
        ahead = x > 0  # leaves out the entry's stray cell behind
        distances[config.registration] = (np.hypot(x, y)[ahead].max(), x.max())
    assert distances["exact"][0] <= 5.0 + 0.1
    assert distances["entry_warp"][0] > 6.0 and distances["entry_warp"][1] <= 5.0 + 0.05 + 0.1


def test_entry_warp_turns_the_whole_grid_into_the_map():
    # At 45 degrees the grid's corners are 70 cells from the camera: all of it lands in the map.
    occupancy = OccupancyMap(WARP, CAMERA)
    vacant = np.ones(occupancy._ego.shape, bool)
    occupancy._register_warped(vacant, np.zeros_like(vacant), Pose(0.0, 0.0, math.pi / 4))
    assert abs(int(occupancy.seen.sum()) - vacant.size) < 0.02 * vacant.size


def test_the_default_band_maps_a_toy_that_the_entrys_band_misses():
    # A kerb 0.2 m tall across the whole view, its face 1.5 m ahead: floor cushions and toys are
    # 0.06-0.25 m.
    depth = view(ceiling=None)
    height = CAMERA.camera_height + CAMERA.up_per_depth[:, None] * 1.5
    depth = np.where((height <= 0.2) & (depth > 1.5), 1.5, depth).astype(np.float32)
    occupied = {}
    for name in ("default", "paper"):
        occupancy = OccupancyMap(load_config(name).mapping, CAMERA)
        occupancy.integrate(depth, Pose(0.0, 0.0, 0.0))
        x, _ = occupancy.frame.to_world(*np.nonzero(occupancy.states() == OCCUPIED))
        occupied[name] = x
    assert occupied["default"].size and np.abs(occupied["default"] - 1.5).max() <= 0.1
    assert occupied["paper"].size == 0  # the entry's band starts at 0.28 m
    floor_only = OccupancyMap(load_config("default").mapping, CAMERA)
    floor_only.integrate(view(ceiling=None), Pose(0.0, 0.0, 0.0))
    assert not (floor_only.states() == OCCUPIED).any()  # 2 cm over floor_max_height: the floor stays free
