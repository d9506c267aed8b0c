"""SIGTERM or SIGHUP to `sgolam eval --workers 2` stops it as Ctrl-C does: its workers (and their
plug-in agents' processes) are stopped, no process it started outlives it (none left orphaned
under init, the resource tracker included), the finished rows stay, and the exit code is 128 +
the signal (143, 129)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sgolam_cli.cli.exit_codes import HUNG_UP, TERMINATED
from sgolam_cli.eval.runfolder.folder import ResultsLog

REPO = Path(__file__).resolve().parents[2]


def processes() -> dict[int, tuple[int, str]]:
    """pid -> (parent pid, start time) of every running process, from /proc (a zombie has ended:
    it only waits for a parent to reap it)."""
    found = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()  # after the command name, which may hold spaces
        except (OSError, IndexError):
            continue  # it ended while read
        if fields[0] not in "ZX":
            found[int(stat.parent.name)] = (int(fields[1]), fields[19])
    return found


def descendants(pid: int) -> set[tuple[int, str]]:
    """(pid, start time) of every process below pid (start times tell a reused pid apart)."""
    table = processes()
    below, frontier = set(), {pid}
    while frontier:
        frontier = {p for p, (parent, _) in table.items() if parent in frontier}
        below |= {(p, table[p][1]) for p in frontier}
    return below


def command_line(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""  # it ended just now


def alive(seen: set[tuple[int, str]]) -> set[tuple[int, str]]:
    table = processes()
    return {(p, start) for p, start in seen if p in table and table[p][1] == start}


@pytest.mark.parametrize("signum, code", [(signal.SIGTERM, TERMINATED), (signal.SIGHUP, HUNG_UP)])
def test_a_stop_signal_stops_the_run_and_every_process_it_started(tmp_path, signum, code):
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "sgolam_cli.cli", "eval", "episodes/minival.json", "--agent",
                             "tests.eval.scripted_agents:ShortWalk", "--out", str(out), "--workers", "2"],
                            cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seen: set[tuple[int, str]] = set()
    deadline = time.monotonic() + 300
    try:
        while not (out / "results.jsonl").exists():  # both workers busy by then, with their agents
            assert proc.poll() is None and time.monotonic() < deadline, "the run ended before it could be stopped"
            seen |= descendants(proc.pid)
            time.sleep(0.05)
        seen |= descendants(proc.pid)
        proc.send_signal(signum)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, err
    assert f"stopped by {signal.Signals(signum).name}" in err, err
    # nothing of the evaluator's own unwinding shows (a plug-in's own process stopped mid-act is
    # agent_host's to keep quiet)
    for own in ("KeyboardInterrupt", "SystemExit", "sgolam_cli/cli/", "process_pool.py", "evaluate.py", "scheduler.py"):
        assert own not in err, err
    assert len(seen) >= 3  # the workers, their agents' processes, the resource tracker
    # The workers were joined before the run exited; the tracker leaves once every holder of its
    # pipe is gone, and an agent's process once it sees its worker's end: on a loaded machine that
    # can take a moment after the run's exit, so allow one, but nothing may outlive it.
    deadline = time.monotonic() + 20
    while alive(seen) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not alive(seen), f"left running: {[command_line(p) for p, _ in alive(seen)]}"
    rows = ResultsLog(out).rows()
    assert 1 <= len(rows) < 4 and all(row["end_reason"] != "error" for row in rows)  # the finished rows, kept
