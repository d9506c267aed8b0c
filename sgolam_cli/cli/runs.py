"""Commands on runs: `sgolam eval` writes one, `leaderboard` ranks them, `show` replays one
episode of one, `verify` recomputes all of one from its stored actions, `compare` checks one
against a reference, `report` writes an HTML page about some."""

from __future__ import annotations

from pathlib import Path

import typer

from sgolam_cli.cli.exit_codes import EPISODES_ERRORED, REGRESSION, REPLAY_MISMATCH
from sgolam_cli.cli.options import NoiseKeyOption, RootOption
from sgolam_cli.cli.terminal import err, out
from sgolam_cli.eval.bounds import MAX_AGENT_MEMORY_GB, MAX_LIMIT, MAX_RESAMPLES
from sgolam_cli.task.metrics import METRIC_NAMES, METRICS


def eval_command(
    episodes: Path = typer.Argument(..., help="Episode file (.json or .json.gz)."),
    agent: str = typer.Option("sgolam", "--agent", help="Built-in agent name, package.module:Class, or "
                              "gym:module:policy (a Gymnasium-style policy, obs -> action)."),
    agent_config: Path = typer.Option(None, "--agent-config", help="The agent's config file."),
    out_dir: Path = typer.Option(None, "--out", help="Run folder (default: runs/<agent>-<episodes>)."),
    limit: int = typer.Option(None, "--limit", min=1, help="Only the first N selected episodes."),
    episode_range: str = typer.Option(None, "--episodes", help="Episode indices in the file, e.g. 0-99,120."),
    ids: str = typer.Option(None, "--ids", help="Episode ids, comma-separated."),
    scenes: str = typer.Option(None, "--scenes", help="Scene ids, comma-separated (e.g. val/house_0003)."),
    workers: int = typer.Option(None, "--workers", min=1,
                                help="Workers (default: this machine's cores, or the Ray cluster's CPUs)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the run in --out, skipping finished episodes."),
    topdown: bool = typer.Option(False, "--topdown", help="Draw DIR/topdown/<episode_id>.png of every episode."),
    video: bool = typer.Option(False, "--video", help="Record DIR/videos/<episode_id>.mp4 of every episode."),
    backend: str = typer.Option("local", "--backend", help="local (processes here) or ray (Ray actors)."),
    address: str = typer.Option(None, "--address", help="Ray cluster address: auto, ray://HOST:10001 "
                                "(default: a local Ray instance)."),
    agent_python: str = typer.Option(None, "--agent-python", help="The Python interpreter of a plug-in "
                                     "agent's own process, e.g. a venv's with the agent's torch (default: this one)."),
    step_timeout: float = typer.Option(60.0, "--step-timeout", help="Seconds one reset() or act() of a plug-in "
                                       "agent may take; past it, its episode is an error row."),
    episode_timeout: float = typer.Option(None, "--episode-timeout", help="Seconds one episode of a plug-in agent "
                                          "may take (default: no limit); past it, an error row."),
    allow_privileged: bool = typer.Option(False, "--allow-privileged", help="Give a plug-in agent that sets "
                                          "uses_ground_truth = True the task's ground truth; its run is marked "
                                          "privileged."),
    no_sandbox: bool = typer.Option(False, "--no-sandbox", help="Run a plug-in agent as your user, outside the "
                                    "sandbox (bubblewrap: no network, no other processes, no files but its own); "
                                    "run.json and the leaderboard say so."),
    agent_memory: float = typer.Option(8.0, "--agent-memory", min=0.25, max=MAX_AGENT_MEMORY_GB,
                                       help="GiB of memory a plug-in agent's process may use."),
    track: str = typer.Option("multion2021", "--track", help="The challenge's rules: multion2021 (default), "
                              "multion2022 (5-ON, 1.0 m), multion2021-noisy (PointNav 2020 noise), "
                              "multion2023-cylinders (3 goals, 5 distractors, view points), multion2021-goal-list "
                              "(2021, but agents are also handed the goal list and our ids: its runs are marked)."),
    noise_key: str = NoiseKeyOption,
    root: Path = RootOption,
) -> None:
    """Evaluate an agent on every episode; writes episodes.csv, summary.csv, run.json.

    Plug-in agents (package.module:Class, gym:module:policy) run in a process of their own that
    sees only the task info and the observations.

    Example: sgolam eval episodes/val.json --agent oracle --out runs/oracle --workers 2 --topdown
    """
    from sgolam_cli.sim.gl_backend import configure

    configure()
    from sgolam_cli.cli.eval_progress import EvalProgress
    from sgolam_cli.eval.isolation.agent_proxy import Isolation
    from sgolam_cli.eval.isolation.sandbox import Limits
    from sgolam_cli.eval.evaluate import EvalRequest, execute, prepare
    from sgolam_cli.eval.selection import Selection

    if out_dir is None:
        out_dir = Path("runs") / f"{agent.replace(':', '.').replace('/', '.')}-{episodes.name.split('.')[0]}"
    selection = Selection.from_options(episode_range, ids, scenes, limit)
    isolation = Isolation(agent_python, step_timeout, episode_timeout, allow_privileged, sandbox=not no_sandbox,
                          limits=Limits(memory_bytes=int(agent_memory * 2**30)))
    run = prepare(EvalRequest(episodes, agent, out_dir, root, agent_config, selection, workers, resume,
                              topdown=topdown, video=video, backend=backend, address=address,
                              isolation=isolation, track=track, noise_key=_noise_key(noise_key)))
    for warning in run.warnings:
        err.print(f"warning: {warning}", markup=False, highlight=False, soft_wrap=True)
    with EvalProgress(err, run.total, run.finished) as show_progress:
        summary = execute(run, show_progress)
    errors = int(summary["ended_error"].sum())
    _print_summary(summary, out_dir)
    if errors:
        err.print(f"{errors} episode(s) ended in an error and have no score; tracebacks in {out_dir / 'errors.log'}",
                  markup=False, highlight=False, soft_wrap=True)
        raise typer.Exit(EPISODES_ERRORED)


