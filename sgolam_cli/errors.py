"""Every error the tool reports to a user: what is wrong, where, and how to fix it."""

from __future__ import annotations


class SgolamError(Exception):
    """Base of the tool's own errors."""


class InputError(SgolamError):
    """Bad input from a user: a file, a field or an option. The CLI prints it on one line, exit 2.

    Args:
        source: the file (or option) at fault.
        problem: what is wrong, with the bad value.
        field: the field inside the file, as a dotted path (``episodes[3].goals[0].position``).
        fix: what to do about it.
    """

    def __init__(self, source: str, problem: str, field: str | None = None, fix: str | None = None):
        self.source, self.problem, self.field, self.fix = str(source), problem, field, fix
        where = f"{self.source}: {field}: " if field else f"{self.source}: "
        super().__init__(where + problem + (f" (fix: {fix})" if fix else ""))

    def __reduce__(self):  # so that an error raised in a worker process arrives whole
        return (type(self), (self.source, self.problem, self.field, self.fix))


class InvalidAction(SgolamError, ValueError):
    """An agent's act() returned something that is not one of the four actions: a fault of the
    agent's code, not of one episode, so ``sgolam eval`` stops on it (as bad input, exit 2: see
    eval/evaluate.py) instead of logging an error row for every episode."""

    def __init__(self, action: object):
        self.action = action
        super().__init__(f"invalid action {action!r:.60}; expected 0 FOUND, 1 MOVE_FORWARD, 2 TURN_LEFT, 3 TURN_RIGHT")

    def __reduce__(self):  # picklable, for errors raised in worker processes
        return (type(self), (self.action,))


class MissingObservation(SgolamError, KeyError):
    """An agent read an observation its track does not give (``task/spec.py``: ``Observations``).
    A KeyError, as a plain dict's would be, whose one line says what the key is now."""

    def __init__(self, key: str, fix: str):
        self.key, self.fix = key, fix
        super().__init__(key, fix)

    def __str__(self) -> str:
        return f"the observations have no {self.key!r} (fix: {self.fix})"

    def __reduce__(self):  # picklable, for errors raised in worker processes
        return (type(self), (self.key, self.fix))
