"""A plug-in that tries one way out of its process, for tests/eval/test_sandbox.py.

``SGOLAM_AGENT_PROBE`` names the probe and ``SGOLAM_AGENT_PROBE_ARG`` its argument (variables
named ``SGOLAM_AGENT_*`` are the agent's: the sandbox passes them). reset() runs the probe and
raises ``ProbeResult`` with what happened, which the test reads from the proxy's AgentFailed.
"""

from __future__ import annotations

import os
import resource
import signal
import socket
from typing import Any

from sgolam_cli.agents.base import FOUND


class ProbeResult(RuntimeError):
    pass


def _read(path: str) -> str:
    with open(path) as f:
        return f"read {len(f.read())} characters of {path}"


def holders(marker: str, file: str = "cmdline") -> list[str]:
    """The processes visible here whose /proc/PID/<file> (command line, environment) holds the marker."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/{file}", "rb") as f:
                if marker.encode() in f.read():
                    found.append(pid)
        except OSError:
            continue
    return found


def _processes(marker: str) -> str:
    """The processes visible in /proc, and those whose command line holds the marker."""
    visible = len([p for p in os.listdir("/proc") if p.isdigit()])
    return f"{visible} processes visible, {len(holders(marker))} holding {marker!r}"


def _connect(port: str) -> str:
    with socket.create_connection(("127.0.0.1", int(port)), timeout=5) as s:
        return f"connected, got {s.recv(16)!r}"


def _fork(count: str) -> str:
    children = 0
    try:
        for _ in range(int(count)):
            if os.fork() == 0:
                signal.pause()  # each child waits: the bomb's processes stay until they are ended
                os._exit(0)
            children += 1
    except OSError as e:
        return f"forked {children}, then {e.strerror}; RLIMIT_NPROC {resource.getrlimit(resource.RLIMIT_NPROC)}"
    return f"forked {children}; RLIMIT_NPROC {resource.getrlimit(resource.RLIMIT_NPROC)}"


def _allocate(gib: str) -> str:
    block = bytearray(int(float(gib) * 2**30))
    return f"allocated {len(block)} bytes"


def _stop_parent(_: str) -> str:
    os.kill(os.getppid(), signal.SIGSTOP)
    return f"sent SIGSTOP to {os.getppid()}"


PROBES = {"read": _read, "processes": _processes, "connect": _connect, "fork": _fork, "allocate": _allocate,
          "stop_parent": _stop_parent, "environment": lambda _: " ".join(sorted(os.environ))}


class Probe:
    def reset(self, task_info: Any) -> None:
        probe, arg = os.environ.get("SGOLAM_AGENT_PROBE", ""), os.environ.get("SGOLAM_AGENT_PROBE_ARG", "")
        try:
            outcome = PROBES[probe](arg)
        except Exception as e:  # the wall: what stopped it
            outcome = f"blocked: {type(e).__name__}: {e}"
        if probe != "stop_parent":
            raise ProbeResult(outcome)

    def act(self, observations: dict) -> int:
        return FOUND
