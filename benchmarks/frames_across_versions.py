"""Do two installs draw the same frames? Renders fixed poses of the shipped scenes, or compares
with frames another install saved.

usage:
    python benchmarks/frames_across_versions.py save FRAMES.npz [POSES_PER_SCENE=20]
    python benchmarks/frames_across_versions.py compare FRAMES.npz

Run ``save`` under one install (say mujoco 3.x) and ``compare`` under another (mujoco 4.x): the
same poses (seeded, on each scene's free floor, every goal cylinder standing) are drawn again
and each frame's RGB, depth and segmentation compared. Prints, per scene, how many frames
differ, and over all frames the share of RGB pixels that differ and the largest differences.
The agents' actions follow from these pixels, so any difference can move a run's numbers.
"""

from __future__ import annotations

import sys
from pathlib import Path

from sgolam_cli.sim.gl_backend import configure

configure()

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
import OpenGL  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from simulator import _free_points  # noqa: E402

from sgolam_cli.embodiment import MULTION_CAMERA  # noqa: E402
from sgolam_cli.sim.renderer import SceneRenderer  # noqa: E402
from sgolam_cli.world.layout import Layout  # noqa: E402

SCENES = sorted(str(p.parent) for p in Path("scenes").glob("[mv]*/*/scene.xml"))  # minival and val


def draw(poses_per_scene: int) -> dict[str, np.ndarray]:
    """Each scene's frames: RGB, depth and segmentation stacked over its poses."""
    frames = {}
    for i, scene in enumerate(SCENES):
        layout = Layout.load(Path(scene) / "layout.json")
        rng = np.random.default_rng(i)
        points = _free_points(layout, poses_per_scene + 8, rng, margin=0.3)
        cylinders, poses = dict(enumerate(points[:8])), points[8:]
        with SceneRenderer(mujoco.MjModel.from_xml_path(f"{scene}/scene.xml"), MULTION_CAMERA) as renderer:
            renderer.place_cylinders(cylinders)
            rgb, depth, seg = [], [], []
            for x, y in poses:
                yaw = float(rng.uniform(-np.pi, np.pi))
                colour, z = renderer.render((x, y), yaw)
                rgb.append(colour.copy())
                depth.append(z.copy())
                seg.append(renderer.render_segmentation((x, y), yaw).copy())
        key = scene.replace("/", "_")
        frames[f"{key}.rgb"], frames[f"{key}.depth"], frames[f"{key}.seg"] = map(np.stack, (rgb, depth, seg))
    return frames


def compare(saved: dict[str, np.ndarray], now: dict[str, np.ndarray]) -> None:
    differing_pixels = total_pixels = frames_differing = frames = 0
    worst_rgb = worst_depth = 0.0
    for key in sorted(k for k in saved if k.endswith(".rgb")):
        scene = key.removesuffix(".rgb")
        same = np.ones(len(saved[key]), bool)
        for part in ("rgb", "depth", "seg"):
            a, b = saved[f"{scene}.{part}"], now[f"{scene}.{part}"]
            same &= (a == b).reshape(len(a), -1).all(axis=1)
        rgb_diff = np.abs(saved[key].astype(int) - now[key].astype(int)).max(axis=-1)
        differing_pixels += int((rgb_diff > 0).sum())
        total_pixels += rgb_diff.size
        worst_rgb = max(worst_rgb, float(rgb_diff.max()))
        worst_depth = max(worst_depth, float(np.abs(saved[f"{scene}.depth"] - now[f"{scene}.depth"]).max()))
        frames_differing += int((~same).sum())
        frames += len(same)
        print(f"{scene}: {int((~same).sum())} of {len(same)} frames differ")
    print(f"all: {frames_differing} of {frames} frames differ; RGB pixels differing {differing_pixels / total_pixels:.4%}, "
          f"largest RGB difference {worst_rgb:.0f} of 255, largest depth difference {worst_depth * 100:.2f} cm")


def main(mode: str, path: str, poses_per_scene: str = "20") -> None:
    stack = f"mujoco {mujoco.__version__}, PyOpenGL {OpenGL.__version__}"
    if mode == "save":
        frames = draw(int(poses_per_scene))
        np.savez_compressed(path, stack=np.array(stack), **frames)
        print(f"saved {len(frames) // 3} scenes' frames drawn with {stack} to {path}")
    elif mode == "compare":
        saved = dict(np.load(path))
        poses = len(next(v for k, v in saved.items() if k.endswith(".rgb")))
        print(f"frames of {saved.pop('stack')} against {stack}")
        compare(saved, draw(poses))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(*sys.argv[1:])
