"""GL contexts kept between renderers (a scene switch), what they report, and which GPU a worker
takes: the frames stay the same, and only a machine of several GPUs gets placements."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from sgolam_cli.embodiment import CameraSpec
from sgolam_cli.sim import gl_context
from sgolam_cli.sim.gl_backend import DEVICE_VAR, THREADS_VAR, place_worker, software_threads, worker_device
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.task.scene import compile_scene

CAMERA = CameraSpec(96, 96)
SCENE = "minival/house_0000"
POSE = ((3.0, 3.0), 0.7)
REPO = Path(__file__).resolve().parents[2]


def _frame(renderer: SceneRenderer) -> tuple[np.ndarray, np.ndarray]:
    return renderer.render(*POSE)


def test_a_kept_context_renders_the_frames_of_a_fresh_one():
    first = SceneRenderer(compile_scene("scenes", SCENE), CAMERA)
    fresh = SceneRenderer(compile_scene("scenes", SCENE), CAMERA)  # the kept one is taken: a new context
    frames = [_frame(first), _frame(fresh)]
    context = first._gl
    fresh.close()
    first.close()  # kept; the one kept before it is freed
    again = SceneRenderer(compile_scene("scenes", SCENE), CAMERA)
    assert again._gl is context
    frames.append(_frame(again))
    other_size = SceneRenderer(compile_scene("scenes", SCENE), CameraSpec(64, 64))
    assert other_size._gl is not context
    other_size.close()
    again.close()
    for rgb, depth in frames[1:]:
        assert np.array_equal(rgb, frames[0][0]) and np.array_equal(depth, frames[0][1])


def test_the_renderer_says_what_draws():
    with SceneRenderer(compile_scene("scenes", SCENE), CAMERA) as renderer:
        info = renderer.gl_info
    assert set(info) == {"vendor", "renderer", "version"}
    assert all(info.values()) and info["version"][0].isdigit()


def test_workers_spread_over_gpus_only_where_there_are_several():
    egl = {"MUJOCO_GL": "egl"}
    assert [worker_device(w, 3, egl) for w in range(5)] == ["0", "1", "2", "0", "1"]
    assert worker_device(1, 1, egl) is None  # one GPU: mujoco's own choice, as before
    assert worker_device(1, 0, egl) is None  # llvmpipe only: untouched
    assert worker_device(1, 4, {**egl, DEVICE_VAR: "2"}) is None  # the user's choice stands
    assert worker_device(1, 4, {"MUJOCO_GL": "osmesa"}) is None


def test_workers_that_fill_the_cores_draw_without_rasterizer_threads():
    assert software_threads(2, 2, {}) == "0" and software_threads(3, 2, {}) == "0"
    assert software_threads(1, 2, {}) is None  # spare cores: Mesa's default
    assert software_threads(2, 2, {THREADS_VAR: "4"}) is None  # the user's choice stands
    env = {"MUJOCO_GL": "osmesa"}
    place_worker(0, workers=10**6, environ=env)
    assert env[THREADS_VAR] == "0"
    place_worker(0, environ=(env := {}))  # a worker of unknown count (Ray's): untouched
    assert THREADS_VAR not in env


def _nvidia_gpu() -> bool:
    if not shutil.which("nvidia-smi"):
        return False
    try:
        return subprocess.run(["nvidia-smi", "-L"], capture_output=True, timeout=30).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


@pytest.mark.skipif(not _nvidia_gpu(), reason="no NVIDIA GPU on this machine (nvidia-smi -L fails)")
def test_egl_renders_on_the_nvidia_gpu():
    script = ("from sgolam_cli.sim import gl_backend; gl_backend.configure(); "
              "from sgolam_cli.sim.renderer import SceneRenderer; from sgolam_cli.task.scene import compile_scene; "
              f"r = SceneRenderer(compile_scene('scenes', {SCENE!r})); rgb, depth = r.render(*{POSE!r}); "
              "print(r.gl_info['vendor']); print(int(rgb.std() > 5 and (depth > 0).mean() > 0.5))")
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "SGOLAM_GL_BACKEND")}
    done = subprocess.run([sys.executable, "-c", script], env={**env, "MUJOCO_GL": "egl"}, cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    vendor, frame_ok = done.stdout.splitlines()[-2:]
    assert "NVIDIA" in vendor, f"EGL drew on {vendor!r}"
    assert frame_ok == "1", "the frame is blank"
