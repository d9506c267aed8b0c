"""`sgolam eval`'s progress: a bar on a terminal, plain lines in a log (CI, a pipe, a file).

Both show the episodes done of the run's total, the running means of the episodes that ended
without an error (an errored episode has no score, so it is counted apart), and the time
elapsed. A log gets one line at most every ``LOG_EVERY_S`` seconds, and one at the end: a bar
redrawn into a file only leaves fragments (``110/… 0:0… eta 0:00:…``).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from rich.console import Console

from sgolam_cli.task.metrics import METRICS

LOG_EVERY_S = 5.0


class RunningMeans:
    """Counts of finished episodes and the means of the scored ones (those without an error)."""

    def __init__(self, finished: int = 0):
        self.done = finished  # episodes of a resumed run count as done, unscored here
        self.scored = 0
        self.errored = 0
        self.totals = {m: 0.0 for m in METRICS}

    def add(self, row: dict) -> None:
        self.done += 1
        if row["end_reason"] == "error":
            self.errored += 1
            return
        self.scored += 1
        for m in METRICS:
            self.totals[m] += row[m]

    def describe(self) -> str:
        means = "  ".join(f"{m.upper()} {self.totals[m] / self.scored:.2f}" for m in METRICS) if self.scored else ""
        errored = f"  ({self.errored} errored)" if self.errored else ""
        return means + errored


class EvalProgress:
    """Shows a run's progress on ``console``: ``with EvalProgress(...) as show: show(row)``."""

    def __init__(self, console: Console, total: int, finished: int = 0,
                 clock: Callable[[], float] = time.monotonic):
        self.console, self.total, self.clock = console, total, clock
        self.means = RunningMeans(finished)
        self.bar = None
        self._start = self._last_line = 0.0

    def __enter__(self) -> Callable[[dict], None]:
        self._start = self._last_line = self.clock()
        if self.console.is_terminal:
            from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn,
                                       TimeRemainingColumn)

            self.bar = Progress(TextColumn("[bold]eval"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("{task.description}"), TimeElapsedColumn(), TextColumn("eta"),
                                TimeRemainingColumn(), console=self.console, transient=False)
            self.bar.__enter__()
            self._job = self.bar.add_task("", total=self.total, completed=self.means.done)
        return self.add

    def add(self, row: dict) -> None:
        self.means.add(row)
        if self.bar is not None:
            self.bar.update(self._job, advance=1, description=self.means.describe())
        elif self.clock() - self._last_line >= LOG_EVERY_S or self.means.done == self.total:
            self._line()

    def _line(self) -> None:
        self._last_line = self.clock()
        elapsed = int(self._last_line - self._start)
        self.console.print(f"eval {self.means.done}/{self.total}  {self.means.describe()}  "
                           f"elapsed {elapsed // 3600}:{elapsed // 60 % 60:02d}:{elapsed % 60:02d}",
                           markup=False, highlight=False, soft_wrap=True)

    def __exit__(self, *exc) -> None:
        if self.bar is not None:
            self.bar.__exit__(*exc)
