"""A renderer that cannot start would fail every episode the same way: `sgolam eval` stops at the
first one with the fault's one line (exit 70), writing no error rows, on one worker and on two."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from sgolam_cli.cli.exit_codes import FAULT
from sgolam_cli.sim.gl_backend import CHOSEN_VAR

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_renderer_that_cannot_start_stops_the_run_with_one_line(tmp_path, workers):
    # EGL chosen (as if probed), while PyOpenGL is told to load OSMesa: no context can start
    env = {**os.environ, "MUJOCO_GL": "egl", CHOSEN_VAR: "egl", "PYOPENGL_PLATFORM": "osmesa"}
    out = tmp_path / "run"
    done = subprocess.run([sys.executable, "-m", "sgolam_cli.cli", "eval", "episodes/minival.json", "--agent",
                           "random", "--out", str(out), "--workers", workers],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == FAULT, done.stderr[-2000:]
    lines = [ln for ln in done.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: PyOpenGL was loaded for the 'osmesa' platform"), lines
    assert "--resume" in lines[0]
    assert not (out / "results.jsonl").exists() or (out / "results.jsonl").read_text() == ""
    assert not (out / "errors.log").exists()
    assert done.stdout == ""  # no metric table
