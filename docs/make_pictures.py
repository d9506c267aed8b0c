"""Draws the README's pictures of the two worlds: the first frames (RGB and depth) of a few val
episodes in the realistic and the clean style, side by side, and a realistic house from above.

usage: python docs/make_pictures.py [EPISODES=3]   (writes docs/images/*.png)
"""

from __future__ import annotations

import sys
from pathlib import Path

from sgolam_cli.sim.gl_backend import configure

configure()

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from sgolam_cli.eval.pictures.topdown import draw_episode, draw_layout, legend  # noqa: E402
from sgolam_cli.task.multion import MultiONTask  # noqa: E402
from sgolam_cli.task.scene import LoadedScene  # noqa: E402
from sgolam_cli.world.dataset.generator import episode_leg_paths  # noqa: E402
from sgolam_cli.world.dataset.episodes import load_episodes  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "docs" / "images"
WORLDS = (("realistic", "episodes/val.json", "scenes"), ("clean", "episodes/clean/val.json", "scenes/clean"))


def first_frame(episodes: str, root: str, index: int) -> np.ndarray:
    """RGB | depth (0 m black, 10 m white; holes read 0) of an episode's first observation, BGR."""
    episode = load_episodes(REPO / episodes, REPO / root).episodes[index]
    scene = LoadedScene.from_disk(REPO / root, episode.scene_id)
    try:
        obs = MultiONTask(scene).reset(episode)
    finally:
        scene.close()
    depth = (np.clip(obs["depth"] / 10.0, 0, 1) * 255).astype(np.uint8)
    return np.hstack([obs["rgb"][..., ::-1], cv2.cvtColor(depth, cv2.COLOR_GRAY2BGR)])


def label(image: np.ndarray, text: str) -> np.ndarray:
    band = np.full((22, image.shape[1], 3), 255, np.uint8)
    cv2.putText(band, text, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (20, 20, 20), 1, cv2.LINE_AA)
    return np.vstack([band, image])


def main(count: str = "3") -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    rows = []
    for i in range(int(count)):
        frames = [label(first_frame(episodes, root, i), f"{world}: val-{i:04d}, RGB | depth")
                  for world, episodes, root in WORLDS]
        rows.append(np.hstack([frames[0], np.full((frames[0].shape[0], 8, 3), 255, np.uint8), frames[1]]))
    cv2.imwrite(str(OUT / "first_frames.png"), np.vstack(rows))
    episode = load_episodes(REPO / "episodes/val.json", REPO / "scenes").episodes[0]
    scene = LoadedScene.from_disk(REPO / "scenes", episode.scene_id, render=False)
    canvas = draw_layout(scene.layout, scene.nav.region, 30.0)
    draw_episode(canvas, episode, episode_leg_paths(scene.nav, episode))
    legend(canvas, [f"{episode.scene_id}, realistic", f"{scene.nav.area:.0f} m^2 navigable, {len(scene.layout.rooms)} rooms",
                    f"{episode.episode_id}: 3 goals in order"])
    canvas.save(OUT / "topdown_realistic.png")
    print(f"wrote {OUT / 'first_frames.png'} and {OUT / 'topdown_realistic.png'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
