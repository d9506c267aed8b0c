"""The `sgolam` command line: scenes, episodes, eval, leaderboard, show, verify, compare, report, bench.

One module per group of commands (scenes, episodes, runs, bench); each only parses options and
prints, calling one function of the layers below. Heavy imports happen inside commands so that
`--help` is instant and the GL backend can be chosen before anything imports mujoco.
"""

from __future__ import annotations

import signal
import sys
import traceback

import typer

from sgolam_cli.cli import bench, episodes, runs, scenes
from sgolam_cli.cli.exit_codes import BAD_INPUT, DONE, FAULT, HUNG_UP, INTERRUPTED, TERMINATED
from sgolam_cli.errors import InputError, SgolamError
from sgolam_cli.shown_text import one_line

app = typer.Typer(help="MultiON evaluation in MuJoCo-rendered houses, with the SGoLAM agent.\n\n"
                  "Example: sgolam eval episodes/minival.json --agent oracle --out runs/oracle",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
app.add_typer(scenes.app, name="scenes")
app.add_typer(episodes.app, name="episodes")
app.command("eval")(runs.eval_command)
app.command("leaderboard")(runs.leaderboard_command)
app.command("bench")(bench.bench_command)
app.command("show")(runs.show_command)
app.command("verify")(runs.verify_command)
app.command("compare")(runs.compare_command)
app.command("report")(runs.report_command)


STOPPED_BY = {signal.SIGTERM: TERMINATED, signal.SIGHUP: HUNG_UP}
stop_signal: int | None = None  # the SIGTERM or SIGHUP that stopped this command


def _stop(signum: int, frame: object) -> None:
    """SIGTERM and SIGHUP stop a command as Ctrl-C does (KeyboardInterrupt: workers stopped, finished
    rows kept); a second one must not cut that cleanup short, so it is ignored."""
    global stop_signal
    stop_signal = signum
    for other in STOPPED_BY:
        signal.signal(other, signal.SIG_IGN)
    raise KeyboardInterrupt


def _stopped() -> int:
    """The exit code of a command stopped by Ctrl-C, or by SIGTERM or SIGHUP, which it says."""
    if stop_signal is None:
        return INTERRUPTED
    print(f"stopped by {signal.Signals(stop_signal).name}", file=sys.stderr)
    return STOPPED_BY[stop_signal]


def main() -> None:
    """Entry point: bad input is one line and BAD_INPUT; a fault, the tool's or the machine's, is
    FAULT, apart from every verdict a command gives (see exit_codes.py)."""
    for signum in STOPPED_BY:
        signal.signal(signum, _stop)
    try:
        # without standalone mode, typer.Exit(n) comes back as n; the name is the command's however
        # it was started (python -m sgolam_cli.cli, say), for usage lines and help hints
        code = app(standalone_mode=False, prog_name="sgolam")
    except InputError as e:  # one line, whatever names it holds (a path with a newline, say)
        print(f"error: {one_line(e)}", file=sys.stderr)
        sys.exit(BAD_INPUT)
    except SgolamError as e:
        print(f"error: {one_line(e)}", file=sys.stderr)
        sys.exit(FAULT)
    except typer.Exit as e:
        sys.exit(e.exit_code)
    except typer.Abort:
        sys.exit(_stopped())
    except typer.TyperException as e:  # usage errors: one line naming the option, as bad input is
        ctx = getattr(e, "ctx", None)
        command = ctx.command_path if ctx is not None else "sgolam"
        print(f"error: {' '.join(e.format_message().split())} (fix: see `{command} --help`)", file=sys.stderr)
        sys.exit(BAD_INPUT)
    except Exception:  # a bug: Python would exit 1, which reads as a regression
        traceback.print_exc()
        sys.exit(FAULT)
    if code == INTERRUPTED:  # what typer makes of the KeyboardInterrupt of Ctrl-C, SIGTERM or SIGHUP
        code = _stopped()
    sys.exit(code if isinstance(code, int) else DONE)