def _noise_key(given: str | None) -> str:
    """The noise key of --noise-key (or SGOLAM_NOISE_KEY), else the public default."""
    from sgolam_cli.errors import InputError
    from sgolam_cli.task.noise_seeds import DEFAULT_NOISE_KEY

    if given == "":
        raise InputError("--noise-key", "is empty", fix="give a key, or leave the option out for the public default")
    return DEFAULT_NOISE_KEY if given is None else given


def _print_summary(summary, out_dir: Path) -> None:
    """The means per k, each over the episodes that ended without an error (a ``scored`` column
    where some did not); no table at all when none did, since there is no score to show. A log
    gets the table whole, at its own width, not cut to a terminal's 80 columns."""
    from rich.measure import Measurement
    from rich.table import Table

    partly = bool((summary["scored"] < summary["episodes"]).any())
    summary = summary[summary["scored"] > 0]
    if summary.empty:
        return
    table = Table(title=f"summary ({out_dir})")
    for col in ("k", "episodes", *(["scored"] if partly else []), *(METRIC_NAMES[m] for m in METRICS)):
        table.add_column(col, justify="right", no_wrap=True)
    for row in summary.itertuples(index=False):
        cells = [f"{getattr(row, m):.3f}±{getattr(row, m + '_ci'):.3f}" for m in METRICS]
        table.add_row(f"{row.num_goals}-ON", str(row.episodes), *([str(row.scored)] if partly else []), *cells)
    if out.is_terminal:
        out.print(table)
        return
    width = out.width  # print() cannot go wider than the console: widen it for this table
    out.width = max(width, Measurement.get(out, out.options.update(width=1000), table).maximum)
    try:
        out.print(table)
    finally:
        out.width = width


def leaderboard_command(
    run_dirs: list[Path] = typer.Argument(..., help="Run folders written by sgolam eval."),
    sort: str = typer.Option("PPL", "--sort", help="Metric to rank by: Progress, PPL, SPL, Success."),
    fmt: str = typer.Option("text", "--format", help="text, markdown, latex (a tabular, metrics in %), or csv or "
                            "json (the numbers of summary.csv: each metric and its 95 % half-width, *_ci)."),
    failures: bool = typer.Option(False, "--failures", help="Also count the failed episodes by reason "
                                  "(never_seen, seen_not_approached, ...; ? for a run of an older sgolam)."),
) -> None:
    """Tabulate runs as the MultiON challenge did (metrics in %, with 95 % intervals).

    Example: sgolam leaderboard runs/sgolam runs/oracle runs/random --format markdown --failures
    (--format latex for a paper's tabular, --format csv or json for the numbers)
    """
    from sgolam_cli.eval.leaderboard import leaderboard

    out.print(leaderboard(run_dirs, sort, fmt, failures), markup=False, highlight=False, soft_wrap=True)


