"""Frame cost of one scene written two ways (say, before and after a change to the MJCF writer):
the same poses, in one run, the two renderers taking turns 25 frames at a time.

usage: python benchmarks/scene_frame_cost.py BEFORE_XML AFTER_XML [FRAMES=300]

Poses are drawn on the free floor of the layout.json beside AFTER_XML (both scenes are of one
layout). Prints each scene's mean, median and p95 ms per RGB-D frame at 256 x 256 and the ratio
after / before. Run it under a steady load: on a shared machine the ratio is what to read.
"""

from __future__ import annotations

import sys
from pathlib import Path

from simulator import _in_turn_ms, _poses  # benchmarks/simulator.py: alternating timing, free-floor poses

import mujoco  # noqa: E402  (simulator configured the GL backend)

from sgolam_cli.embodiment import CameraSpec  # noqa: E402
from sgolam_cli.sim.renderer import SceneRenderer  # noqa: E402


def main(before_xml: str, after_xml: str, frames: str = "300") -> None:
    models = [mujoco.MjModel.from_xml_path(p) for p in (before_xml, after_xml)]
    poses = _poses(models[1], Path(after_xml).parent / "layout.json", int(frames), seed=0)
    renderers = [SceneRenderer(m, CameraSpec(256, 256)) for m in models]
    try:
        (before, after), _ = _in_turn_ms(*renderers, poses)
    finally:
        for r in renderers:
            r.close()
    print(f"{frames} frames of 256 x 256, taking turns")
    for name, (mean, median, p95) in (("before", before), ("after", after)):
        print(f"  {name:<7} mean {mean:6.2f}  median {median:6.2f}  p95 {p95:6.2f} ms")
    print(f"  after / before: mean {after[0] / before[0]:.3f}, median {after[1] / before[1]:.3f}")


if __name__ == "__main__":
    main(*sys.argv[1:])
