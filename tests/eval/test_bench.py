"""`sgolam bench`'s loop figures: every part is measured, and an agent's own breakdown is passed on."""

from __future__ import annotations

from pathlib import Path

from sgolam_cli.eval.bench import bench_loop

REPO = Path(__file__).resolve().parents[2]


def test_the_loop_times_rendering_the_task_and_each_module_of_sgolam():
    r = bench_loop(REPO / "episodes" / "minival.json", REPO / "scenes", steps=40, agent_spec="sgolam")
    assert r["steps"] == 40 and r["steps_per_s"] > 0
    assert r["render_ms"] > 0 and r["task_ms"] > 0 and r["agent_ms"] > 0
    sections = r["agent_sections"]
    assert {"mapping", "goals", "planner", "policy", "total"} <= set(sections)
    assert sections["mapping"]["median_ms"] > 0  # every step back-projects a depth image
    assert sections["total"]["mean_ms"] >= sections["mapping"]["mean_ms"]


def test_an_agent_without_timings_has_no_breakdown():
    r = bench_loop(REPO / "episodes" / "minival.json", REPO / "scenes", steps=20, agent_spec="random")
    assert r["agent_sections"] == {}
