"""`sgolam bench`'s loop figures: every part is measured, and an agent's own breakdown is passed on;
the throughput table of `sgolam bench --workers`."""

from __future__ import annotations

from pathlib import Path

from sgolam_cli.eval.bench import bench_loop, throughput_header, throughput_medians, throughput_row
from sgolam_cli.task.spec import NoiseSpec, TaskConfig

REPO = Path(__file__).resolve().parents[2]


def test_the_loop_times_rendering_the_task_and_each_module_of_sgolam():
    r = bench_loop(REPO / "episodes" / "minival.json", REPO / "scenes", steps=40, agent_spec="sgolam")
    assert r["steps"] == 40 and r["steps_per_s"] > 0
    assert r["render_ms"] > 0 and r["task_ms"] > 0 and r["agent_ms"] > 0
    assert 0 < r["geoms_drawn"] < r["geoms"]  # a frame leaves out what cannot show in it
    sections = r["agent_sections"]
    assert {"mapping", "goals", "planner", "policy", "total"} <= set(sections)
    assert sections["mapping"]["median_ms"] > 0  # every step back-projects a depth image
    assert sections["total"]["mean_ms"] >= sections["mapping"]["mean_ms"]


def test_an_agent_without_timings_has_no_breakdown():
    r = bench_loop(REPO / "episodes" / "minival.json", REPO / "scenes", steps=20, agent_spec="random")
    assert r["agent_sections"] == {} and r["noise"] == {}  # and a noiseless track has no noise models


def test_each_noise_model_switched_on_is_timed_inside_the_task():
    rules = TaskConfig(noise=NoiseSpec(rgb_intensity=0.1, depth_multiplier=1.0))
    r = bench_loop(REPO / "episodes" / "minival.json", REPO / "scenes", steps=20, agent_spec="random", rules=rules)
    assert set(r["noise"]) == {"rgb", "depth"}  # actuation noise is off
    for mean, median, p95 in r["noise"].values():
        assert 0 < median <= p95 and 0 < mean


def timed_run(round_: int, workers: int, wall_s: float, identical: bool = True) -> dict:
    return {"round": round_, "backend": "local", "workers": workers, "episodes": 4, "steps": 500, "wall_s": wall_s,
            "episodes_per_min": 240 / wall_s, "speedup": 1.0 + workers / 10, "median_episode_s": 1.5,
            "median_episode_cpu_s": 1.25, "identical": identical}


def test_the_throughput_table_lines_up_and_marks_a_run_that_differs():
    title, columns = throughput_header("oracle", Path("episodes/minival.json"))
    assert title.startswith("eval throughput of oracle on episodes/minival.json (") and "load average" in title
    first = throughput_row(timed_run(0, 1, 2.0), reference=True)
    other = throughput_row(timed_run(0, 2, 1.0, identical=False), reference=False)
    assert first.index("reference") == other.index("DIFFERENT") == columns.index("episodes.csv")
    assert first.split()[:7] == ["1", "local", "1", "4", "500", "2.0", "120.0"]
    runs = [timed_run(r, w, wall) for r, wall in enumerate((2.0, 4.0, 3.0)) for w in (1, 2)]
    one, two = throughput_medians(runs, [("local", 1), ("local", 2)])
    assert one.split() == ["median", "local", "1", "3.0", "80.0", "1.10x"] and two.split()[2] == "2"


def test_render_comparison_of_two_worlds():
    """Both worlds timed in turns: a row each (mean, median, p95, scene start) and their ratio."""
    from sgolam_cli.eval.bench import render_comparison

    lines = render_comparison([(Path("episodes/minival.json"), Path("scenes")),
                               (Path("episodes/clean/minival.json"), Path("scenes/clean"))], steps=20, rounds=1)
    assert len(lines) == 4 and "scene start" in lines[0]
    for line in lines[1:3]:
        mean, median, p95, start = (float(v) for v in line.split()[1:5])
        assert 0 < median <= p95 and mean > 0 and start > 0
    assert lines[3].startswith("episodes/minival.json / episodes/clean/minival.json: mean ")
