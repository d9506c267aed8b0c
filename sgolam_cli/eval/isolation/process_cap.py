"""A cap on a plug-in's processes that holds for root too: a cgroup of the ``pids`` controller.

RLIMIT_NPROC counts a user's processes, and the kernel does not apply it to root (uid 0 in the
first user namespace, whatever the sandbox's namespaces say), so a fork bomb of an agent that
root started is bounded only by its timeouts. A ``pids`` cgroup (``pids.max``) bounds the
processes of its members whoever they are. Where the cgroup v1 ``pids`` hierarchy is mounted
and writable (as root), each sandboxed agent gets a cgroup of its own, joined by its launcher
before ``bwrap`` starts and removed when the agent has ended; elsewhere there is none, and the
rlimit is the cap (a user other than root).
"""

from __future__ import annotations

import itertools
import os
import time
from pathlib import Path

PIDS_ROOT = Path("/sys/fs/cgroup/pids")  # cgroup v1's pids hierarchy, as Debian mounts it
REMOVE_WAIT_S = 2.0  # the PID namespace's processes end shortly after the agent's own
_names = itertools.count()


def open_cap(processes: int, root: Path = PIDS_ROOT) -> Path | None:
    """A new cgroup allowing at most ``processes`` tasks, or None where none can be made."""
    if not (root / "cgroup.procs").exists() or not os.access(root, os.W_OK):
        return None
    _remove_orphans(root)
    group = root / f"sgolam-agent-{os.getpid()}-{next(_names)}"
    try:
        group.mkdir()
        (group / "pids.max").write_text(f"{processes}\n")
    except OSError:
        remove_cap(group, wait_s=0)
        return None
    return group


def joined(command: list[str], group: Path | None) -> list[str]:
    """The command, started by a shell that first moves itself into ``group`` (None: as it is)."""
    if group is None:
        return command
    return ["/bin/sh", "-c", 'echo $$ > "$0/cgroup.procs" && exec "$@"', str(group), *command]


def remove_cap(group: Path | None, wait_s: float = REMOVE_WAIT_S) -> None:
    """Removes the cgroup once its last task has ended (waiting up to ``wait_s``)."""
    if group is None:
        return
    deadline = time.monotonic() + wait_s
    while True:
        try:
            group.rmdir()
            return
        except FileNotFoundError:
            return
        except OSError:  # tasks left (EBUSY): the namespace is still being torn down
            if time.monotonic() >= deadline:
                return
            time.sleep(0.05)


def _remove_orphans(root: Path) -> None:
    """Removes the empty cgroups of evaluator processes that are gone (killed before their
    agents' cgroups could be removed)."""
    for group in root.glob("sgolam-agent-*-*"):
        try:
            maker = int(group.name.split("-")[2])
            os.kill(maker, 0)
        except ValueError:
            continue
        except ProcessLookupError:
            remove_cap(group, wait_s=0)
        except PermissionError:  # alive, another user's
            continue
