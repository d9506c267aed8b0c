"""Plug-in agents run isolated: each in a process of its own (``agent_host``), behind an
``AgentProxy`` that stands where the agent stood in the episode loop.

The built-in agents (``registry.BUILTIN``) are ours and run in the worker. A plug-in
(``module:Class``, ``gym:module:policy``) runs in a fresh interpreter, started with only its end
of a socket pair, so it cannot reach the task, the scene, the renderer or the run folder's open
files through frames, ``gc`` or inherited descriptors; it receives the ``TaskInfo`` and the
observations (the images through a shared memory file) and answers with actions. Only a plug-in that
asks for the privileged channel (``uses_ground_truth = True``) and runs with
``--allow-privileged`` gets a ``GroundTruthView``, served by the worker one request at a time;
its run is marked privileged.

On Linux the process runs in a sandbox (``sandbox``: bubblewrap) unless ``--no-sandbox``, and
limits its own memory, processes and file sizes before it imports the plug-in (``BOOTSTRAP``).

Whatever the agent's process does (raise, exit, die, hang past ``--step-timeout`` or
``--episode-timeout``), the proxy raises ``AgentFailed`` with what happened: the episode
becomes an error row, and the next episode gets a fresh process.
"""

from __future__ import annotations

import base64
import binascii
import io
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import numpy as np

import sgolam_cli
from sgolam_cli.agents.base import is_action, is_privileged
from sgolam_cli.agents.registry import BUILTIN, load_agent, plugin_location
from sgolam_cli.errors import InputError
from sgolam_cli.eval.isolation.agent_host import SHARED
from sgolam_cli.eval.isolation.agent_protocol import IMAGE_KEYS, SharedImages, pack, receive, send, unpack
from sgolam_cli.eval.isolation.process_cap import joined, open_cap, remove_cap
from sgolam_cli.eval.isolation.sandbox import Limits, agent_environment, python_paths, sandboxed
from sgolam_cli.field_reader import is_number
from sgolam_cli.task.spec import GroundTruthView, TaskInfo

START_TIMEOUT_S = 300.0  # [s] to start the agent's Python, import its module and build the agent
MAX_TIMEOUT_S = 7 * 24 * 3600.0  # [s] a week: longer waits overflow select()
CLOSE_WAIT_S = 2.0  # [s] for the agent's process to exit on its own once its socket is closed

# The agent's process imports exactly the sgolam_cli package of this evaluator, from its files,
# and nothing else of this environment: another interpreter (``--agent-python``) keeps its own
# site-packages (its own NumPy, its own torch).
BOOTSTRAP = """import importlib.util, resource, sys
limits = [(resource.RLIMIT_DATA, sys.argv[5]), (resource.RLIMIT_FSIZE, sys.argv[7])]
if sys.argv[8] == "sandbox":  # counted per user: outside a sandbox's own user, the user's other processes count
    limits.append((resource.RLIMIT_NPROC, sys.argv[6]))
for which, value in limits:
    hard = resource.getrlimit(which)[1]
    value = int(value) if hard == resource.RLIM_INFINITY else min(int(value), hard)
    resource.setrlimit(which, (value, value))
spec = importlib.util.spec_from_file_location("sgolam_cli", sys.argv[1], submodule_search_locations=[sys.argv[2]])
package = importlib.util.module_from_spec(spec)
sys.modules["sgolam_cli"] = package
spec.loader.exec_module(package)
from sgolam_cli.eval.isolation.agent_host import main
main(int(sys.argv[3]), int(sys.argv[4]))
"""

# glibc's malloc for the agent's process, unless the user set it: the images it copies out every
# step (0.45 MB at 256 x 256) come from the heap instead of fresh mmaps, whose page faults cost
# five times the copy (0.1 ms a step); freed memory is kept up to 64 MB for the next steps.
MALLOC = {"MALLOC_MMAP_THRESHOLD_": str(4 * 2**20), "MALLOC_TRIM_THRESHOLD_": str(64 * 2**20)}

# What the evaluator's environment holds for itself, never for an agent's process.
EVALUATOR_SECRETS = ("SGOLAM_NOISE_KEY",)

# The privileged channel's requests: each method and the forms of arguments it takes.
TRUTH_ARGUMENTS = {"pose": [()], "goal_index": [()], "goal_distance": [(), ("position",)],
                   "forward_from_here": [("number",)], "path_to_goal": [()]}


