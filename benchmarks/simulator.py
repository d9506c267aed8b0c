"""Micro-benchmarks of the simulator: rendering per frame and collision checks per move.

usage: python benchmarks/simulator.py [SCENE_XML=scenes/val/house_0000/scene.xml] [FRAMES=200]

Prints the mean, median and p95 of each; a user waits for the mean. The renderer skips the geoms
that cannot show in a frame; ``rgbd_all_geoms`` draws them all, in turn with it, and the frames
are compared.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

from sgolam_cli.sim.gl_backend import configure

configure()

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
import shapely  # noqa: E402

from sgolam_cli.embodiment import CameraSpec  # noqa: E402
from sgolam_cli.eval.bench import mean_median_p95_ms  # noqa: E402
from sgolam_cli.sim.body import layout_body  # noqa: E402
from sgolam_cli.sim.renderer import SceneRenderer  # noqa: E402
from sgolam_cli.world.layout import Layout  # noqa: E402
from sgolam_cli.world.mjcf.builder import AGENT_BODY, AGENT_CAMERA  # noqa: E402


def bench_render(scene_xml: str | Path, frames: int = 200, width: int = 256, height: int = 256,
                 seed: int = 0) -> dict[str, float]:
    """Milliseconds per frame (mean, median, p95) along a moving camera, for several ways of rendering.

    Poses are sampled on the free floor of the ``layout.json`` beside scene.xml when there is
    one, else on a circle about the model's centre.

    Returns:
        {"rgbd_one_pass": SceneRenderer.render (RGB + depth from one render),
         "rgbd_all_geoms": the same with every geom drawn (skip_hidden off), in turn with
         rgbd_one_pass 25 poses at a time,
         "rgbd_two_pass": mujoco.Renderer rendering RGB, then depth,
         "segmentation": SceneRenderer.render_segmentation} as (mean, median, p95) [ms],
        "renderer_init_ms": creating a SceneRenderer (GL context included), and
        "frames_differing": how many of the two renderers' frames were not the same to the bit
    """
    scene_xml = Path(scene_xml)
    model = mujoco.MjModel.from_xml_path(str(scene_xml))
    poses = _poses(model, scene_xml.parent / "layout.json", frames, seed)
    start = time.perf_counter()
    renderer = SceneRenderer(model, CameraSpec(width, height))
    init_ms = (time.perf_counter() - start) * 1e3
    every_geom = SceneRenderer(mujoco.MjModel.from_xml_path(str(scene_xml)), CameraSpec(width, height),
                               skip_hidden=False)
    try:
        (one_pass, all_geoms), differing = _in_turn_ms(renderer, every_geom, poses)
        segmentation = _timed_ms(lambda p: renderer.render_segmentation(p[:2], p[2]), poses)
    finally:
        renderer.close()
        every_geom.close()
    two_pass = _two_pass_ms(model, poses, width, height)
    return {"rgbd_one_pass": one_pass, "rgbd_all_geoms": all_geoms, "rgbd_two_pass": two_pass,
            "segmentation": segmentation, "renderer_init_ms": init_ms, "frames_differing": differing}


def bench_body(layout: Layout, moves: int = 2000, seed: int = 0) -> dict[str, float]:
    """Microseconds per KinematicBody.move_forward (0.25 m) from random free poses: (mean, median, p95)."""
    body = layout_body(layout)
    rng = np.random.default_rng(seed)
    poses = [(x, y, rng.uniform(-math.pi, math.pi))
             for x, y in _free_points(layout, moves, rng, margin=body.radius)]
    times = []
    for x, y, yaw in poses:
        t0 = time.perf_counter()
        body.move_forward((x, y), yaw)
        times.append(time.perf_counter() - t0)
    return {"move_forward_us": tuple(1e3 * v for v in mean_median_p95_ms(times))}


def _timed_ms(step, poses: list[tuple[float, float, float]]) -> tuple[float, float, float]:
    step(poses[0])  # warm-up: first frame uploads textures
    times = []
    for pose in poses:
        t0 = time.perf_counter()
        step(pose)
        times.append(time.perf_counter() - t0)
    return mean_median_p95_ms(times)


def _in_turn_ms(first: SceneRenderer, second: SceneRenderer, poses, block: int = 25) -> tuple[tuple, int]:
    """Both renderers' (mean, median, p95) ms per frame, taking turns a block of poses at a time
    (switching GL contexts every frame would cost both), and the number of poses whose frames
    differ."""
    times: tuple[list[float], list[float]] = ([], [])
    differing = 0
    for start in range(0, len(poses), block):
        frames = []
        for renderer, spent in zip((first, second), times):
            renderer.render(*_xy_yaw(poses[start]))  # warm-up: the context's first frame uploads textures
            for pose in poses[start:start + block]:
                t0 = time.perf_counter()
                frames.append(renderer.render(*_xy_yaw(pose)))
                spent.append(time.perf_counter() - t0)
        half = len(frames) // 2
        differing += sum(not (np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]))
                         for a, b in zip(frames[:half], frames[half:]))
    return (mean_median_p95_ms(times[0]), mean_median_p95_ms(times[1])), differing


def _xy_yaw(pose: tuple[float, float, float]) -> tuple[tuple[float, float], float]:
    return pose[:2], pose[2]


def _two_pass_ms(model: mujoco.MjModel, poses, width: int, height: int) -> tuple[float, float, float]:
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
        return _timed_ms(step, poses)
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


def main(scene_xml: str = "scenes/val/house_0000/scene.xml", frames: str = "200") -> None:
    render = bench_render(scene_xml, int(frames))
    print(f"{scene_xml}, {frames} frames of 256 x 256; renderer start {render.pop('renderer_init_ms'):.1f} ms; "
          f"frames differing with every geom drawn: {render.pop('frames_differing')}")
    for name, (mean, median, p95) in render.items():
        print(f"  {name:<15} mean {mean:6.2f}  median {median:6.2f}  p95 {p95:6.2f} ms")
    mean, median, p95 = bench_body(Layout.load(Path(scene_xml).parent / "layout.json"))["move_forward_us"]
    print(f"  {'move_forward':<15} mean {mean:6.1f}  median {median:6.1f}  p95 {p95:6.1f} us")


if __name__ == "__main__":
    main(*sys.argv[1:])
