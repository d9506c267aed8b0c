"""Metrics on hand-built trajectories, with the values worked out on paper."""

from __future__ import annotations

import pytest

from sgolam_cli.task.metrics import episode_metrics

LEGS = [4.0, 3.0, 5.0]  # d_1 = 4, d_2 = 7, d_3 = 12


def test_all_found_on_the_optimal_path():
    m = episode_metrics(LEGS, [4.0, 7.0, 12.0], 12.0)
    assert (m.success, m.progress, m.spl, m.ppl) == (1.0, 1.0, 1.0, 1.0)


def test_all_found_with_a_detour():
    # p = 16 > d_3 = 12: SPL = 12 / 16; PPL uses P_3 = 16 too.
    m = episode_metrics(LEGS, [5.0, 9.0, 16.0], 16.0)
    assert m.success == 1.0 and m.progress == 1.0
    assert m.spl == pytest.approx(0.75) and m.ppl == pytest.approx(0.75)


def test_partial_progress_then_timeout():
    # Two goals found, the second at P_2 = 10.5 (d_2 = 7); then wandering until 2500 steps.
    m = episode_metrics(LEGS, [4.5, 10.5], 40.0)
    assert m.success == 0.0 and m.spl == 0.0
    assert m.progress == pytest.approx(2 / 3)
    assert m.ppl == pytest.approx(2 / 3 * 7.0 / 10.5)


def test_wrong_found_at_once():
    m = episode_metrics(LEGS, [], 3.0)
    assert (m.success, m.progress, m.spl, m.ppl) == (0.0, 0.0, 0.0, 0.0)


def test_wrong_found_after_one_goal():
    m = episode_metrics(LEGS, [6.0], 8.0)
    assert m.progress == pytest.approx(1 / 3)
    assert m.ppl == pytest.approx(1 / 3 * 4.0 / 6.0)


def test_path_shorter_than_geodesic_is_capped_at_one():
    # Discrete motion can cut a geodesic's rounded corners by millimetres: never above 1.
    m = episode_metrics([2.0], [1.99], 1.99)
    assert m.spl == 1.0 and m.ppl == 1.0


def test_more_found_than_goals_is_rejected():
    with pytest.raises(ValueError, match="4 goals found out of 3"):
        episode_metrics(LEGS, [1, 2, 3, 4], 5.0)