@dataclass(frozen=True)
class Isolation:
    """How plug-in agents run: their interpreter, how long they may take, and whether one that
    asks for the privileged channel gets it.

    Args:
        python: the interpreter of the agent's process; None is this one.
        step_timeout_s: the longest one reset() or act() may take [s]; None for no limit.
        episode_timeout_s: the longest an episode may take, from its reset() [s]; None for no limit.
        allow_privileged: serve the ground truth to a plug-in that asks for it (its run is marked).
        sandbox: run its process in the sandbox (``sandbox``); ``evaluate.prepare`` turns it off,
            with a warning, where the sandbox cannot run.
        limits: the memory, processes and file size it may use.
    """

    python: str | None = None
    step_timeout_s: float | None = 60.0
    episode_timeout_s: float | None = None
    allow_privileged: bool = False
    sandbox: bool = True
    limits: Limits = Limits()

    def __post_init__(self) -> None:
        for option, value in (("--step-timeout", self.step_timeout_s), ("--episode-timeout", self.episode_timeout_s)):
            if value is not None and not 0 < value <= MAX_TIMEOUT_S:
                raise InputError(option, f"{value:g} s is not a timeout",
                                 fix=f"give seconds in (0, {MAX_TIMEOUT_S:g}], or leave the option out")


class AgentFailed(RuntimeError):
    """The agent's process failed an episode; the message says how (its traceback, when it raised)."""


class NotAnAction:
    """What act() returned in the agent's process instead of an action, shown by its repr."""

    def __init__(self, text: str):
        self.text = text[:60]

    def __repr__(self) -> str:
        return self.text


def is_plugin(agent: str) -> bool:
    return agent not in BUILTIN


def open_agent(agent: str, config: Path | None, isolation: Isolation) -> Any:
    """The agent of a run: a built-in one here, a plug-in behind an ``AgentProxy``."""
    if is_plugin(agent):
        return AgentProxy(agent, config, isolation)
    return load_agent(agent, config)


def close_agent(agent: Any) -> None:
    """Stop a plug-in's process; a built-in agent needs nothing."""
    if isinstance(agent, AgentProxy):
        agent.close()


def check_agent(agent: str, config: Path | None, isolation: Isolation) -> bool:
    """Build the agent once, before any work starts; returns whether its run is privileged.

    Raises:
        InputError: the agent cannot be built, a plug-in asks for the privileged channel without
            ``allow_privileged``, or ``allow_privileged`` is given for a plug-in that does not ask.
    """
    opened = open_agent(agent, config, isolation)
    try:
        if is_plugin(agent) and isolation.allow_privileged and not is_privileged(opened):
            raise InputError("--allow-privileged", f"{agent} does not ask for the privileged channel "
                             "(uses_ground_truth = True)", fix="drop --allow-privileged")
        return is_privileged(opened)
    finally:
        close_agent(opened)


