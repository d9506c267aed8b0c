"""The pixels of goals and of everything else, clean style against realistic, over many views.

usage: python benchmarks/goal_pixels.py [SCENES=scenes/val] [VIEWS=100]
       python benchmarks/goal_pixels.py --calibrate [SCENES=scenes/train] [VIEWS=30]

Every layout under SCENES is built twice into a temporary folder: in the clean style and in the
realistic style (whatever style it was saved with). From VIEWS random poses per scene, the eight goal cylinders stand at random free
spots ahead of the camera (1 to 6 m, within the field of view); the segmentation tells which
pixels are goals. Prints two markdown tables:

- per goal colour and style: goal pixels seen, their mean and standard deviation in RGB on
  [0, 1], the share exactly the goal colour and the share within the SGoLAM entry's threshold of
  its prototype (0.1 for red, green, blue, yellow; 0.5 for cyan and magenta; 0.0001 for black and
  white), and the 95th percentile distance to the goal colour;
- per style: how many non-goal pixels (per million) fall within those thresholds of a prototype,
  and how many are exactly white (1, 1, 1);
- per goal colour: the realistic mean beside the mean Habitat drew (world.mjcf.HABITAT_GOAL_MEANS,
  the SGoLAM entry's measurements; "not measured" where none was found).

--calibrate renders every goal in a grey of albedo GREY instead, so that each goal pixel gives the
light S that reached it (pixel / GREY), and prints for each colour the albedo whose pixels,
min(1, albedo * S) in 8 bits, average Habitat's mean over those S: world.mjcf.LIT_GOAL_ALBEDO.
Calibrate on train scenes, never on val.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import tempfile
from pathlib import Path

from sgolam_cli.sim.gl_backend import configure

configure()

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
import shapely  # noqa: E402

from sgolam_cli.categories import CATEGORY_RGB, COLOURS, CYLINDER_RADIUS  # noqa: E402
from sgolam_cli.embodiment import MULTION_CAMERA  # noqa: E402
from sgolam_cli.sim.renderer import SceneRenderer  # noqa: E402
from sgolam_cli.world.layout import Layout  # noqa: E402
from sgolam_cli.world import mjcf  # noqa: E402
from sgolam_cli.world.mjcf.builder import CYLINDER_NAMES, HABITAT_GOAL_MEANS, write_scene  # noqa: E402
from sgolam_cli.world.style import CLEAN, REALISTIC  # noqa: E402

# The SGoLAM entry's colour thresholds on [0, 1] RGB (spec/benchmark.md), around its prototypes
# (fill_features: Habitat's typical goal pixels; its cyan prototype was the primary).
ENTRY_THRESHOLDS = {"red": 0.1, "green": 0.1, "blue": 0.1, "yellow": 0.1, "cyan": 0.5, "magenta": 0.5,
                    "black": 0.0001, "white": 0.0001}
GOALS = np.array(CATEGORY_RGB, float) / 255
ENTRY_PROTOTYPES = np.array([HABITAT_GOAL_MEANS[c] if c != "cyan" else (0.0, 1.0, 1.0) for c in COLOURS])
GREY = 0.25  # --calibrate: every goal's albedo (S up to 4 stays unclipped)


@dataclasses.dataclass
class PixelTally:
    """Goal pixels per colour (a list of (n, 3) arrays on [0, 1]) and non-goal pixels near each."""

    goal: dict[str, list[np.ndarray]] = dataclasses.field(default_factory=lambda: {c: [] for c in COLOURS})
    near: dict[str, int] = dataclasses.field(default_factory=lambda: {c: 0 for c in COLOURS})
    exact_white: int = 0
    others: int = 0

    def add(self, rgb: np.ndarray, seg: np.ndarray, cylinder_geoms: list[int]) -> None:
        pixels = rgb.reshape(-1, 3).astype(float) / 255
        labels = seg.reshape(-1)
        is_goal = np.isin(labels, cylinder_geoms)
        for colour, geom in zip(COLOURS, cylinder_geoms):
            self.goal[colour].append(pixels[labels == geom])
        rest = pixels[~is_goal]
        self.others += len(rest)
        self.exact_white += int((rest == 1.0).all(axis=1).sum())
        for colour, target in zip(COLOURS, ENTRY_PROTOTYPES):
            self.near[colour] += int((np.linalg.norm(rest - target, axis=1) < ENTRY_THRESHOLDS[colour]).sum())


def goal_spots(free, pose: tuple[float, float, float], rng: np.random.Generator) -> dict[int, tuple[float, float]]:
    """Free spots for the eight cylinders, 1 to 6 m ahead within the field of view, 0.4 m apart."""
    x, y, yaw = pose
    half_fov = math.radians(MULTION_CAMERA.hfov_deg) / 2 * 0.9
    spots: dict[int, tuple[float, float]] = {}
    for _ in range(400):
        if len(spots) == len(CYLINDER_NAMES):
            break
        d, a = rng.uniform(1.0, 6.0), yaw + rng.uniform(-half_fov, half_fov)
        spot = (x + d * math.cos(a), y + d * math.sin(a))
        if shapely.contains_xy(free, *spot) and all(math.dist(spot, s) > 0.4 for s in spots.values()):
            spots[len(spots)] = spot
    return spots


def tally_scene(scene_xml: Path, layout: Layout, views: int, seed: int) -> PixelTally:
    rng = np.random.default_rng(seed)
    camera_free = layout.free_floor().buffer(-0.15)
    goal_free = layout.free_floor().buffer(-(CYLINDER_RADIUS + 0.05))
    shapely.prepare(camera_free)
    shapely.prepare(goal_free)
    model = mujoco.MjModel.from_xml_path(str(scene_xml))
    cylinders = [model.geom(name).id for name in CYLINDER_NAMES]
    tally = PixelTally()
    x0, y0, x1, y1 = camera_free.bounds
    with SceneRenderer(model) as renderer:
        done = 0
        while done < views:
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            if not shapely.contains_xy(camera_free, x, y):
                continue
            pose = (x, y, rng.uniform(-math.pi, math.pi))
            renderer.place_cylinders(goal_spots(goal_free, pose, rng))
            rgb, _ = renderer.render(pose[:2], pose[2])
            tally.add(rgb, renderer.render_segmentation(pose[:2], pose[2]), cylinders)
            done += 1
    return tally


def goal_rows(style: str, tally: PixelTally) -> list[str]:
    rows = []
    for colour, target, prototype in zip(COLOURS, GOALS, ENTRY_PROTOTYPES):
        px = np.concatenate(tally.goal[colour])
        distance = np.linalg.norm(px - target, axis=1)
        to_prototype = np.linalg.norm(px - prototype, axis=1)
        mean, std = px.mean(axis=0), px.std(axis=0)
        rows.append(f"| {colour} | {style} | {len(px)} | {_triple(mean)} | {_triple(std)} | "
                    f"{np.mean(distance == 0):.0%} | {np.mean(to_prototype < ENTRY_THRESHOLDS[colour]):.0%} | "
                    f"{np.percentile(distance, 95):.3f} |")
    return rows


def _triple(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{c:.3f}" for c in v) + ")"


def tally_folder(scenes: str, views: int, styles: tuple[str, ...]) -> dict[str, PixelTally]:
    """Every layout of the folder built in each style ("clean", "realistic"), tallied and summed."""
    layouts = [Layout.load(p) for p in sorted(Path(scenes).glob("*/layout.json"))]
    tallies = {style: PixelTally() for style in styles}
    with tempfile.TemporaryDirectory() as tmp:
        for k, layout in enumerate(layouts):
            for style in styles:
                styled = dataclasses.replace(layout, style=CLEAN if style == "clean" else REALISTIC)
                xml = write_scene(styled, Path(tmp) / style / layout.id)
                scene = tally_scene(xml, styled, views, seed=k)
                total = tallies[style]
                for colour in COLOURS:
                    total.goal[colour] += scene.goal[colour]
                    total.near[colour] += scene.near[colour]
                total.others += scene.others
                total.exact_white += scene.exact_white
    return tallies


def albedo_for(mean: float, light: np.ndarray) -> float:
    """The albedo in [0, 1] whose pixels round(255 min(1, albedo S)) / 255 average `mean` over the
    lights S (by bisection; 1 where even that stays below the mean)."""
    def average(albedo: float) -> float:
        return float(np.mean(np.round(255 * np.minimum(albedo * light, 1.0)) / 255))
    low, high = 0.0, 1.0
    if average(high) <= mean:
        return 1.0
    for _ in range(40):
        low, high = ((low + high) / 2, high) if average((low + high) / 2) < mean else (low, (low + high) / 2)
    return round((low + high) / 2, 4)


def calibrate(scenes: str = "scenes/train", views: str = "30") -> None:
    mjcf.LIT_GOAL_ALBEDO = {colour: (GREY,) * 3 for colour in COLOURS}
    tally = tally_folder(scenes, int(views), ("realistic",))["realistic"]
    light = np.concatenate([np.concatenate(tally.goal[c])[:, 0] for c in COLOURS]) / GREY
    print(f"{len(light)} goal pixels of {scenes}, {views} views a scene: light S mean {light.mean():.3f}, "
          f"p5 {np.percentile(light, 5):.3f}, p95 {np.percentile(light, 95):.3f}\n")
    print("LIT_GOAL_ALBEDO = {")
    for colour in COLOURS:
        mean = HABITAT_GOAL_MEANS.get(colour)
        albedo = tuple(albedo_for(m, light) for m in mean) if mean else GOALS[COLOURS.index(colour)]
        print(f'    "{colour}": ({", ".join(f"{a:g}" for a in albedo)}),' + ("" if mean else "  # not measured"))
    print("}")


def main(scenes: str = "scenes/val", views: str = "100") -> None:
    tallies = tally_folder(scenes, int(views), ("clean", "realistic"))
    count = len(list(Path(scenes).glob("*/layout.json")))
    print(f"{count} scenes of {scenes}, {views} views each, 256 x 256\n")
    print("| goal | style | pixels | mean RGB | std RGB | exact | within entry threshold | p95 distance |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for colour in COLOURS:
        for style, tally in tallies.items():
            print(goal_rows(style, tally)[COLOURS.index(colour)])
    print("\nNon-goal pixels within the entry's threshold of a goal colour, per million:\n")
    print("| style | " + " | ".join(COLOURS) + " |")
    print("| --- |" + " --- |" * len(COLOURS))
    for style, tally in tallies.items():
        print(f"| {style} | " + " | ".join(f"{1e6 * tally.near[c] / tally.others:.0f}" for c in COLOURS) + " |")
    print("\nNon-goal pixels exactly white (1, 1, 1), per million: "
          + ", ".join(f"{style} {1e6 * tally.exact_white / tally.others:.0f}" for style, tally in tallies.items()))
    print("\nRealistic goal pixels beside Habitat's (the SGoLAM entry's measurements):\n")
    print("| goal | ours: mean RGB | Habitat: mean RGB | largest channel difference |")
    print("| --- | --- | --- | --- |")
    for colour in COLOURS:
        ours = np.concatenate(tallies["realistic"].goal[colour]).mean(axis=0)
        theirs = HABITAT_GOAL_MEANS.get(colour)
        gap = f"{np.abs(ours - np.array(theirs)).max():.3f}" if theirs else "-"
        print(f"| {colour} | {_triple(ours)} | {_triple(np.array(theirs)) if theirs else 'not measured'} | {gap} |")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--calibrate"]:
        calibrate(*sys.argv[2:])
    else:
        main(*sys.argv[1:])
