"""The pids cgroup that caps a sandboxed agent's processes, root's included."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from sgolam_cli.eval.isolation.process_cap import PIDS_ROOT, joined, open_cap, remove_cap


def test_no_pids_hierarchy_means_no_cap_and_the_command_as_it_is(tmp_path):
    assert open_cap(10, root=tmp_path) is None
    assert joined(["bwrap", "--", "python"], None) == ["bwrap", "--", "python"]
    remove_cap(None)


def test_a_cap_holds_what_its_launcher_starts_and_goes_once_they_end():
    group = open_cap(5)
    if group is None:
        pytest.skip(f"no writable pids cgroup hierarchy at {PIDS_ROOT} (not root, or cgroup v2 only)")
    script = "import os\nn = 0\ntry:\n    for _ in range(20):\n        if os.fork() == 0:\n" \
             "            import time; time.sleep(2); os._exit(0)\n        n += 1\nexcept OSError as e:\n" \
             "    print('stopped', n, e.strerror)\n"
    done = subprocess.run(joined([sys.executable, "-c", script], group), capture_output=True, text=True, timeout=60)
    assert done.stdout.startswith("stopped ") and int(done.stdout.split()[1]) < 5, done.stdout + done.stderr
    remove_cap(group, wait_s=10)
    assert not group.exists()


def test_the_empty_cgroups_of_gone_evaluators_are_removed(tmp_path):
    root = tmp_path / "pids"
    root.mkdir()
    (root / "cgroup.procs").write_text("")
    gone, alive = root / "sgolam-agent-999999999-0", root / f"sgolam-agent-{os.getpid()}-7"
    gone.mkdir()
    alive.mkdir()
    group = open_cap(5, root=root)  # a plain folder here: pids.max is just a file in it
    assert group is not None and group.exists()
    assert not gone.exists() and alive.exists()
