"""A plug-in agent's process in a sandbox: bubblewrap (``bwrap``, Debian's ``bubblewrap``) on Linux.

The agent's process (``agent_host``) already sees only its socket and the images' shared memory
file. The sandbox takes away what it could still reach as the user's own process:

- the network (its own network namespace: a loopback and nothing else);
- the other processes (its own PID namespace and ``/proc``: the evaluator, its workers and their
  command lines, environments and open files are not there to read, stop or trace);
- the file system, but for read-only system paths (``/usr`` and the links into it, the
  dynamic loader's cache), the Python installation that runs it, this evaluator's package, the
  plug-in's own top-level package (or module file) and its config file; an empty ``/tmp`` of
  ``TMP_BYTES`` is its only writable place. No run folder, episode file, scene or home folder;
- the environment, but for ``KEPT_VARIABLES`` (locale, thread counts, the GPU's) and those
  named ``SGOLAM_AGENT_*``, which are the agent's: the evaluator's own (``SGOLAM_NOISE_KEY``
  above all) stay out;
- and every process it starts ends with it (``--die-with-parent``; a new session, so it cannot
  push input to a terminal).

``Limits`` (memory, processes, file size) are set by the agent's process on itself before it
imports the plug-in (``agent_proxy.BOOTSTRAP``), sandboxed or not. The process limit, an rlimit,
does not hold for root: there a ``pids`` cgroup holds it (``process_cap``), where one can be made. A GPU (``/dev/nvidia*``,
``/dev/dri``) stays usable.
"""

from __future__ import annotations

import functools
import glob
import os
import shutil
import subprocess
import sys
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

BWRAP = "bwrap"
TMP_BYTES = 512 * 2**20  # [B] the sandbox's /tmp, held in memory
SYSTEM_PATHS = ("/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32")
SYSTEM_FILES = ("/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/alternatives", "/etc/localtime")
GPU_DEVICES = ("/dev/nvidia*", "/dev/dri")
KEPT_VARIABLES = ("PATH", "LANG", "LANGUAGE", "LC_ALL", "LC_CTYPE", "TZ", "TERM", "OMP_NUM_THREADS",
                  "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "CUDA_VISIBLE_DEVICES", "NVIDIA_VISIBLE_DEVICES",
                  "NVIDIA_DRIVER_CAPABILITIES", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_")
AGENT_PREFIX = "SGOLAM_AGENT_"  # variables a user sets for the agent


@dataclass(frozen=True)
class Limits:
    """What a plug-in's process may use: memory (its heap and other data mappings, RLIMIT_DATA,
    which leaves a GPU driver's address-space reservations alone), processes and threads of its
    user (RLIMIT_NPROC: not enforced for root), and the size of any file it writes (RLIMIT_FSIZE)."""

    memory_bytes: int = 8 * 2**30
    processes: int = 256
    file_bytes: int = 2**30

    def argv(self) -> list[str]:
        return [str(self.memory_bytes), str(self.processes), str(self.file_bytes)]


def agent_environment(environ: dict[str, str]) -> dict[str, str]:
    """The environment a sandboxed agent gets: KEPT_VARIABLES and SGOLAM_AGENT_*, HOME in /tmp."""
    kept = {k: v for k, v in environ.items() if k in KEPT_VARIABLES or k.startswith(AGENT_PREFIX)}
    return {**kept, "HOME": "/tmp", "TMPDIR": "/tmp"}


def python_paths(python: str) -> list[Path]:
    """The folders an interpreter needs: its installation (the venv, and the Python it links to)."""
    paths = {Path(sys.prefix), Path(sys.base_prefix), Path(sys.exec_prefix), Path(sys.base_exec_prefix)} \
        if python == sys.executable else set()
    for exe in (Path(python).absolute(), Path(python).resolve()):
        paths.add(exe.parent.parent if exe.parent.name == "bin" else exe.parent)
    return sorted(p for p in paths if str(p) not in ("/", "/usr") and p.exists())


def sandboxed(command: list[str], visible: Iterable[Path], workdir: Path | None) -> list[str]:
    """bwrap's command line that runs ``command`` in the sandbox, ``visible`` paths read-only."""
    size = ["--size", str(TMP_BYTES)] if _sizes_tmpfs() else []
    args = [BWRAP, "--unshare-all", "--die-with-parent", "--new-session", "--proc", "/proc", "--dev", "/dev",
            *size, "--tmpfs", "/tmp"]
    for path in SYSTEM_PATHS:
        if os.path.islink(path):
            args += ["--symlink", os.readlink(path), path]
        elif os.path.isdir(path):
            args += ["--ro-bind", path, path]
    for path in SYSTEM_FILES:
        args += ["--ro-bind-try", path, path]
    for pattern in GPU_DEVICES:
        for device in sorted(glob.glob(pattern)):
            args += ["--dev-bind", device, device]
    for path in sorted({str(Path(p).absolute()) for p in visible}):
        args += ["--ro-bind", path, path]
    if workdir is not None:
        args += ["--chdir", str(workdir)]
    return [*args, "--", *command]


@functools.cache
def _sizes_tmpfs() -> bool:
    """Whether this bwrap takes --size (0.10 and later); an older one's /tmp is the kernel's default
    size, half the memory."""
    try:
        return "--size" in subprocess.run([BWRAP, "--help"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return False


@functools.cache
def sandbox_problem() -> str | None:
    """Why the sandbox cannot run here (no bwrap, no user namespaces, not Linux), or None."""
    if not sys.platform.startswith("linux"):
        return f"bubblewrap runs on Linux only, not {sys.platform}"
    if shutil.which(BWRAP) is None:
        return "bwrap is not installed (Debian and Ubuntu: apt-get install bubblewrap)"
    probe = sandboxed(["/bin/true"], [], None)
    try:
        done = subprocess.run(probe, capture_output=True, text=True, timeout=30, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.SubprocessError) as e:
        return f"bwrap cannot run ({e})"
    if done.returncode != 0:
        return "bwrap cannot make its namespaces here (" + (done.stderr.strip().splitlines() or ["?"])[-1] + ")"
    return None
