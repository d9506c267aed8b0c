"""How long `sgolam report` takes on run folders, beyond the runs themselves.

usage: python benchmarks/report_time.py RUN_DIR [RUN_DIR ...] [--rounds N=5]   (from the checkout's root)

Each round runs the whole command (`python -m sgolam_cli.cli report ...`) in a fresh process, as
a user would, imports included, and writes the report to a temporary folder. Prints the wall
clock (mean, median, p95 [s]) and the CPU time of the process (mean [s]): on a loaded machine the
wall clock also counts the waits for a core; the CPU time does not. The target (issue 16): under
30 s for a full val run.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def main(args: list[str]) -> None:
    rounds = 5
    if "--rounds" in args:
        at = args.index("--rounds")
        rounds, args = int(args[at + 1]), args[:at] + args[at + 2:]
    if not args:
        sys.exit(__doc__)
    walls, cpus = [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "report.html"
        for _ in range(rounds):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            started = time.perf_counter()
            subprocess.run([sys.executable, "-m", "sgolam_cli.cli", "report", *args, "--out", str(out)], check=True,
                           stdout=subprocess.DEVNULL)
            walls.append(time.perf_counter() - started)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        size = out.stat().st_size
    w = np.array(walls)
    print(f"sgolam report {' '.join(args)}: {rounds} rounds, {size / 1e6:.1f} MB of HTML")
    print(f"wall [s]: mean {w.mean():.2f}  median {np.median(w):.2f}  p95 {np.quantile(w, 0.95):.2f}  "
          f"max {w.max():.2f}")
    print(f"CPU [s]: mean {np.mean(cpus):.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
