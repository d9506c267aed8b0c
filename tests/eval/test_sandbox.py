"""Each wall of a plug-in's sandbox (eval/isolation/sandbox.py), shown by a plug-in that tries to get past it
(tests/eval/sandbox_probes.py), and shown to be the sandbox's: without it, the same probe gets
through. Skipped where bubblewrap cannot run (the sandbox is then off, and run.json says so)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
import time
import uuid
from pathlib import Path

import pytest

from sgolam_cli.eval.isolation.agent_proxy import AgentFailed, AgentProxy, Isolation
from sgolam_cli.eval.isolation.process_cap import open_cap, remove_cap
from sgolam_cli.eval.isolation.sandbox import Limits, sandbox_problem
from sgolam_cli.task.spec import TaskInfo
from tests.eval.sandbox_probes import holders

pytestmark = pytest.mark.skipif(sandbox_problem() is not None, reason=f"no sandbox here: {sandbox_problem()}")
PROBE = "tests.eval.sandbox_probes:Probe"
INFO = TaskInfo(goals=(0,), image_size=(4, 4), hfov_deg=79.0, camera_height=0.88, max_depth=5.0, forward_step=0.25,
                turn_angle_deg=30.0, success_distance=1.5, max_steps=10, agent_radius=0.18, seed=1)
REPO = Path(__file__).resolve().parents[2]


def probe(monkeypatch, name: str, arg: object = "", sandbox: bool = True, limits: Limits = Limits()) -> str:
    """What the probe's reset() found, in the sandbox or as the user."""
    monkeypatch.setenv("SGOLAM_AGENT_PROBE", name)
    monkeypatch.setenv("SGOLAM_AGENT_PROBE_ARG", str(arg))
    agent = AgentProxy(PROBE, None, Isolation(step_timeout_s=60, sandbox=sandbox, limits=limits))
    try:
        agent.reset(INFO)
    except AgentFailed as e:
        return str(e).strip().splitlines()[-1].removeprefix("tests.eval.sandbox_probes.ProbeResult: ")
    finally:
        agent.close()
    raise AssertionError("the probe reported nothing")


@pytest.fixture
def other_run(tmp_path) -> Path:
    path = tmp_path / "runs" / "oracle" / "results.jsonl"
    path.parent.mkdir(parents=True)
    path.write_text('{"actions": "1111"}\n')
    return path


def test_other_runs_are_not_there(monkeypatch, other_run):
    assert probe(monkeypatch, "read", other_run).startswith("blocked: FileNotFoundError")
    assert probe(monkeypatch, "read", other_run, sandbox=False) == f"read 20 characters of {other_run}"


def test_the_evaluators_processes_and_their_command_lines_are_not_there(monkeypatch):
    marker = f"episodes/{uuid.uuid4().hex}.json"  # in an evaluator's command line, which /proc/PID/cmdline holds
    evaluator = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)", marker])
    try:
        inside = probe(monkeypatch, "processes", marker)
        outside = probe(monkeypatch, "processes", marker, sandbox=False)
    finally:
        evaluator.kill()
        evaluator.wait()
    assert inside.endswith(f"0 holding {marker!r}") and int(inside.split()[0]) <= 3  # its own, bwrap's init
    assert f"1 holding {marker!r}" in outside


def test_the_network_is_not_there(monkeypatch):
    server = socket.create_server(("127.0.0.1", 0))
    threading.Thread(target=lambda: server.accept()[0].sendall(b"hello"), daemon=True).start()
    port = server.getsockname()[1]
    try:
        assert probe(monkeypatch, "connect", port).startswith("blocked: ConnectionRefusedError")
        assert probe(monkeypatch, "connect", port, sandbox=False) == "connected, got b'hello'"
    finally:
        server.close()


def test_the_evaluators_environment_is_not_there(monkeypatch):
    monkeypatch.setenv("SGOLAM_NOISE_KEY", "the host's secret")
    monkeypatch.setenv("AWS_SECRET_ACCESS_KEY", "x")
    inside = probe(monkeypatch, "environment").split()
    assert "SGOLAM_NOISE_KEY" not in inside and "AWS_SECRET_ACCESS_KEY" not in inside
    assert "SGOLAM_AGENT_PROBE" in inside  # the agent's own variables are passed
    outside = probe(monkeypatch, "environment", sandbox=False).split()
    assert "SGOLAM_NOISE_KEY" not in outside and "AWS_SECRET_ACCESS_KEY" in outside  # the key never


def test_50_gb_of_memory_are_refused(monkeypatch):
    assert probe(monkeypatch, "allocate", 50).startswith("blocked: MemoryError")
    assert probe(monkeypatch, "allocate", 0.5, limits=Limits(memory_bytes=2**30)).startswith("allocated")


def caps_processes_here() -> bool:
    group = open_cap(1)
    remove_cap(group, wait_s=0)
    return group is not None


def test_a_fork_bombs_processes_are_limited_and_end_with_the_agent(monkeypatch):
    token = uuid.uuid4().hex
    monkeypatch.setenv("SGOLAM_AGENT_TOKEN", token)
    found = probe(monkeypatch, "fork", 300)
    assert found.endswith("RLIMIT_NPROC (256, 256)")  # per user: enforced where the user is not root
    if os.geteuid() != 0 or caps_processes_here():  # root: the pids cgroup caps it
        assert "then Resource temporarily unavailable" in found
    deadline = time.monotonic() + 10  # the kernel ends the namespace's processes once its first one is gone
    while holders(token, "environ") and time.monotonic() < deadline:
        time.sleep(0.1)
    assert holders(token, "environ") == []  # the agent's end took every process it started


STOPPER = """import sys
sys.path.insert(0, sys.argv[1])
from tests.eval.test_sandbox import INFO, PROBE
from sgolam_cli.eval.isolation.agent_proxy import AgentProxy, Isolation
agent = AgentProxy(PROBE, None, Isolation(sandbox=sys.argv[2] == "1"))
agent.reset(INFO)
agent.close()
print("done")
"""


@pytest.mark.parametrize("sandbox", [True, False])
def test_the_agent_cannot_stop_its_evaluator(monkeypatch, sandbox):
    env = {**os.environ, "SGOLAM_AGENT_PROBE": "stop_parent"}
    worker = subprocess.Popen([sys.executable, "-c", STOPPER, str(REPO), "1" if sandbox else "0"], env=env,
                              stdout=subprocess.PIPE, text=True, cwd=REPO)
    try:
        out, _ = worker.communicate(timeout=60 if sandbox else 15)
        stopped = False
    except subprocess.TimeoutExpired:
        stopped = True
    finally:
        worker.send_signal(signal.SIGCONT)
        worker.kill()
        worker.wait()
    if sandbox:
        assert not stopped and out.strip() == "done"
    else:
        assert stopped  # as the user, the plug-in froze its evaluator: the wall is the sandbox's


def test_a_worker_without_bwrap_says_so_in_one_line(monkeypatch):
    """The head node found bwrap; a worker of a cluster may not have it."""
    from sgolam_cli.errors import InputError
    from sgolam_cli.eval.isolation import sandbox

    monkeypatch.setattr(sandbox, "BWRAP", "/no/such/bwrap")
    with pytest.raises(InputError, match=r"--no-sandbox: cannot run /no/such/bwrap .*install bubblewrap there"):
        AgentProxy(PROBE, None, Isolation())