def show_command(
    run_dir: Path = typer.Argument(..., help="A run folder written by sgolam eval."),
    episode_id: str = typer.Argument(..., help="The episode to draw, e.g. val-0003."),
    video: bool = typer.Option(False, "--video", help="Also record its video (RGB, depth, agent map, top-down)."),
    out_dir: Path = typer.Option(None, "--out", help="Folder for topdown/ and videos/ (default: RUN_DIR)."),
    episodes: Path = typer.Option(None, "--episodes", help="The run's episode file, if it moved."),
    root: Path = typer.Option(None, "--root", help="The scenes folder, if it moved (default: the run's)."),
    agent: str = typer.Option(None, "--agent", help="An agent to run alongside, to draw its map (default: the "
                              "run's, if built in; a plug-in is never imported from a run folder)."),
    agent_config: Path = typer.Option(None, "--agent-config", help="That agent's config file (default: the "
                                      "run's recorded config, when --agent is the run's agent)."),
    noise_key: str = NoiseKeyOption,
) -> None:
    """Draw one episode of a finished run again, by replaying the actions the run stored.

    Writes RUN_DIR/topdown/EPISODE_ID.png (and with --video RUN_DIR/videos/EPISODE_ID.mp4), and
    checks that the replay gives the run's steps, path length, collisions and metrics. No code
    is taken from the run folder: a plug-in agent's map is drawn only when you name it (--agent).

    Example: sgolam show runs/oracle val-0003 --video
    """
    from sgolam_cli.sim.gl_backend import configure

    configure()
    from sgolam_cli.errors import InputError
    from sgolam_cli.eval.replay import ShownAgent, show_episode
    from sgolam_cli.eval.runfolder.folder import topdown_name

    topdown_name(episode_id)  # the file it would write: an id that is no plain name is refused here
    if agent_config is not None and agent is None:
        raise InputError("--agent-config", "configures no agent", fix="name the agent with --agent, or drop it")
    named = ShownAgent(agent, agent_config) if agent else None
    result = show_episode(run_dir, episode_id, video, out_dir, episodes, root, named, _noise_key(noise_key))
    for path in result.files:
        out.print(f"wrote {path}", markup=False, highlight=False)
    for note in result.notes:
        err.print(f"note: {note}", markup=False, highlight=False, soft_wrap=True)
    if result.mismatches:
        err.print("warning: the replay differs from the run (changed scenes or code?): "
                  + "; ".join(result.mismatches), markup=False, highlight=False)
        raise typer.Exit(REPLAY_MISMATCH)


MISMATCHES_SHOWN = 20  # the first ones say what is wrong; a count says how much


def verify_command(
    run_dir: Path = typer.Argument(..., help="A finished run folder written by sgolam eval."),
    episodes: Path = typer.Option(None, "--episodes", help="The run's episode file, if it moved."),
    root: Path = typer.Option(None, "--root", help="The scenes folder, if it moved (default: the run's)."),
    noise_key: str = NoiseKeyOption,
    rerun: int = typer.Option(0, "--rerun", min=0, max=MAX_LIMIT, help="Also run the run's own agent again on N "
                              "of its episodes (drawn from a fixed seed, rendered): it must choose the stored "
                              "actions, which shows they are a deterministic agent's."),
    agent: str = typer.Option(None, "--agent", help="With --rerun, the run's plug-in agent: named here, as no "
                              "code is taken from a run folder (it must be the run's; its code must hash as "
                              "run.json records)."),
) -> None:
    """Recompute every row of a run from its stored actions, without rendering; exit code 4 on a mismatch.

    Checks each results.jsonl line (one per episode, each what its actions give), episodes.csv and
    summary.csv; when all agree, writes RUN_DIR/verified.json, which the leaderboard shows.

    Example: sgolam verify runs/my_agent
    """
    import time

    from sgolam_cli.eval.verify import verify_run
    from sgolam_cli.eval.runfolder.stamp import VERIFIED_FILE

    started = time.perf_counter()
    if rerun:
        from sgolam_cli.sim.gl_backend import configure

        configure()  # a re-run renders what the agent sees
    result = verify_run(run_dir, episodes, root, _noise_key(noise_key), rerun, agent)
    seconds = time.perf_counter() - started
    for note in result.notes:
        err.print(f"note: {note}", markup=False, highlight=False, soft_wrap=True)
    if result.mismatches:
        shown = result.mismatches[:MISMATCHES_SHOWN]
        more = len(result.mismatches) - len(shown)
        err.print("\n".join(shown) + (f"\n... and {more} more" if more else ""), markup=False, highlight=False)
        err.print(f"{run_dir}: {len(result.mismatches)} mismatch(es) with the replay of its stored actions "
                  f"({result.episodes} lines replayed in {seconds:.1f} s): not verified", markup=False)
        raise typer.Exit(REPLAY_MISMATCH)
    out.print(f"{run_dir}: verified, every row follows from its stored actions ({result.episodes} episodes "
              f"replayed in {seconds:.1f} s); wrote {run_dir / VERIFIED_FILE}", markup=False, highlight=False)


