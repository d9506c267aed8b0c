"""`sgolam bench`: speed figures of this machine, for the loop or for whole evaluations."""

from __future__ import annotations

from pathlib import Path

import typer

from sgolam_cli.cli.exit_codes import BENCH_RUNS_DIFFER
from sgolam_cli.cli.options import RootOption
from sgolam_cli.cli.terminal import out
from sgolam_cli.errors import InputError
from sgolam_cli.eval.bounds import MAX_LIMIT, MAX_ROUNDS, MAX_STEPS


def bench_command(
    episodes: Path = typer.Option(Path("episodes/minival.json"), "--episodes", help="Episodes to run on."),
    steps: int = typer.Option(1000, "--steps", min=10, max=MAX_STEPS, help="Steps to time."),
    agent: str = typer.Option("random", "--agent", help="Agent to run (random times the task alone)."),
    workers: str = typer.Option(None, "--workers", help="Time whole evaluations instead, with these worker "
                                "counts, e.g. 1,2: episodes per minute and the speed-up."),
    backends: str = typer.Option("local", "--backend", help="With --workers: local, ray, or local,ray."),
    limit: int = typer.Option(None, "--limit", min=1, max=MAX_LIMIT, help="With --workers: the first N episodes."),
    address: str = typer.Option(None, "--address", help="With --backend ray: the cluster (default: local Ray)."),
    rounds: int = typer.Option(1, "--rounds", min=1, max=MAX_ROUNDS, help="With --workers or --against: run every "
                               "configuration this many times, taking turns, and print the medians (for a shared machine)."),
    against: Path = typer.Option(None, "--against", help="Time the frames of this episode file's world too, in turns "
                                 "with --episodes, and print the ratio (e.g. episodes/clean/val.json)."),
    against_root: Path = typer.Option(Path("scenes/clean"), "--against-root", help="With --against: its scenes folder."),
    track: str = typer.Option("multion2021", "--track", help="The track's rules to step under (its noise "
                              "models included), e.g. multion2021-noisy."),
    root: Path = RootOption,
) -> None:
    """Print speed figures of this machine: render ms per frame, task ms per step, steps per second.

    With --workers, evaluate the same episodes once per backend and worker count and print
    episodes per minute, the speed-up over the first, and whether every run's episodes.csv is the same.

    Example: sgolam bench --steps 2000
    Example: sgolam bench --agent sgolam --episodes episodes/val.json --steps 3000
    Example: sgolam bench --workers 1,2 --backend local,ray --episodes episodes/val.json --limit 20 --agent oracle
    Example: sgolam bench --episodes episodes/val.json --against episodes/clean/val.json --rounds 3
    """
    from sgolam_cli.sim.gl_backend import configure

    configure()
    if against is not None:
        from sgolam_cli.eval.bench import render_comparison

        for line in render_comparison([(episodes, root), (against, against_root)], steps, rounds):
            out.print(line, markup=False, highlight=False)
        return
    if workers is not None:
        _bench_eval(episodes, root, agent, workers, backends, limit, address, rounds)
        return
    from sgolam_cli.eval.bench import bench_loop
    from sgolam_cli.task.tracks import get_track

    r = bench_loop(episodes, root, steps, agent, get_track(track).rules)
    out.print(f"gl            {r['gl']['vendor']} / {r['gl']['renderer']} / {r['gl']['version']}",
              markup=False, highlight=False)
    out.print(f"render        {r['render_ms']:.2f} ms per RGB-D frame (median; mean {r['render_mean_ms']:.2f}, "
              f"p95 {r['render_p95_ms']:.2f}), {r['geoms_drawn']:.0f} of {r['geoms']:.0f} geoms drawn (mean; "
              "the rest cannot show)")
    out.print(f"scene start   {r['load_ms']:.0f} ms (layout, navigation, compiled model, renderer)")
    out.print(f"task          {r['task_ms']:.3f} ms per step besides rendering (median), "
              f"{100 * r['task_overhead']:.0f} % of a frame (target < 25 %)")
    out.print(f"step          {r['step_ms']:.2f} ms per task.step ({track}: median; mean {r['step_mean_ms']:.2f} ms, "
              f"p95 {r['step_p95_ms']:.2f} ms)")
    for name, (mean, median, p95) in r["noise"].items():
        out.print(f"noise {name:<9s} {median:.3f} ms per step (median; mean {mean:.3f} ms, p95 {p95:.3f} ms), "
                  "inside the task's", markup=False, highlight=False)
    out.print(f"agent         {r['agent_ms']:.3f} ms per step ({agent}, median; p95 {r['agent_p95_ms']:.3f} ms)")
    for section, t in r["agent_sections"].items():
        out.print(f"  {section:11s} {t['median_ms']:.3f} ms median, {t['p95_ms']:.3f} ms p95, {t['mean_ms']:.3f} ms mean",
                  markup=False, highlight=False)
    out.print(f"overall       {r['steps_per_s']:.0f} steps per second over {int(r['steps'])} steps")


def _bench_eval(episodes: Path, root: Path, agent: str, workers: str, backends: str, limit: int | None,
                address: str | None, rounds: int) -> None:
    from sgolam_cli.eval.bench import bench_eval, throughput_header, throughput_medians, throughput_row
    from sgolam_cli.eval.workers.backends import check_backend

    try:
        counts = [int(w) for w in workers.split(",")]
    except ValueError:
        counts = []
    if not counts or min(counts) < 1:
        raise InputError("--workers", f"{workers!r} is not a list of worker counts", fix="e.g. --workers 1,2")
    names = [b.strip() for b in backends.split(",") if b.strip()]
    for name in names:
        check_backend(name, address if name == "ray" else None)
    for line in throughput_header(agent, episodes):
        out.print(line, markup=False, highlight=False)
    configs = [(b, w) for b in names for w in counts]
    runs = []
    for r in bench_eval(episodes, root, agent, configs, limit, address, rounds):
        out.print(throughput_row(r, reference=not runs), markup=False, highlight=False)
        runs.append(r)
    if rounds > 1:
        for line in throughput_medians(runs, configs):
            out.print(line, markup=False, highlight=False)
    if not all(r["identical"] for r in runs):
        raise typer.Exit(BENCH_RUNS_DIFFER)
