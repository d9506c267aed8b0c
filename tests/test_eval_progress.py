"""`sgolam eval`'s progress in a log: plain lines, a few seconds apart at most, and one at the end."""

from __future__ import annotations

import io

from rich.console import Console

from sgolam_cli.cli.eval_progress import LOG_EVERY_S, EvalProgress

ROW = {"end_reason": "success", "success": 1, "progress": 1.0, "spl": 0.5, "ppl": 0.5}


def test_a_log_gets_plain_lines_at_most_every_few_seconds_and_at_the_end():
    log = io.StringIO()
    now = [0.0]
    with EvalProgress(Console(file=log, force_terminal=False), total=4, clock=lambda: now[0]) as show:
        show(ROW)  # at once: no line yet
        now[0] = LOG_EVERY_S + 0.1
        show({**ROW, "end_reason": "error", "success": 0, "progress": 0.0, "spl": 0.0, "ppl": 0.0})
        now[0] += 1.0
        show(ROW)  # too soon after the last line
        show(ROW)  # the last episode
    lines = log.getvalue().splitlines()
    assert lines == [
        "eval 2/4  SUCCESS 1.00  PROGRESS 1.00  SPL 0.50  PPL 0.50  (1 errored)  elapsed 0:00:05",
        "eval 4/4  SUCCESS 1.00  PROGRESS 1.00  SPL 0.50  PPL 0.50  (1 errored)  elapsed 0:00:06",
    ]
    assert "…" not in log.getvalue() and "\x1b" not in log.getvalue()