def compare_command(
    base_run: Path = typer.Argument(..., help="The reference run folder, e.g. baselines/minival."),
    new_run: Path = typer.Argument(..., help="The run folder to check against it."),
    metrics: list[str] = typer.Option(None, "--metric", help="Metric to check, repeatable: Success, Progress, "
                                      "SPL, PPL (any case; default all four)."),
    max_drop: float = typer.Option(0.02, "--max-drop", min=0.0, help="Tolerated fall of a metric's mean "
                                   "(0.02 = 2 points)."),
    fmt: str = typer.Option("text", "--format", help="text, or markdown for a pull-request comment."),
    seed: int = typer.Option(0, "--seed", min=0, help="Seed of the bootstrap."),
    resamples: int = typer.Option(10000, "--resamples", min=100, max=MAX_RESAMPLES, help="Bootstrap resamples."),
    across_tracks: bool = typer.Option(False, "--across-tracks", help="Compare runs of different tracks (e.g. "
                                       "the effect of noise: multion2021 vs multion2021-noisy); it names the rules that differ."),
    same_seeds: bool = typer.Option(False, "--same-seeds", help="Allow another episode file of the same "
                                    "episode ids and seeds (regenerated scenes, as in the realism ablation)."),
) -> None:
    """Compare two runs of one episode file, episode by episode; exit code 1 on a regression.

    A metric regressed when its mean fell by more than --max-drop and its 95 % CI (paired bootstrap) is below 0.

    Example: sgolam compare baselines/minival runs/new --metric PPL --metric Success --max-drop 0.02
    """
    from sgolam_cli.eval.compare import check_format, compare_runs, render

    check_format(fmt)
    result = compare_runs(base_run, new_run, metrics, max_drop, seed, resamples, same_seeds, across_tracks)
    out.print(render(result, fmt), markup=False, highlight=False, soft_wrap=True)
    if not result.passed:
        raise typer.Exit(REGRESSION)


def report_command(
    run_dirs: list[Path] = typer.Argument(..., help="Run folders written by sgolam eval."),
    out_path: Path = typer.Option(..., "--out", help="The HTML file to write, e.g. report.html."),
    root: Path = typer.Option(None, "--root", help="The scenes folder, if it moved (default: each run's)."),
) -> None:
    """Write one self-contained HTML report of runs: leaderboard, failures, difficulty plots, episodes.

    No server or network is needed to read it: plots and top-down thumbnails are embedded, videos
    linked relative to it. For two runs it also holds their paired differences and success flips.

    Example: sgolam report runs/sgolam runs/oracle --out report.html
    """
    from sgolam_cli.errors import InputError
    from sgolam_cli.eval.report.html import build_report
    from sgolam_cli.eval.runfolder.folder import write_file

    if out_path.is_dir():
        raise InputError(out_path, "is a folder", fix="give a file name for --out, e.g. report.html")
    text, notes = build_report(run_dirs, out_path, root)
    write_file(out_path, text.encode())
    for note in notes:
        err.print(f"note: {note}", markup=False, highlight=False, soft_wrap=True)
    out.print(f"wrote {out_path}", markup=False, highlight=False)
