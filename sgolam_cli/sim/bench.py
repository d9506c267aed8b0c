"""Micro-benchmarks of the simulator: rendering per frame and collision checks per move.

Call ``sgolam_cli.sim.gl_backend.configure()`` before importing this module (it imports mujoco).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import mujoco
import numpy as np
import shapely

from sgolam_cli.sim.body import layout_body
from sgolam_cli.sim.renderer import SceneRenderer
from sgolam_cli.world.layout import Layout
from sgolam_cli.world.mjcf import AGENT_BODY, AGENT_CAMERA


def bench_render(scene_xml: str | Path, frames: int = 200, width: int = 256, height: int = 256,
                 seed: int = 0) -> dict[str, float]:
    """Median milliseconds per frame along a moving camera, for several ways of rendering.

    Poses are sampled on the free floor of the ``layout.json`` beside scene.xml when there is
    one, else on a circle about the model's centre.

    Returns:
        {"rgbd_one_pass_ms": SceneRenderer.render (RGB + depth from one render),
         "rgbd_two_pass_ms": mujoco.Renderer rendering RGB, then depth,
         "segmentation_ms": SceneRenderer.render_segmentation,
         "renderer_init_ms": creating a SceneRenderer (GL context included),
         "frames", "width", "height"}
    """
    scene_xml = Path(scene_xml)
    model = mujoco.MjModel.from_xml_path(str(scene_xml))
    poses = _poses(model, scene_xml.parent / "layout.json", frames, seed)
    start = time.perf_counter()
    renderer = SceneRenderer(model, width, height)
    init_ms = (time.perf_counter() - start) * 1e3
    try:
        one_pass = _median_ms(lambda p: renderer.render(p[:2], p[2]), poses)
        segmentation = _median_ms(lambda p: renderer.render_segmentation(p[:2], p[2]), poses)
    finally:
        renderer.close()
    two_pass = _two_pass_ms(model, poses, width, height)
    return {"rgbd_one_pass_ms": one_pass, "rgbd_two_pass_ms": two_pass,
            "segmentation_ms": segmentation, "renderer_init_ms": init_ms,
            "frames": float(frames), "width": float(width), "height": float(height)}


def bench_body(layout: Layout, moves: int = 2000, seed: int = 0) -> dict[str, float]:
    """Median microseconds per KinematicBody.move_forward (0.25 m) from random free poses."""
    body = layout_body(layout)
    rng = np.random.default_rng(seed)
    poses = [(x, y, rng.uniform(-math.pi, math.pi))
             for x, y in _free_points(layout, moves, rng, margin=body.radius)]
    times = []
    for x, y, yaw in poses:
        t0 = time.perf_counter()
        body.move_forward((x, y), yaw)
        times.append(time.perf_counter() - t0)
    return {"move_forward_us": float(np.median(times) * 1e6), "moves": float(len(poses))}


def _median_ms(step, poses: list[tuple[float, float, float]]) -> float:
    step(poses[0])  # warm-up: first frame uploads textures
    times = []
    for pose in poses:
        t0 = time.perf_counter()
        step(pose)
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def _two_pass_ms(model: mujoco.MjModel, poses, width: int, height: int) -> float:
    """mujoco.Renderer, RGB then depth: two renders per frame."""
    data = mujoco.MjData(model)
    mocap = model.body_mocapid[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, AGENT_BODY)]
    renderer = mujoco.Renderer(model, height, width)

    def step(pose):
        x, y, yaw = pose
        data.mocap_pos[mocap] = (x, y, 0.0)
        data.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)
        renderer.update_scene(data, AGENT_CAMERA)
        renderer.render()
        renderer.enable_depth_rendering()
        renderer.render()
        renderer.disable_depth_rendering()

    try:
        return _median_ms(step, poses)
    finally:
        renderer.close()


def _poses(model: mujoco.MjModel, layout_path: Path, count: int,
           seed: int) -> list[tuple[float, float, float]]:
    rng = np.random.default_rng(seed)
    if layout_path.exists():
        points = _free_points(Layout.load(layout_path), count, rng, margin=0.1)
    else:
        centre, radius = model.stat.center[:2], 0.25 * model.stat.extent
        angles = np.linspace(0, 2 * math.pi, count, endpoint=False)
        points = [tuple(centre + radius * np.array([math.cos(a), math.sin(a)])) for a in angles]
    return [(float(x), float(y), float(rng.uniform(-math.pi, math.pi))) for x, y in points]


def _free_points(layout: Layout, count: int, rng: np.random.Generator,
                 margin: float) -> list[tuple[float, float]]:
    free = layout.free_floor().buffer(-margin)
    if free.is_empty:
        raise ValueError(f"layout {layout.id!r} has no free floor {margin} m from obstacles")
    x0, y0, x1, y1 = free.bounds
    shapely.prepare(free)
    points: list[tuple[float, float]] = []
    while len(points) < count:
        xy = rng.uniform((x0, y0), (x1, y1), size=(4 * count, 2))
        inside = shapely.contains_xy(free, xy[:, 0], xy[:, 1])
        points.extend(map(tuple, xy[inside][: count - len(points)]))
    return points
