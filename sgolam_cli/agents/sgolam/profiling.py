"""Per-step compute time, split by module: perf_counter laps, about a microsecond each."""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np


class StepProfiler:
    """Charges the time between laps of one step to named sections.

    Args:
        sections: the section names, in the order a step runs them.
    """

    def __init__(self, sections: Sequence[str]):
        self.sections = tuple(sections)
        self._column = {name: i for i, name in enumerate(self.sections)}
        self._steps: list[list[float]] = []
        self._current = [0.0] * len(self.sections)
        self._last = 0.0

    def begin_step(self) -> None:
        """Starts a step's clock."""
        self._current = [0.0] * len(self.sections)
        self._last = time.perf_counter()

    def lap(self, section: str) -> None:
        """Charges the time since the previous lap (or the step's start) to a section."""
        now = time.perf_counter()
        self._current[self._column[section]] += now - self._last
        self._last = now

    def end_step(self) -> None:
        """Stores the step's times."""
        self._steps.append(self._current)

    def clear(self) -> None:
        """Forgets every stored step."""
        self._steps = []

    def times(self) -> dict[str, np.ndarray]:
        """Returns {section: (steps,) seconds}, plus 'total' (the sum over sections)."""
        table = np.array(self._steps, dtype=float).reshape(-1, len(self.sections))
        result = {name: table[:, i] for i, name in enumerate(self.sections)}
        result["total"] = table.sum(axis=1)
        return result

    def summary(self) -> dict[str, dict[str, float]]:
        """Returns {section: {median_ms, p95_ms, mean_ms, max_ms}} over the stored steps."""
        out = {}
        for name, seconds in self.times().items():
            if seconds.size == 0:
                out[name] = {"median_ms": 0.0, "p95_ms": 0.0, "mean_ms": 0.0, "max_ms": 0.0}
                continue
            ms = seconds * 1e3
            out[name] = {"median_ms": float(np.median(ms)), "p95_ms": float(np.percentile(ms, 95)),
                         "mean_ms": float(ms.mean()), "max_ms": float(ms.max())}
        return out
