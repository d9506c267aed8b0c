"""The scene-affine scheduler of the workers, and the agent-map panel of the videos (no renderer)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import pytest

from sgolam_cli.eval.pictures.agent_map import AGENT_BGR, MAP_FRONTIER, agent_map_panel, map_window
from sgolam_cli.eval.pictures.episode import MAP_TITLE_PX, beside_agent_map
from sgolam_cli.eval.workers.scheduler import RunStopped, SceneScheduler, dispatch


@dataclass(frozen=True)
class FakeEpisode:
    episode_id: str
    scene_id: str


def items(scenes: str) -> list:
    """'aab' -> [(0, a), (1, a), (2, b)]."""
    return [(i, FakeEpisode(f"e{i}", s)) for i, s in enumerate(scenes)]


def drain(scheduler: SceneScheduler, order: list[int]) -> list[tuple[int, str]]:
    """Ask for work for workers in this order until nothing is left: (worker, scene) per hand-out."""
    out = []
    for worker in order:
        item = scheduler.next_for(worker)
        if item is not None:
            out.append((worker, item[1].scene_id))
    return out


class BatchPool:
    """A pool of two workers whose episodes all finish at once, in one wait() batch."""

    size = 2

    def __init__(self):
        self.running, self.submitted, self.closed = [], [], None

    def submit(self, worker, index, episode):
        self.running.append((worker, index))
        self.submitted.append(index)

    def wait(self):
        batch, self.running = self.running, []
        return [(worker, index) for worker, index in batch]  # the "outcome" is the index

    def close(self, graceful):
        self.closed = graceful


def test_a_stopped_run_starts_nothing_new_and_loses_none_of_a_batch():
    pool, done = BatchPool(), []

    def on_done(index):
        done.append(index)
        if index == 0:
            raise RunStopped("stop")

    try:
        dispatch(pool, items("aabb"), on_done)
        raise AssertionError("RunStopped was not raised again")
    except RunStopped:
        pass
    assert done == [0, 2]  # 2 came back in the same batch as 0 and is still handed on
    assert pool.submitted == [0, 2] and pool.closed is True  # nothing new started; workers let go


def test_each_worker_keeps_its_scene_while_it_has_episodes():
    s = SceneScheduler(items("abab" + "cc"))
    handed = drain(s, [0, 1, 0, 1, 0, 1, 0, 1])
    assert handed == [(0, "a"), (1, "b"), (0, "a"), (1, "b"), (0, "c"), (1, "c")]
    assert s.next_for(0) is None


def test_idle_workers_share_the_largest_scene_at_the_end():
    s = SceneScheduler(items("aaaa" + "b"))
    assert drain(s, [0, 1, 1, 0, 1, 0]) == [(0, "a"), (1, "b"), (1, "a"), (0, "a"), (1, "a")]


def test_every_item_is_handed_out_once_in_file_order_within_a_scene():
    rng = np.random.default_rng(3)
    its = items("".join(rng.choice(list("abcde"), 40)))
    s = SceneScheduler(its)
    got = []
    while (item := s.next_for(int(rng.integers(3)))) is not None:
        got.append(item)
    assert sorted(i for i, _ in got) == list(range(40))
    for scene in "abcde":
        indices = [i for i, e in got if e.scene_id == scene]
        assert indices == sorted(indices)


def map_state() -> dict:
    m, factor = 120, 4
    occupancy = np.zeros((m, m), np.uint8)
    occupancy[40:70, 50:95] = 1
    occupancy[40, 50:95] = 2
    frontier = np.zeros((m // factor, m // factor), bool)
    frontier[12, 20] = frontier[16, 14] = True
    goal_map = np.zeros((m, m, 8), bool)
    goal_map[60:63, 80:83, 0] = True  # red
    state = {"occupancy": occupancy, "frontier": frontier, "downsample": factor, "goal_map": goal_map,
             "path": np.array([[55.0, 60.0], [50.0, 70.0]]), "target": np.array([50.0, 70.0]),
             "agent_cell": np.array([55, 60])}
    return state


def test_agent_map_panel_crops_to_the_seen_cells_and_marks_the_frontier():
    state = map_state()
    occupancy, frontier, factor, m = state["occupancy"], state["frontier"], state["downsample"], 120
    panel = agent_map_panel(state, 256)
    assert panel.shape == (256, 256, 3)
    r0, c0, side = map_window(occupancy, np.array([55.0, 60.0]), state["path"])
    assert r0 <= 40 and r0 + side >= 70 and c0 <= 50 and c0 + side >= 95 and side < m
    expected = np.repeat(np.repeat(frontier, factor, 0), factor, 1)[r0:r0 + side, c0:c0 + side]
    expected = cv2.resize(expected.astype(np.uint8), (256, 256), interpolation=cv2.INTER_NEAREST).astype(bool)
    drawn = (panel == MAP_FRONTIER).all(axis=2)
    assert drawn.sum() > 0 and (drawn <= expected).all() and drawn.sum() >= 0.9 * expected.sum()
    assert (panel == (0, 0, 255)).all(axis=2).sum() > 20  # the red goal cells, in BGR
    assert agent_map_panel(None, 256).shape == (256, 256, 3)


@pytest.mark.parametrize("start_yaw, direction", [(0.0, (1, 0)), (math.pi / 2, (0, -1)), (-math.pi / 2, (0, 1)),
                                                 (math.pi, (-1, 0)), (math.pi / 4, (1, -1))])
def test_the_agent_map_is_turned_to_the_world_by_the_start_heading(start_yaw, direction):
    # A red goal 5 m straight ahead of the start, in the agent's start frame (forward = +col).
    state = map_state()
    state["goal_map"][:] = False
    state["goal_map"][54:57, 84:87, 0] = True
    state["path"], state["target"] = np.zeros((0, 2)), np.zeros(0)
    panel = agent_map_panel(state, 256, start_yaw=start_yaw)
    assert panel.shape == (256, 256, 3)

    def centre(bgr):
        ys, xs = np.nonzero((panel == bgr).all(axis=2))
        assert len(xs) > 0
        return np.array([xs.mean(), ys.mean()])

    ahead = centre((0, 0, 255)) - centre(AGENT_BGR)  # image x right, y down
    expected = np.array(direction, float) / np.hypot(*direction)
    assert ahead @ expected > 0.99 * np.linalg.norm(ahead), (ahead, expected)


def test_the_topdown_picture_shows_the_agent_map_beside_the_house():
    house = np.full((400, 300, 3), 7, np.uint8)
    picture = beside_agent_map(house, map_state())
    side = 400 - MAP_TITLE_PX
    assert picture.shape == (400, 300 + 12 + side, 3)
    assert (picture[:, :300] == house).all()  # the house untouched, the map to its right
    np.testing.assert_array_equal(picture[MAP_TITLE_PX:, 312:], agent_map_panel(map_state(), side))
    small = beside_agent_map(np.zeros((100, 120, 3), np.uint8), map_state())
    assert small.shape == (MAP_TITLE_PX + 256, 120 + 12 + 256, 3)  # a small house gets a readable map