class AgentProxy:
    """A plug-in agent in its own process, with the Agent protocol: reset, act, and debug_state
    when the agent has one.

    Raises:
        InputError: the agent's process cannot start, or the agent cannot be built there, or it
            asks for the privileged channel without ``isolation.allow_privileged``.
    """

    def __init__(self, agent: str, config: Path | None, isolation: Isolation):
        self.agent, self.isolation = agent, isolation
        self._truth: GroundTruthView | None = None
        self._cap: Path | None = None  # the sandboxed process's pids cgroup (process_cap), where made
        self._steps, self._episode_end = 0, math.inf
        config = Path(config).absolute() if config is not None else None  # the same path in the sandbox
        self._start(isolation.python or sys.executable, config)
        try:
            loaded = self._load(config)
        except BaseException:
            self.close()
            raise
        self.uses_ground_truth = loaded.get("privileged") is True
        if loaded.get("debug_state") is True:  # so that pictures show its map, as they do in-process
            self.debug_state = self._debug_state
        if self.uses_ground_truth and not isolation.allow_privileged:
            self.close()
            raise InputError("--agent", f"{agent} asks for the privileged channel (uses_ground_truth = True)",
                             fix="add --allow-privileged to give it the task's ground truth (its run is marked "
                                 "privileged)")

    def _command(self, python: str, config: Path | None, fds: tuple[int, int]) -> tuple[list[str], dict[str, str]]:
        """The agent process's command line and environment: in the sandbox, or as this user's."""
        package = Path(sgolam_cli.__file__).resolve().parent
        sandbox = self.isolation.sandbox
        command = [python, "-c", BOOTSTRAP, str(package / "__init__.py"), str(package), *map(str, fds),
                   *self.isolation.limits.argv(), "sandbox" if sandbox else "user"]
        environ = {**MALLOC, **os.environ}
        if not sandbox:
            return command, {k: v for k, v in environ.items() if k not in EVALUATOR_SECRETS}
        located = plugin_location(self.agent)
        code = located[1] if located else []
        visible = [*python_paths(python), package, *code, *([config] if config is not None else [])]
        workdir = code[0].parent if code else Path("/tmp")  # where the module imports from, as from the cwd
        wrapped = sandboxed(command, visible, workdir)
        if shutil.which(wrapped[0]) is None:  # said here: behind the cap's shell it would say it less clearly
            raise InputError("--no-sandbox", f"cannot run {wrapped[0]} (no such program)",
                             fix="install bubblewrap there, or pass --no-sandbox")
        self._cap = open_cap(self.isolation.limits.processes)
        return joined(wrapped, self._cap), agent_environment(environ)

    def _start(self, python: str, config: Path | None) -> None:
        if shutil.which(python) is None:  # said here: in the sandbox, bwrap would say it less clearly
            raise InputError("--agent-python", f"cannot run {python} (no such program)",
                             fix="give the path of a Python interpreter")
        ours, theirs = socket.socketpair()
        self._images = SharedImages.create()
        try:
            command, environ = self._command(python, config, (theirs.fileno(), self._images.fd))
        except InputError:
            for end in (ours, theirs, self._images):
                end.close()
            self._images = None
            raise
        try:
            self._proc = subprocess.Popen(
                command, pass_fds=(theirs.fileno(), self._images.fd), stdin=subprocess.DEVNULL, env=environ,
                start_new_session=True)  # its own process group: stopping it stops what it started
        except OSError as e:
            ours.close()
            self._images.close()
            remove_cap(self._cap, wait_s=0)
            option, fix = (("--no-sandbox", "install bubblewrap there, or pass --no-sandbox") if command[0] != python
                           else ("--agent-python", "give the path of a Python interpreter"))  # bwrap missing on a worker
            raise InputError(option, f"cannot run {command[0]} ({e.strerror or e})", fix=fix) from None
        finally:
            theirs.close()
        self._conn: Connection | None = Connection(ours.detach())

    def _load(self, config: Path | None) -> dict[str, Any]:
        try:
            loaded = self._call({"op": "load", "agent": self.agent, "config": str(config) if config else None},
                                "loading the agent", [(time.monotonic() + START_TIMEOUT_S, f"{START_TIMEOUT_S:g} s")])
        except AgentFailed as e:
            problem = str(e).strip().splitlines()[-1]
            raise InputError("--agent", f"{self.agent} could not be created: {problem}",
                             fix="run the agent's module with --agent-python's interpreter to see why") from None
        if loaded.get("op") == "refused":
            raise InputError(str(loaded.get("source")), str(loaded.get("problem")),
                             loaded.get("field") and str(loaded["field"]), loaded.get("fix") and str(loaded["fix"]))
        return self._expect(loaded, "loaded", "loading the agent")

    @property
    def pid(self) -> int:
        """The agent's process."""
        return self._proc.pid

    def reset(self, task_info: TaskInfo, ground_truth: GroundTruthView | None = None) -> None:
        self._truth = ground_truth if self.uses_ground_truth else None
        self._steps = 0
        timeout = self.isolation.episode_timeout_s
        self._episode_end = time.monotonic() + timeout if timeout is not None else math.inf
        reply = self._call({"op": "reset", "task_info": pack(asdict(task_info)), "privileged": self._truth is not None},
                           "reset()", self._limits())
        self._expect(reply, "ready", "reset()")

    def act(self, observations: dict[str, Any]) -> Any:
        self._steps += 1
        what = f"act() at step {self._steps}"
        # not without a renderer, nor once the process is stopped (the call below then says so)
        shared = self._images is not None and all(observations.get(k) is not None for k in IMAGE_KEYS)
        layout = None
        if shared:
            if not self._images.fits(observations):
                layout = self._images.resize(observations)  # the agent's process maps it anew
            self._images.write(observations)
        request = {"op": "act", "images": layout, "observations": pack(
            {k: (SHARED if shared else None) if k in IMAGE_KEYS else v for k, v in observations.items()})}
        reply = self._call(request, what, self._limits())
        if reply.get("op") == "returned" and isinstance(reply.get("repr"), str):
            return NotAnAction(reply["repr"])  # the episode loop stops the run on it
        action = self._expect(reply, "action", what).get("action")
        if not is_action(action):
            raise self._fault(f"answered {what} with {action!r:.60}, not an action")
        return action

    def _debug_state(self) -> dict[str, Any] | None:
        reply = self._expect(self._call({"op": "debug_state"}, "debug_state()", self._limits()), "state",
                             "debug_state()")
        if reply.get("npz") is None:
            return None
        try:
            with np.load(io.BytesIO(base64.b64decode(str(reply["npz"]))), allow_pickle=False) as arrays:
                return {key: arrays[key] for key in arrays.files}
        except (ValueError, OSError, binascii.Error) as e:
            raise self._fault(f"sent a debug_state() that is not an .npz of arrays ({e})") from None

    def _limits(self) -> list[tuple[float, str]]:
        """(deadline, the option that sets it) of a call of reset() or act() starting now."""
        step, episode = self.isolation.step_timeout_s, self.isolation.episode_timeout_s
        limits = [(math.inf, "")]
        if step is not None:
            limits.append((time.monotonic() + step, f"--step-timeout {step:g} s"))
        if episode is not None:
            limits.append((self._episode_end, f"--episode-timeout {episode:g} s"))
        return limits

    def _call(self, request: dict[str, Any], what: str, limits: list[tuple[float, str]]) -> dict[str, Any]:
        """Send a request and wait for its reply, answering ground-truth requests meanwhile."""
        if self._conn is None:
            raise AgentFailed(f"the agent's process was stopped before {what}")
        deadline, limit = min(limits)
        try:
            send(self._conn, request)
            while True:
                wait = deadline - time.monotonic()
                if not self._conn.poll(None if math.isinf(wait) else max(wait, 0.0)):
                    self.close(kill=True)
                    raise AgentFailed(f"{what} took longer than {limit}: the agent's process was stopped")
                reply = receive(self._conn)
                if reply.get("op") != "truth":
                    break
                send(self._conn, {"op": "truth", "value": pack(self._answer_truth(reply, what))})
        except (EOFError, BrokenPipeError, ConnectionResetError):
            code = self._stopped()
            raise AgentFailed(f"the agent's process exited (exit code {code}) during {what}") from None
        except (OSError, ValueError) as e:  # a frame too long, or not JSON
            raise self._fault(f"sent what is not a message ({e}) during {what}") from None
        if reply.get("op") == "raised":
            raise AgentFailed(str(reply.get("traceback")))
        return reply

    def _answer_truth(self, request: dict[str, Any], what: str) -> Any:
        """The ground truth one request asks for, if this agent may have it and asks properly."""
        method, args = request.get("method"), request.get("args")
        if self._truth is None:
            raise self._fault(f"asked for the ground truth ({method!r:.40}) in {what} without the privileged channel")
        forms = TRUTH_ARGUMENTS.get(method) if isinstance(method, str) else None
        if forms is None or not isinstance(args, list) or not _args_fit(args, forms):
            raise self._fault(f"asked the ground truth for {method!r:.40}{args!r:.60} in {what}")
        if method == "goal_distance" and args:
            args = [np.asarray(args[0], float)]
        return getattr(self._truth, method)(*args)

    def _expect(self, reply: dict[str, Any], op: str, what: str) -> dict[str, Any]:
        if reply.get("op") != op:
            raise self._fault(f"answered {what} with {str(reply.get('op'))!r:.40}")
        return reply

    def _fault(self, problem: str) -> AgentFailed:
        """The agent's process broke the protocol: it is stopped, its episode fails."""
        self.close(kill=True)
        return AgentFailed(f"the agent's process {problem}")

    def _stopped(self) -> int | None:
        """Close the process (it is gone, or going) and return its exit code."""
        proc = self._proc
        self.close()
        return proc.returncode

    def close(self, kill: bool = False) -> None:
        """Stop the agent's process (at once with kill, else once it has left its loop) and
        whatever it started in its process group."""
        if self._conn is not None:
            self._conn.close()  # EOF: its loop ends
            self._conn = None
        if self._proc.returncode is None:
            try:
                self._proc.wait(0 if kill else CLOSE_WAIT_S)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(self._proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):  # nothing of its group is left
            pass
        self._proc.wait()
        remove_cap(self._cap)
        self._cap = None
        if self._images is not None:
            self._images.close()
            self._images = None  # closed once: close() runs again after a fault


def _args_fit(args: list[Any], forms: list[tuple[str, ...]]) -> bool:
    """Whether a request's arguments take one of a method's forms: "number" is a finite
    number, "position" two of them."""
    return any(len(args) == len(form) and all(map(_fits, args, form)) for form in forms)


def _fits(value: Any, kind: str) -> bool:
    if kind == "position":
        return isinstance(value, list) and len(value) == 2 and all(_fits(v, "number") for v in value)
    return is_number(value)
